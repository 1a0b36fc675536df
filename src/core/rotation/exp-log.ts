/**
 * The quaternion exponential and logarithm (Shoemake 1985, §5; Kim, Kim and Shin 1995):
 * exp([w, v]) = e^w [cos|v|, sin|v|·v/|v|] and log(q) = [ln|q|, atan2(|v|, w)·v/|v|]. For unit
 * quaternions log is the pure quaternion [0, (α/2)·n] of the rotation by α about n, and
 * q^t = exp(t·log q) turns by t·α about the same axis: the building block of squad.
 */
import { requireFinite, requireFiniteVec3 } from '../errors';
import type { Vec3 } from '../vector';
import { requireFiniteQuaternion, type Quaternion } from './quaternion';

/**
 * exp(q) = e^w [cos|v|, sin|v|·v/|v|]; relative error a few ulps (sin|v|/|v| is evaluated as a
 * quotient, exact in the limit |v| → 0, where it is taken as 1).
 */
export function exp(q: Quaternion): Quaternion {
  requireFiniteQuaternion(q, 'q');
  const e = Math.exp(q[0]);
  const [c, x, y, z] = expPureUnchecked([q[1], q[2], q[3]]);
  return [e * c, e * x, e * y, e * z];
}

/**
 * The principal logarithm log(q) = [ln|q|, atan2(|v|, w)·v/|v|], with the vector part's length in
 * [0, π]; exp(log q) = q for every q ≠ 0 (to a few ulps).
 *
 * No solution for q = 0 (ln 0): the result is `null`. Degenerate input: a negative real q = [w, 0]
 * (w < 0, the rotation by 2π) has no axis; [ln|w|, π, 0, 0] is returned.
 */
export function log(q: Quaternion): Quaternion | null {
  requireFiniteQuaternion(q, 'q');
  const length = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (length === 0) return null;
  const [x, y, z] = logUnitUnchecked(q);
  return [Math.log(length), x, y, z];
}

/**
 * exp([0, v]) = [cos|v|, sin|v|·v/|v|]: the unit quaternion of the rotation by 2|v| about v/|v|.
 * `v` is half the rotation vector.
 */
export function expPure(v: Vec3): Quaternion {
  requireFiniteVec3(v, 'v');
  return expPureUnchecked(v);
}

/**
 * The vector part of log(q/|q|), atan2(|v|, w)·v/|v|: half the rotation vector of q, of length in
 * [0, π]. The length of q does not matter. Fallbacks as for `log`: 0 for the identity, [π, 0, 0]
 * for a negative real q.
 */
export function logUnit(q: Quaternion): Vec3 {
  requireFiniteQuaternion(q, 'q');
  return logUnitUnchecked(q);
}

/** q^t = exp(t·log q) for a unit quaternion q: the rotation of q scaled to t times its angle. */
export function power(q: Quaternion, t: number): Quaternion {
  requireFiniteQuaternion(q, 'q');
  requireFinite(t, 't');
  const v = logUnitUnchecked(q);
  return expPureUnchecked([v[0] * t, v[1] * t, v[2] * t]);
}

/** @internal */
export function expPureUnchecked(v: Vec3): Quaternion {
  const angle = vectorLength(v[0], v[1], v[2]);
  const k = angle === 0 ? 1 : Math.sin(angle) / angle;
  return [Math.cos(angle), v[0] * k, v[1] * k, v[2] * k];
}

/** @internal */
export function logUnitUnchecked(q: Quaternion): Vec3 {
  const [w, x, y, z] = q;
  if (x === 0 && y === 0 && z === 0) return w < 0 ? [Math.PI, 0, 0] : [0, 0, 0];
  // A vector part too short to square (below ≈1e-150) is scaled up by 2⁶⁰⁰, exactly, so that its
  // direction keeps full precision; the unit direction is taken first, then the angle, since
  // angle/length would overflow for subnormal lengths.
  const k = Math.abs(x) + Math.abs(y) + Math.abs(z) < 1e-150 ? 2 ** 600 : 1;
  const [sx, sy, sz] = [x * k, y * k, z * k];
  const scaledLength = Math.sqrt(sx * sx + sy * sy + sz * sz);
  const angle = Math.atan2(scaledLength / k, w);
  return [(sx / scaledLength) * angle, (sy / scaledLength) * angle, (sz / scaledLength) * angle];
}

/**
 * √(x² + y² + z²) without underflow: squares of components below ≈1e-154 vanish, so tiny vectors
 * (a rotation by 1e-200 rad is still a rotation) are measured by Math.hypot instead.
 */
function vectorLength(x: number, y: number, z: number): number {
  const length = Math.sqrt(x * x + y * y + z * z);
  return length < 1e-150 ? Math.hypot(x, y, z) : length;
}
