/**
 * The axis–angle form of a rotation: a unit axis n and an angle α (right-hand rule), the unit
 * quaternion q = [cos(α/2), sin(α/2)·n] (Shoemake 1985, "Animating rotation with quaternion
 * curves", SIGGRAPH, §3).
 */
import { requireFinite, requireFiniteVec3 } from '../errors';
import { radians, type Radians } from '../units';
import { X_AXIS, type Vec3 } from '../vector';
import { requireFiniteQuaternion, type Quaternion } from './quaternion';

export interface AxisAngle {
  /** Unit rotation axis. */
  readonly axis: Vec3;
  /** Rotation angle about `axis` in radians, in [0, π] when produced by `toAxisAngle`. */
  readonly angle: Radians;
}

/**
 * q = [cos(α/2), sin(α/2)·n] for the axis `axis` (normalized here, so any length > 0 works) and the
 * angle `angle` in radians (any finite value; angles differing by 4π give the same quaternion, by
 * 2π its negative, i.e. the same rotation). Agrees with three.js `setFromAxisAngle` for unit axes.
 *
 * Degenerate input: a zero axis has no direction; the result is the identity (no rotation).
 */
export function fromAxisAngle(axis: Vec3, angle: Radians): Quaternion {
  requireFiniteVec3(axis, 'axis');
  requireFinite(angle, 'angle');
  const length = Math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (length === 0) return [1, 0, 0, 0];
  const k = Math.sin(angle / 2) / length;
  return [Math.cos(angle / 2), axis[0] * k, axis[1] * k, axis[2] * k];
}

/**
 * The axis and angle of the rotation q, with the angle in [0, π]: of q and −q the one with w ≥ 0
 * is used, and α = 2·atan2(|v|, |w|). atan2 keeps full relative accuracy near 0 and π, where
 * acos(w) would lose half the digits. Any non-zero length of q works (the ratio |v|/|w| is used).
 * At exactly 180° the axis is the one of ±n whose first non-zero component is positive.
 *
 * Degenerate input: the identity (and the zero quaternion) has no axis; the result is
 * { axis: [1, 0, 0], angle: 0 }.
 */
export function toAxisAngle(q: Quaternion): AxisAngle {
  requireFiniteQuaternion(q, 'q');
  const [w, x, y, z] = q;
  const vectorLength = Math.sqrt(x * x + y * y + z * z);
  if (vectorLength === 0) return { axis: X_AXIS, angle: radians(0) };
  // At exactly 180° (w = 0) n and −n are the same rotation: the axis with its first non-zero
  // component positive is taken, so q and −q report the same one.
  const leading = x !== 0 ? x : y !== 0 ? y : z;
  const sign = w < 0 || (w === 0 && leading < 0) ? -1 : 1;
  const k = sign / vectorLength;
  return {
    axis: [x * k, y * k, z * k],
    angle: radians(2 * Math.atan2(vectorLength, Math.abs(w))),
  };
}
