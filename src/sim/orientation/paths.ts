/**
 * The orientation of a keyed object along the timeline, for every interpolation method at once:
 * what the ghosts, the sphere traces, the S³ picture and the orientation plots all draw. Plain
 * TypeScript over the rotation core (no three.js), so the panel's plots and the 3D layer show
 * the very same numbers.
 *
 * Keys are placed in time by their frame: key i is reached at frame kᵢ and the interpolation
 * parameter runs over frames (the core's `interpolateKeys` with time = frame).
 */
import { logUnitUnchecked } from '../../core/rotation/exp-log';
import { multiplyUnchecked, type Quaternion } from '../../core/rotation/quaternion';
import {
  angularVelocityOfKeys,
  interpolateKeys,
  type QuaternionKey,
} from '../../core/rotation/interpolate-keys';
import type { Vec3 } from '../../core/vector';
import type { OrientationMethod, OrientationSpec } from '../scene';

/** Most samples drawn along a timeline; a longer timeline is sampled, not every frame. */
export const MAX_PATH_SAMPLES = 480;

/** The sample frames: every frame when there are few, else MAX_PATH_SAMPLES evenly, both ends in. */
export function sampleFrames(frames: number, maxSamples = MAX_PATH_SAMPLES): number[] {
  const count = Math.max(1, Math.min(Math.ceil(frames), maxSamples));
  const result: number[] = [];
  for (let i = 0; i <= count; i++) result.push((frames * i) / count);
  return result;
}

const timed = new WeakMap<OrientationSpec['keys'], readonly QuaternionKey[]>();

/**
 * The keys as the core wants them, time = frame. One array per keys array of the scene (scene
 * values are immutable), so the core's interpolator cache, keyed by that array, is hit on every
 * frame instead of rebuilding the interpolator.
 */
export function timedKeys(spec: OrientationSpec): readonly QuaternionKey[] {
  let keys = timed.get(spec.keys);
  if (keys === undefined) {
    keys = spec.keys.map((key) => ({ time: key.frame, q: key.q }));
    timed.set(spec.keys, keys);
  }
  return keys;
}

/** What one method gives at one frame. */
export interface OrientationAt {
  /** The interpolated quaternion as the method returns it (lerp's is not of unit length). */
  readonly q: Quaternion;
  /** The rotation it stands for, q/|q|. */
  readonly rotation: Quaternion;
  /** |q|: 1 on the unit sphere, below 1 where lerp cuts through the inside of S³. */
  readonly norm: number;
}

/**
 * The orientation by `method` at `frame`, honouring the spec's long-path choice; null with no
 * keys. Before the first key and after the last, the nearest key holds (the core clamps time).
 */
export function orientationAt(
  spec: OrientationSpec,
  frame: number,
  method: OrientationMethod,
): OrientationAt | null {
  const keys = timedKeys(spec);
  if (keys.length === 0) return null;
  return describe(interpolateKeys(keys, frame, method, { longPath: spec.longPath }));
}

/**
 * Angular speed |ω| by `method` at `frame`, radians per frame, from the core's exact angular
 * velocity (just after the frame at a key, where a slerp chain's jumps); 0 with fewer than two
 * keys.
 */
export function angularSpeedAt(
  spec: OrientationSpec,
  frame: number,
  method: OrientationMethod,
): number {
  const keys = timedKeys(spec);
  if (keys.length < 2) return 0;
  const [x, y, z] = angularVelocityOfKeys(keys, frame, method, { longPath: spec.longPath });
  return Math.sqrt(x * x + y * y + z * z);
}

/** A method's path over the timeline, one entry per sample frame. */
export interface OrientationPath {
  readonly method: OrientationMethod;
  readonly frames: readonly number[];
  readonly samples: readonly OrientationAt[];
  /** Radians per frame, exact (from the core's angular velocity, not differences of samples). */
  readonly angularSpeed: readonly number[];
}

/** Sample `method` at `frames`; null with no keys. */
export function orientationPath(
  spec: OrientationSpec,
  method: OrientationMethod,
  frames: readonly number[],
): OrientationPath | null {
  const keys = timedKeys(spec);
  if (keys.length === 0) return null;
  const options = { longPath: spec.longPath };
  const samples = frames.map((f) => describe(interpolateKeys(keys, f, method, options)));
  const angularSpeed = frames.map((f) => {
    if (keys.length < 2) return 0;
    const [x, y, z] = angularVelocityOfKeys(keys, f, method, options);
    return Math.sqrt(x * x + y * y + z * z);
  });
  return { method, frames, samples, angularSpeed };
}

/**
 * The rotation vector of q relative to `reference`: r = 2·log(reference*·q) = θ·n with
 * θ = 2·atan2(|v|, w) ∈ [0, 2π] (the sign of w is kept, so −q lands at 2π − θ on the opposite
 * side: S³ is the ball of radius 2π with its outer sphere one point). Both unit quaternions.
 * Exact up to round-off (atan2 keeps full accuracy at 0 and π). Fallback: for p = −1 (θ = 2π,
 * no axis) the point 2π·x̂ is returned, on the outer sphere where every direction is that point.
 */
export function rotationVector(reference: Quaternion, q: Quaternion): Vec3 {
  const p = multiplyUnchecked([reference[0], -reference[1], -reference[2], -reference[3]], q);
  const half = logUnitUnchecked(p);
  return [2 * half[0], 2 * half[1], 2 * half[2]];
}

/** |rotationVector(reference, q)|: the angle travelled on S³ from the reference, in [0, 2π]. */
export function angleFrom(reference: Quaternion, q: Quaternion): number {
  const [x, y, z] = rotationVector(reference, q);
  return Math.sqrt(x * x + y * y + z * z);
}

function describe(q: Quaternion): OrientationAt {
  const norm = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  // lerp's q passes through 0 only for two opposite keys exactly at the midpoint (q₂ = −q₁, which
  // shortest-path lerp never meets); the identity is shown there rather than a NaN.
  const rotation: Quaternion =
    norm > 0 ? [q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm] : [1, 0, 0, 0];
  return { q, rotation, norm };
}
