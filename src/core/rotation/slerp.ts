/**
 * Spherical linear interpolation (Shoemake 1985, §4), the lecture's
 *
 *   SLERP(q₁, q₂, u) = sin((1 − u)θ)/sin θ · q₁ + sin(uθ)/sin θ · q₂,   cos θ = q₁·q₂,
 *
 * the great arc of S³ from q₁ to q₂ traversed at constant speed: the rotation angle from q₁ is
 * exactly u times the whole angle 2θ, about one fixed axis.
 */
import { requireFinite } from '../errors';
import { SLERP_SMALL_ANGLE } from '../tolerance';
import type { Vec3 } from '../vector';
import { logUnitUnchecked } from './exp-log';
import { nlerpUnchecked } from './nlerp';
import { multiplyUnchecked, requireFiniteQuaternion, type Quaternion } from './quaternion';
import { rotateVectorUnchecked } from './rotate-vector';
import { alignForPathUnchecked, type PathOptions } from './shortest-path';

/**
 * The lecture's SLERP from q₁ to q₂′ = ±q₂, the sign chosen by `alignForPath` (the shortest path,
 * or with `longPath` the other arc). q₁, q₂ must be unit quaternions. u ∈ [0, 1] interpolates;
 * other finite values extrapolate along the same great circle.
 *
 * - θ is computed as 2·atan2(|q₁ − q₂′|, |q₁ + q₂′|) and sin θ as |q₁ − q₂′|·|q₁ + q₂′|/2, both
 *   accurate to a few ulps for every θ ∈ [0, π]; acos(q₁·q₂) loses half the digits near 0.
 * - Exact at the ends: u = 0 returns q₁ and u = 1 returns q₂′ (the same rotation as q₂).
 * - θ < SLERP_SMALL_ANGLE: nlerp instead (lerp, then renormalize), whose angle differs from
 *   slerp's by O(θ³) < 1e-18 there; the quotient of two tiny sines is avoided.
 * - For unit inputs the result is unit to a few ulps; the lecture's "normalize the result" is only
 *   needed for inputs that are not unit, so it is not done (tests measure the norm).
 * - 180° rotations (θ = π/2 on S³) are ordinary. Near the antipode (sin θ < SLERP_SMALL_ANGLE,
 *   only on the long path) the arc is written cos(uθ)·q₁ + sin(uθ)·p with p the unit direction of
 *   q₁ + q₂′ orthogonal to q₁. For q₂′ = −q₁ exactly (the long path between equal rotations: a full
 *   turn) every great circle through q₁ qualifies; the full turn about q₁'s own x axis is taken,
 *   p = q₁·[0, 1, 0, 0].
 *
 * Error: a few ulps away from the antipode; near it the problem itself is ill-conditioned (a
 * perturbation δ of q₂ turns the arc's plane by δ/sin θ) and so is any formula.
 */
export function slerp(
  q1: Quaternion,
  q2: Quaternion,
  u: number,
  options: PathOptions = {},
): Quaternion {
  requireFiniteQuaternion(q1, 'q1');
  requireFiniteQuaternion(q2, 'q2');
  requireFinite(u, 'u');
  return slerpArc(q1, alignForPathUnchecked(q1, q2, options.longPath ?? false), u);
}

/**
 * @internal The lecture's formula on the arc from q1 to q2 exactly as given (no sign choice), for
 * chains whose keys have been sign-fixed already.
 */
export function slerpArc(q1: Quaternion, q2: Quaternion, u: number): Quaternion {
  if (u === 0) return q1;
  if (u === 1) return q2;
  const difference = chordLength(q1, q2, -1);
  const sum = chordLength(q1, q2, 1);
  const theta = 2 * Math.atan2(difference, sum);
  if (theta < SLERP_SMALL_ANGLE) return nlerpUnchecked(q1, q2, u);
  const sinTheta = (difference * sum) / 2;
  if (sinTheta < SLERP_SMALL_ANGLE) return antipodalArc(q1, q2, u, theta);
  const a = Math.sin((1 - u) * theta) / sinTheta;
  const b = Math.sin(u * theta) / sinTheta;
  return [
    a * q1[0] + b * q2[0],
    a * q1[1] + b * q2[1],
    a * q1[2] + b * q2[2],
    a * q1[3] + b * q2[3],
  ];
}

/**
 * The world-frame angular velocity of slerp(q₁, q₂, u) per unit of u, constant along the arc:
 * 2θ times the rotation axis of q₂′q₁* (radians per unit u; divide by the duration for time).
 * Exactly the derivative: q(u) = exp(u·log(q₂′q₁*))·q₁, so ω = 2·log(q₂′q₁*).
 */
export function slerpAngularVelocity(
  q1: Quaternion,
  q2: Quaternion,
  options: PathOptions = {},
): Vec3 {
  requireFiniteQuaternion(q1, 'q1');
  requireFiniteQuaternion(q2, 'q2');
  return slerpArcAngularVelocity(q1, alignForPathUnchecked(q1, q2, options.longPath ?? false));
}

/** @internal As `slerpAngularVelocity` on the arc to q2 as given (no sign choice). */
export function slerpArcAngularVelocity(q1: Quaternion, q2: Quaternion): Vec3 {
  // The body-frame log of q₁*q₂ carries the same fallback axis as `slerpArc` at the antipode
  // (q₁'s own x axis); rotating it by q₁ gives the world frame.
  const body = logUnitUnchecked(multiplyUnchecked([q1[0], -q1[1], -q1[2], -q1[3]], q2));
  return rotateVectorUnchecked(q1, [2 * body[0], 2 * body[1], 2 * body[2]]);
}

/** |q1 + sign·q2|, summed so that a near-cancelling pair loses nothing (Sterbenz). */
function chordLength(q1: Quaternion, q2: Quaternion, sign: 1 | -1): number {
  const w = q1[0] + sign * q2[0];
  const x = q1[1] + sign * q2[1];
  const y = q1[2] + sign * q2[2];
  const z = q1[3] + sign * q2[3];
  return Math.sqrt(w * w + x * x + y * y + z * z);
}

/** The arc cos(uθ)·q₁ + sin(uθ)·p near the antipode; see `slerp`. */
function antipodalArc(q1: Quaternion, q2: Quaternion, u: number, theta: number): Quaternion {
  // q₂ − cos θ·q₁ = h − (q₁·h)·q₁ with h = q₁ + q₂ (computed exactly when q₂ ≈ −q₁): Gram–Schmidt
  // on the short vector h, free of the cancellation in q₂ − cos θ·q₁.
  const h: Quaternion = [q1[0] + q2[0], q1[1] + q2[1], q1[2] + q2[2], q1[3] + q2[3]];
  const k = q1[0] * h[0] + q1[1] * h[1] + q1[2] * h[2] + q1[3] * h[3];
  let p: Quaternion = [h[0] - k * q1[0], h[1] - k * q1[1], h[2] - k * q1[2], h[3] - k * q1[3]];
  let length = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + p[3] * p[3]);
  if (length === 0) {
    p = multiplyUnchecked(q1, [0, 1, 0, 0]);
    length = 1;
  }
  const c = Math.cos(u * theta);
  const s = Math.sin(u * theta) / length;
  return [c * q1[0] + s * p[0], c * q1[1] + s * p[1], c * q1[2] + s * p[2], c * q1[3] + s * p[3]];
}
