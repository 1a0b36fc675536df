/**
 * The shortest rotation taking one direction to another (the quaternion "from unit vectors").
 */
import { requireFiniteVec3 } from '../errors';
import { OPPOSITE_UNIT_VECTORS } from '../tolerance';
import type { Vec3 } from '../vector';
import { IDENTITY, normalizeQuaternionOr, type Quaternion } from './quaternion';

const unitOrNull = (v: Vec3): Vec3 | null => {
  const length = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return length > 0 ? [v[0] / length, v[1] / length, v[2] / length] : null;
};

/**
 * The unit quaternion of the smallest rotation taking the direction `from` to the direction `to`:
 * about a × b by the angle between them, q ∝ [1 + a·b, a × b] (half-angle identity). Both are
 * computed from the sum h = a + b, which is exact when a ≈ −b: 1 + a·b = |h|²/2 and
 * a × b = a × h. So q keeps full relative accuracy up to nearly opposite vectors, where
 * 1 + a·b in floating point would lose all its digits.
 *
 * Domain: any non-zero vectors (normalized here). Degenerate inputs: opposite vectors
 * (|a + b| < OPPOSITE_UNIT_VECTORS) have no unique axis; the half turn about an axis perpendicular
 * to a is returned, the one three.js `setFromUnitVectors` picks ([−a_y, a_x, 0] if |a_x| > |a_z|,
 * else [0, −a_z, a_y]). A zero vector has no direction: the identity is returned.
 */
export function fromUnitVectors(from: Vec3, to: Vec3): Quaternion {
  requireFiniteVec3(from, 'from');
  requireFiniteVec3(to, 'to');
  const a = unitOrNull(from);
  const b = unitOrNull(to);
  if (a === null || b === null) return [1, 0, 0, 0];
  const h: Vec3 = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const hSquared = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
  let q: Quaternion;
  if (Math.sqrt(hSquared) < OPPOSITE_UNIT_VECTORS) {
    q = Math.abs(a[0]) > Math.abs(a[2]) ? [0, -a[1], a[0], 0] : [0, 0, -a[2], a[1]];
  } else {
    q = [
      hSquared / 2,
      a[1] * h[2] - a[2] * h[1],
      a[2] * h[0] - a[0] * h[2],
      a[0] * h[1] - a[1] * h[0],
    ];
  }
  // |q| ≥ |h|²/2 > 0 in the first branch and |q| = |a| = 1 in the second: never the fallback.
  return normalizeQuaternionOr(q, IDENTITY);
}
