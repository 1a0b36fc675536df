/**
 * The orientation of a keyed object along the timeline, for every interpolation method at once:
 * what the ghosts, the sphere traces, the S³ picture and the orientation plots all draw. Plain
 * TypeScript over the rotation core (no three.js), so the panel's plots and the 3D layer show
 * the very same numbers.
 *
 * Keys are placed in time by their frame: key i is reached at frame kᵢ and the interpolation
 * parameter runs over frames (the core's `interpolateKeys` with time = frame).
 */
import { norm, type Quaternion } from '../../core/rotation/quaternion';
import {
  angularVelocityOfKeys,
  interpolateKeys,
  rotationOfKeys,
  type InterpolationOptions,
  type QuaternionKey,
} from '../../core/rotation/interpolate-keys';
import { memoPerValue } from '../memo';
import type { OrientationKey, OrientationMethod, OrientationSpec } from '../scene';

/** Most samples drawn along a timeline; a longer timeline is sampled, not every frame. */
export const MAX_PATH_SAMPLES = 480;

/** The sample frames: every frame when there are few, else MAX_PATH_SAMPLES evenly, both ends in. */
export function sampleFrames(frames: number, maxSamples = MAX_PATH_SAMPLES): number[] {
  const count = Math.max(1, Math.min(Math.ceil(frames), maxSamples));
  const result: number[] = [];
  for (let i = 0; i <= count; i++) result.push((frames * i) / count);
  return result;
}

const quaternionKeysOf = memoPerValue((keys: readonly OrientationKey[]): readonly QuaternionKey[] =>
  keys.map((key) => ({ time: key.frame, q: key.q })),
);

/**
 * The keys as the core wants them, time = frame. One array per keys array of the scene (scene
 * values are immutable), so the core's interpolator cache, keyed by that array, is hit on every
 * frame instead of rebuilding the interpolator.
 */
export const timedKeys = (spec: OrientationSpec): readonly QuaternionKey[] =>
  quaternionKeysOf(spec.keys);

/** What one method gives at one frame. */
export interface OrientationAt {
  /** The interpolated quaternion as the method returns it (lerp's is not of unit length). */
  readonly q: Quaternion;
  /**
   * The rotation it stands for, a unit quaternion (core `rotationOfKeys`): q itself for every
   * method but lerp, whose chord is normalized, with the core's one fallback where it passes
   * through 0 (two equal keys the long way round).
   */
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
  return describe(keys, frame, method, { longPath: spec.longPath });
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
  const samples = frames.map((f) => describe(keys, f, method, options));
  const angularSpeed = frames.map((f) => {
    if (keys.length < 2) return 0;
    const [x, y, z] = angularVelocityOfKeys(keys, f, method, options);
    return Math.sqrt(x * x + y * y + z * z);
  });
  return { method, frames, samples, angularSpeed };
}

function describe(
  keys: readonly QuaternionKey[],
  frame: number,
  method: OrientationMethod,
  options: InterpolationOptions,
): OrientationAt {
  const q = interpolateKeys(keys, frame, method, options);
  const rotation = method === 'lerp' ? rotationOfKeys(keys, frame, method, options) : q;
  return { q, rotation, norm: norm(q) };
}
