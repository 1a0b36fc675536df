/**
 * Angular velocity of a quaternion path q(h): the vector ω whose direction is the instantaneous
 * rotation axis (world frame) and whose length is the angular speed, from the exact derivative q′:
 *
 *   ω = 2·vec(q′ q*) / |q|²
 *
 * (for unit q the familiar ω = 2 q′ q*; a non-unit q stands for the rotation of q/|q|, and the
 * scalar part of q′q* only measures the change of |q|, so lerp and nlerp have the same ω).
 */
import type { Vec3 } from '../vector';
import { multiplyUnchecked, requireFiniteQuaternion, type Quaternion } from './quaternion';

/**
 * ω = 2·vec(q′q*)/|q|², world frame, radians per unit of the parameter q′ is taken with respect
 * to. Exact up to a few ulps. Degenerate input: q = 0 stands for no rotation; ω = 0.
 */
export function angularVelocity(q: Quaternion, derivative: Quaternion): Vec3 {
  requireFiniteQuaternion(q, 'q');
  requireFiniteQuaternion(derivative, 'derivative');
  return angularVelocityUnchecked(q, derivative);
}

/** @internal */
export function angularVelocityUnchecked(q: Quaternion, derivative: Quaternion): Vec3 {
  const lengthSquared = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(lengthSquared > 0)) return [0, 0, 0];
  const product = multiplyUnchecked(derivative, [q[0], -q[1], -q[2], -q[3]]);
  const k = 2 / lengthSquared;
  return [product[1] * k, product[2] * k, product[3] * k];
}
