/**
 * The quaternion path on S³, pictured through the rotation vector. Each unit quaternion p, taken
 * relative to the first key (p = q₁⁻¹·q), is drawn at r = θ·n where p = [cos(θ/2), sin(θ/2)·n]
 * and θ ∈ [0, 2π] — twice the logarithm, 2·log p. This maps S³ onto a ball of radius 2π whose
 * whole outer sphere is the single point p = −1 (the identity again, the other sheet of the
 * double cover), and shows the lecture's points directly:
 *
 * - slerp from q₁ to q₂ is the straight segment from the centre to 2·log(q₁⁻¹q₂), walked at
 *   constant speed; lerp and nlerp walk the same segment at uneven speed (their frame dots bunch);
 * - the inner sphere |r| = π holds the 180° rotations, where q and −q are equally short: the
 *   short path stays inside it, the long path (q₂ → −q₂) leaves it and ends on the opposite side,
 *   at distance 2π − θ;
 * - a chain of slerps through several keys shows corners at the keys, squad/Bézier round them.
 *
 * The group is built at a scale of one unit per radian; the caller scales and places it.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  Group,
  InstancedMesh,
  Line,
  LineBasicMaterial,
  LineLoop,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  SphereGeometry,
} from 'three';
import type { Vec3 } from '../../core/vector';
import { circleGeometry } from './geometry';
import { METHOD_COLORS } from '../../sim/orientation/palette';

/** Most frame dots and key dots drawn along the path. */
const MAX_DOTS = 400;

export interface RotationVectorBall {
  readonly group: Group;
  /**
   * The path (rotation vectors, radians), dots at equal frame steps, the keys, and a path to
   * compare with (the slerp chain), drawn faint; null for none.
   */
  setPath(
    path: readonly Vec3[],
    frameDots: readonly Vec3[],
    keys: readonly Vec3[],
    color: string,
    comparison?: readonly Vec3[] | null,
  ): void;
  /** Current points, one per method shown (the object's method and the ghosts). */
  setCurrent(points: readonly { readonly r: Vec3; readonly color: string }[]): void;
  /** The path line (tests read its vertices). */
  readonly pathLine: Line;
  dispose(): void;
}

const matrix = new Matrix4();

export function createRotationVectorBall(): RotationVectorBall {
  const group = new Group();
  group.name = 'orientation-rotation-vector-ball';
  const disposables: { dispose(): void }[] = [];
  const own = <T extends { dispose(): void }>(thing: T): T => {
    disposables.push(thing);
    return thing;
  };

  const inner = new Mesh(
    own(new SphereGeometry(Math.PI, 32, 16)),
    own(
      new MeshBasicMaterial({
        color: 0x8fa3b8,
        transparent: true,
        opacity: 0.1,
        depthWrite: false,
      }),
    ),
  );
  const innerRing = own(new LineBasicMaterial({ color: 0x6d8299 }));
  const outerRing = own(
    new LineBasicMaterial({ color: 0xb5c0cc, transparent: true, opacity: 0.7 }),
  );
  for (const plane of [0, 1, 2] as const) {
    group.add(new LineLoop(own(circleGeometry(plane, Math.PI)), innerRing));
    group.add(new LineLoop(own(circleGeometry(plane, 2 * Math.PI)), outerRing));
  }
  const centre = new Mesh(
    own(new SphereGeometry(0.12, 12, 8)),
    own(new MeshBasicMaterial({ color: 0x1d2733 })),
  );
  group.add(inner, centre);

  const pathMaterial = own(new LineBasicMaterial({ color: 0x0072b2 }));
  const pathLine = new Line(own(new BufferGeometry()), pathMaterial);
  pathLine.name = 'orientation-s3-path';
  pathLine.geometry.setAttribute('position', new BufferAttribute(new Float32Array(0), 3));
  const dotMaterial = own(new MeshBasicMaterial({ color: 0x0072b2 }));
  const dots = own(new InstancedMesh(own(new SphereGeometry(0.1, 8, 6)), dotMaterial, MAX_DOTS));
  dots.count = 0;
  const keyDots = own(
    new InstancedMesh(
      own(new SphereGeometry(0.24, 12, 8)),
      own(new MeshBasicMaterial({ color: 0x1d2733 })),
      MAX_DOTS,
    ),
  );
  keyDots.count = 0;
  const comparisonMaterial = own(
    new LineBasicMaterial({ color: METHOD_COLORS.slerp, transparent: true, opacity: 0.4 }),
  );
  const comparisonLine = new Line(own(new BufferGeometry()), comparisonMaterial);
  comparisonLine.name = 'orientation-s3-chain';
  comparisonLine.visible = false;
  group.add(pathLine, comparisonLine, dots, keyDots);

  const currentGeometry = own(new SphereGeometry(0.32, 16, 10));
  const current: Mesh[] = [];

  const fill = (mesh: InstancedMesh, points: readonly Vec3[]): void => {
    mesh.count = Math.min(points.length, MAX_DOTS);
    for (let i = 0; i < mesh.count; i++) {
      const [x, y, z] = points[i]!;
      mesh.setMatrixAt(i, matrix.makeTranslation(x, y, z));
    }
    mesh.instanceMatrix.needsUpdate = true;
    mesh.computeBoundingSphere();
  };

  return {
    group,
    pathLine,
    setPath(path, frameDots, keys, color, comparison = null) {
      writeLine(pathLine, path);
      comparisonLine.visible = comparison !== null;
      if (comparison !== null) writeLine(comparisonLine, comparison);
      pathMaterial.color.set(color);
      dotMaterial.color.set(color);
      fill(dots, frameDots);
      fill(keyDots, keys);
    },
    setCurrent(points) {
      while (current.length < points.length) {
        const mesh = new Mesh(currentGeometry, own(new MeshBasicMaterial({ color: 0xffffff })));
        mesh.renderOrder = 4;
        current.push(mesh);
        group.add(mesh);
      }
      current.forEach((mesh, i) => {
        const point = points[i];
        mesh.visible = point !== undefined;
        if (!point) return;
        mesh.position.set(point.r[0], point.r[1], point.r[2]);
        (mesh.material as MeshBasicMaterial).color.set(new Color(point.color));
        // Later markers are drawn smaller so coinciding methods (nlerp and lerp) both show.
        mesh.scale.setScalar(1 - 0.25 * i);
      });
    },
    dispose() {
      for (const thing of disposables) thing.dispose();
    },
  };
}

function writeLine(line: Line, points: readonly Vec3[]): void {
  const positions = new Float32Array(points.length * 3);
  points.forEach((r, i) => positions.set(r, 3 * i));
  line.geometry.setAttribute('position', new BufferAttribute(positions, 3));
  line.geometry.computeBoundingSphere();
}
