/**
 * Rotating a vector by a unit quaternion, v′ = q v q*, in the expanded form
 * v′ = v + 2w(u × v) + 2u × (u × v) with q = [w, u]: two cross products, no quaternion products
 * and no matrix, exact up to a few ulps of |v| for |q| = 1.
 */
import { requireFiniteVec3 } from '../errors';
import type { Vec3 } from '../vector';
import { requireFiniteQuaternion, type Quaternion } from './quaternion';

/**
 * q v q* for a unit quaternion q (not normalized here: a non-unit q scales and skews the result,
 * see `normalize`). Rotation preserves length: |v′| = |v| within a few ulps.
 */
export function rotateVector(q: Quaternion, v: Vec3): Vec3 {
  requireFiniteQuaternion(q, 'q');
  requireFiniteVec3(v, 'v');
  return rotateVectorUnchecked(q, v);
}

/** @internal `rotateVector` without the boundary checks. */
export function rotateVectorUnchecked(q: Quaternion, v: Vec3): Vec3 {
  const [w, ux, uy, uz] = q;
  // c = u × v
  const cx = uy * v[2] - uz * v[1];
  const cy = uz * v[0] - ux * v[2];
  const cz = ux * v[1] - uy * v[0];
  // d = u × c = u × (u × v)
  const dx = uy * cz - uz * cy;
  const dy = uz * cx - ux * cz;
  const dz = ux * cy - uy * cx;
  return [v[0] + 2 * (w * cx + dx), v[1] + 2 * (w * cy + dy), v[2] + 2 * (w * cz + dz)];
}
