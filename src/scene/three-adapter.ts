/**
 * The one place where Motion Lab's readonly tuples become three.js objects and back. The core
 * and sim speak `Vec3` and `[w, x, y, z]` quaternions; three.js speaks `Vector3` and
 * `Quaternion(x, y, z, w)`. Converting anywhere else invites the w-first / w-last mix-up.
 */
import { Quaternion as ThreeQuaternion, Vector3 } from 'three';
import type { Vec3 } from '../core/vector';
import type { Quaternion } from '../sim/scene';

/** Writes `v` into `out` (allocation-free) and returns `out`. */
export function toVector3(v: Vec3, out: Vector3 = new Vector3()): Vector3 {
  return out.set(v[0], v[1], v[2]);
}

export const fromVector3 = (v: Vector3): Vec3 => [v.x, v.y, v.z];

/** Motion Lab's [w, x, y, z] into three.js's (x, y, z, w); writes into `out`. */
export function toThreeQuaternion(
  q: Quaternion,
  out: ThreeQuaternion = new ThreeQuaternion(),
): ThreeQuaternion {
  return out.set(q[1], q[2], q[3], q[0]);
}

export const fromThreeQuaternion = (q: ThreeQuaternion): Quaternion => [q.w, q.x, q.y, q.z];
