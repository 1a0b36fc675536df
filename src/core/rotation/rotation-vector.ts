/**
 * Rotation vectors relative to a reference: the quaternion log map at a reference point of S³,
 * which draws the whole of S³ as the ball of radius 2π (the orientation layer's picture of a
 * quaternion path, and the angle the orientation plots show).
 */
import { logUnitUnchecked } from './exp-log';
import { multiplyUnchecked, requireFiniteQuaternion, type Quaternion } from './quaternion';
import type { Vec3 } from '../vector';

/**
 * The rotation vector of q relative to `reference`: r = 2·log(reference*·q) = θ·n with
 * θ = 2·atan2(|v|, w) ∈ [0, 2π] (the core's `logUnit` of the relative quaternion; the sign of w
 * is kept, so −q lands at 2π − θ on the opposite side: S³ is the ball of radius 2π with its outer
 * sphere one point). Domain: unit quaternions (the length of reference*·q does not change the
 * direction or θ, so near-unit input is fine). Exact up to round-off (atan2 keeps full accuracy
 * at 0 and π). Fallback: for reference*·q = −1 (θ = 2π, no axis) the point 2π·x̂ is returned, on
 * the outer sphere where every direction is that point. NaN or ±Infinity raise a RangeError.
 */
export function rotationVector(reference: Quaternion, q: Quaternion): Vec3 {
  requireFiniteQuaternion(reference, 'reference');
  requireFiniteQuaternion(q, 'q');
  const p = multiplyUnchecked([reference[0], -reference[1], -reference[2], -reference[3]], q);
  const half = logUnitUnchecked(p);
  return [2 * half[0], 2 * half[1], 2 * half[2]];
}

/**
 * |rotationVector(reference, q)|: the angle travelled on S³ from the reference, in [0, 2π]
 * radians (unlike `angleBetween`, which is blind to the sign of q and lies in [0, π]).
 */
export function angleFrom(reference: Quaternion, q: Quaternion): number {
  const [x, y, z] = rotationVector(reference, q);
  return Math.sqrt(x * x + y * y + z * z);
}
