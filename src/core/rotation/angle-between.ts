/**
 * The angle between two rotations: the angle of the rotation a⁻¹b that takes one to the other,
 * in [0, π]. Since q and −q are the same rotation, the answer must not depend on their signs.
 */
import { radians, type Radians } from '../units';
import { multiplyUnchecked, requireFiniteQuaternion, type Quaternion } from './quaternion';

/**
 * α = 2·atan2(|vec(a* b)|, |scalar(a* b)|) ∈ [0, π]: the absolute value of the scalar part picks the
 * nearer of ±b (the double cover), and atan2 of the two parts is accurate to a few ulps everywhere,
 * also at 0 and π where acos(|a·b|) loses half its digits. Independent of the lengths of a and b
 * (two zero quaternions give 0). Units: radians.
 */
export function angleBetween(a: Quaternion, b: Quaternion): Radians {
  requireFiniteQuaternion(a, 'a');
  requireFiniteQuaternion(b, 'b');
  const c = multiplyUnchecked([a[0], -a[1], -a[2], -a[3]], b);
  const vectorLength = Math.sqrt(c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
  return radians(2 * Math.atan2(vectorLength, Math.abs(c[0])));
}
