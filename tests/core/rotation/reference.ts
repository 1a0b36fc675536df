// Shared test helpers for the rotation tests: conversions to and from three.js (the independent
// peer, which stores quaternions as [x, y, z, w]) and fast-check arbitraries.
import fc from 'fast-check';
import { Quaternion as ThreeQuaternion } from 'three';
import type { Quaternion } from '../../../src/core/rotation/quaternion';
import type { Vec3 } from '../../../src/core/vector';

// Properties run from a fixed seed so the suite is deterministic; FAST_CHECK_SEED overrides it
// to explore other inputs locally.
fc.configureGlobal({ seed: Number(process.env.FAST_CHECK_SEED ?? 20161215), numRuns: 100 });

export const toThree = (q: Quaternion): ThreeQuaternion =>
  new ThreeQuaternion(q[1], q[2], q[3], q[0]);
export const fromThree = (q: ThreeQuaternion): Quaternion => [q.w, q.x, q.y, q.z];

export const DEGREE = Math.PI / 180;

const component = fc.double({ min: -1, max: 1, noNaN: true, noDefaultInfinity: true });

/** Unit quaternions, roughly uniform on S³ (rejecting short raw vectors). */
export const unitQuaternion: fc.Arbitrary<Quaternion> = fc
  .tuple(component, component, component, component)
  .filter(([w, x, y, z]) => w * w + x * x + y * y + z * z > 0.01)
  .map(([w, x, y, z]) => {
    const length = Math.sqrt(w * w + x * x + y * y + z * z);
    return [w / length, x / length, y / length, z / length] as Quaternion;
  });

export const unitVector: fc.Arbitrary<Vec3> = fc
  .tuple(component, component, component)
  .filter(([x, y, z]) => x * x + y * y + z * z > 0.01)
  .map(([x, y, z]) => {
    const length = Math.sqrt(x * x + y * y + z * z);
    return [x / length, y / length, z / length] as Vec3;
  });

export const vector = fc.tuple(
  fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true }),
  fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true }),
  fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true }),
) as fc.Arbitrary<Vec3>;

export const normOf = (q: Quaternion): number =>
  Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);

/** |v| by Math.hypot: the measure must not underflow for the tiny vectors properties generate. */
export const vectorLength = (v: Vec3): number => Math.hypot(v[0], v[1], v[2]);

/** A fixed set of well-spread unit quaternions for table-driven peer tests. */
export const SAMPLE_QUATERNIONS: readonly Quaternion[] = [
  [1, 0, 0, 0],
  [0, 1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
  [0.5, 0.5, 0.5, 0.5],
  [0.5, -0.5, 0.5, -0.5],
  ...[
    [0.9, 0.1, -0.3, 0.2],
    [-0.2, 0.7, 0.4, -0.5],
    [0.3, -0.1, 0.8, 0.6],
    [0.05, 0.02, -0.99, 0.1],
    [0.7071, 0.7071, 0.001, 0],
    [0.0001, 0.3, -0.4, 0.85],
  ].map(([w, x, y, z]) => {
    const length = Math.sqrt(w! * w! + x! * x! + y! * y! + z! * z!);
    return [w! / length, x! / length, y! / length, z! / length] as Quaternion;
  }),
];
