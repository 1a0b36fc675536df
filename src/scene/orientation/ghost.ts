/**
 * A ghost: a see-through copy of the moving object (same shape, tinted in its method's colour),
 * with its body axes drawn (x red, y green, z blue, z being the lecture's view vector w) so its
 * orientation reads at a glance.
 */
import {
  BufferGeometry,
  Color,
  DoubleSide,
  EdgesGeometry,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  type Quaternion as ThreeQuaternion,
} from 'three';
import type { ObjectShape } from '../../sim/scene';
import { shapeGeometry } from '../object-shapes';
import { AXIS_COLORS } from '../../sim/orientation/palette';

export interface Ghost {
  readonly group: Group;
  readonly shape: ObjectShape;
  /** Pose of the ghost: rotation `rotation` (unit), uniform `scale`, centre at (x, y, z). */
  setPose(rotation: ThreeQuaternion, scale: number, x: number, y: number, z: number): void;
  dispose(): void;
}

/**
 * A ghost of the object's `shape` (the shell's geometry, one unit long along +Z), in CSS colour
 * `color`, named `name` for the tests. The caller sets its size through `setPose`'s scale.
 */
export function createGhost(name: string, color: string, shape: ObjectShape): Ghost {
  const group = new Group();
  group.name = name;
  const body = shapeGeometry(shape);
  const material = new MeshBasicMaterial({
    color: new Color(color),
    transparent: true,
    opacity: 0.5,
    depthWrite: false,
    side: DoubleSide,
  });
  const mesh = new Mesh(body, material);
  mesh.renderOrder = 2;
  const edges = new LineSegments(
    new EdgesGeometry(body, 30),
    new LineBasicMaterial({ color: new Color(color) }),
  );

  const axes = new BufferGeometry();
  const reach = 0.75;
  axes.setAttribute(
    'position',
    new Float32BufferAttribute(
      [0, 0, 0, reach, 0, 0, 0, 0, 0, 0, reach, 0, 0, 0, 0, 0, 0, reach],
      3,
    ),
  );
  const colors: number[] = [];
  for (const css of AXIS_COLORS) {
    const c = new Color(css);
    colors.push(c.r, c.g, c.b, c.r, c.g, c.b);
  }
  axes.setAttribute('color', new Float32BufferAttribute(colors, 3));
  const axisMaterial = new LineBasicMaterial({ vertexColors: true, depthTest: false });
  const axisLines = new LineSegments(axes, axisMaterial);
  axisLines.renderOrder = 3;
  group.add(mesh, edges, axisLines);

  return {
    group,
    shape,
    setPose(rotation, scale, x, y, z) {
      group.quaternion.copy(rotation);
      group.scale.setScalar(scale);
      group.position.set(x, y, z);
    },
    dispose() {
      body.dispose();
      material.dispose();
      edges.geometry.dispose();
      (edges.material as LineBasicMaterial).dispose();
      axes.dispose();
      axisMaterial.dispose();
    },
  };
}
