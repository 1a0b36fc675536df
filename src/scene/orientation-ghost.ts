/**
 * A ghost: a see-through copy of the moving object, tinted in its method's colour, with its body
 * axes drawn (x red, y green, z blue) so that its orientation reads at a glance. The body is a
 * box longer along z (the lecture's view vector w) than wide along x and flat along y, so no two
 * orientations of it look alike.
 */
import {
  BoxGeometry,
  BufferGeometry,
  Color,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  type Quaternion as ThreeQuaternion,
} from 'three';
import { AXIS_COLORS } from './orientation-palette';

export interface Ghost {
  readonly group: Group;
  /** Pose of the ghost: rotation `rotation` (unit), uniform `scale`, centre at (x, y, z). */
  setPose(rotation: ThreeQuaternion, scale: number, x: number, y: number, z: number): void;
  dispose(): void;
}

/** A ghost of size `size` (its longest side), in CSS colour `color`, named for the tests. */
export function createGhost(name: string, color: string, size: number): Ghost {
  const group = new Group();
  group.name = name;
  const body = new BoxGeometry(0.5 * size, 0.2 * size, size);
  const material = new MeshBasicMaterial({
    color: new Color(color),
    transparent: true,
    opacity: 0.55,
    depthWrite: false,
  });
  const mesh = new Mesh(body, material);
  mesh.renderOrder = 2;
  const edges = new LineSegments(
    boxEdges(0.5 * size, 0.2 * size, size),
    new LineBasicMaterial({ color: new Color(color) }),
  );

  const axes = new BufferGeometry();
  const reach = 0.75 * size;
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

/** The 12 edges of a box centred at the origin with sides a, b, c along x, y, z. */
function boxEdges(a: number, b: number, c: number): BufferGeometry {
  const x = a / 2;
  const y = b / 2;
  const z = c / 2;
  const corners = [
    [-x, -y, -z],
    [x, -y, -z],
    [x, y, -z],
    [-x, y, -z],
    [-x, -y, z],
    [x, -y, z],
    [x, y, z],
    [-x, y, z],
  ] as const;
  const pairs = [0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7];
  const positions: number[] = [];
  for (const index of pairs) positions.push(...corners[index]!);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  return geometry;
}
