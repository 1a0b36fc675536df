/**
 * Orientation keys interpolated in time: the entry point the app calls per frame. Keys are
 * ⟨time, q⟩ pairs; between consecutive keys the chosen method interpolates:
 *
 * - 'lerp': the chord, not normalized (leaves S³; its rotation is nlerp's);
 * - 'nlerp': the chord renormalized;
 * - 'slerp': a chain of slerps, constant angular speed within each segment but an angular
 *   velocity that jumps at every key (C⁰: the lecture's "rough changes");
 * - 'squad': Shoemake's squad, C¹ (continuous angular velocity through the keys);
 * - 'bezier': Shoemake's quaternion Bézier by de Casteljau with slerp, C¹.
 *
 * Keys are sign-fixed first (`fixKeySigns`): every segment takes the short way, or with
 * `longPath` the long way. With `constantAngularSpeed` the curve is reparametrized to turn at one
 * constant rate over the whole time span (`withConstantAngularSpeed`); the keys are then passed at
 * other times.
 */
import { requireFinite } from '../errors';
import type { Vec3 } from '../vector';
import { angularVelocityUnchecked } from './angular-velocity';
import { fixKeySigns } from './key-signs';
import { lerpUnchecked } from './lerp';
import { nlerpUnchecked } from './nlerp';
import type { OrientationCurve, Side } from './orientation-curve';
import {
  IDENTITY,
  normalizeQuaternionOr,
  requireFiniteQuaternion,
  type Quaternion,
} from './quaternion';
import { bezierControls, quaternionBezierWithDerivative } from './quaternion-bezier';
import { slerpArc, slerpArcAngularVelocity } from './slerp';
import { squadControls, squadWithDerivative } from './squad';
import { withConstantAngularSpeed } from './constant-angular-speed';

export type InterpolationMethod = 'lerp' | 'nlerp' | 'slerp' | 'squad' | 'bezier';
export const INTERPOLATION_METHODS: readonly InterpolationMethod[] = [
  'lerp',
  'nlerp',
  'slerp',
  'squad',
  'bezier',
];

/** One orientation key: a unit quaternion [w, x, y, z] at a time (any unit: seconds, frames). */
export interface QuaternionKey {
  readonly time: number;
  readonly q: Quaternion;
}

export interface InterpolationOptions {
  /** Every segment takes the long way round (see `alignForPath`). Default false. */
  readonly longPath?: boolean;
  /** Reparametrize to constant angular speed over the whole span. Default false. */
  readonly constantAngularSpeed?: boolean;
}

export interface KeyInterpolator extends OrientationCurve {
  readonly method: InterpolationMethod;
  /** The keys as interpolated: sorted by time, equal times merged, signs fixed. */
  readonly keys: readonly QuaternionKey[];
}

/**
 * Builds the interpolator of `keys` (validated: finite times and quaternions, else RangeError).
 * Keys need not be sorted (they are, stably); of keys at the same time the last one given wins
 * (a jump has no angular velocity to show). Keys off the unit sphere by more than a few ulps (a
 * hand-edited link) are normalized, and a zero key stands for the identity; unit keys are used
 * exactly as given. No keys: the identity at time 0. One key: that
 * orientation at all times, angular velocity 0. Times outside the keys are clamped to the first
 * or last key. Building is O(n) (plus the angle table, O(n) quadratures, with
 * `constantAngularSpeed`); evaluation is O(log n).
 */
export function createKeyInterpolator(
  keys: readonly QuaternionKey[],
  method: InterpolationMethod,
  options: InterpolationOptions = {},
): KeyInterpolator {
  keys.forEach((key, i) => {
    requireFinite(key.time, `keys[${i}].time`);
    requireFiniteQuaternion(key.q, `keys[${i}].q`);
  });
  if (!INTERPOLATION_METHODS.includes(method)) {
    throw new RangeError(
      `method must be one of ${INTERPOLATION_METHODS.join(', ')}, got ${method}`,
    );
  }
  const sorted = keys
    .map((key, index) => ({ key, index }))
    .sort((a, b) => a.key.time - b.key.time || a.index - b.index)
    .map(({ key }) => key);
  const merged: QuaternionKey[] = [];
  for (const key of sorted) {
    const last = merged[merged.length - 1];
    if (last !== undefined && last.time === key.time) merged[merged.length - 1] = key;
    else merged.push(key);
  }
  if (merged.length === 0) merged.push({ time: 0, q: IDENTITY });
  const times = merged.map((key) => key.time);
  const quaternions = fixKeySigns(
    merged.map((key) => unitKey(key.q)),
    options.longPath ?? false,
  );
  const fixedKeys = times.map((time, i) => ({ time, q: quaternions[i] as Quaternion }));
  const base = keyCurve(times, quaternions, method);
  const curve = options.constantAngularSpeed === true ? withConstantAngularSpeed(base) : base;
  return {
    method,
    keys: fixedKeys,
    startTime: curve.startTime,
    endTime: curve.endTime,
    breakpoints: curve.breakpoints,
    at: (time) => curve.at(requireFinite(time, 'time')),
    angularVelocity: (time, side) => curve.angularVelocity(requireFinite(time, 'time'), side),
  };
}

/**
 * q itself when unit to a few ulps, else `normalizeQuaternionOr(q, IDENTITY)`: a zero key has no
 * direction and no neighbour to borrow one from, so it stands for the identity.
 */
function unitKey(q: Quaternion): Quaternion {
  const length = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (Math.abs(length - 1) <= 8 * Number.EPSILON) return q;
  return normalizeQuaternionOr(q, IDENTITY);
}

/** A per-segment evaluation: the rotation's quaternion and ω per unit of the segment's h. */
interface SegmentMethod {
  value(i: number, h: number): Quaternion;
  velocity(i: number, h: number): Vec3;
}

function keyCurve(
  times: readonly number[],
  keys: readonly Quaternion[],
  method: InterpolationMethod,
): OrientationCurve {
  const startTime = times[0] as number;
  const endTime = times[times.length - 1] as number;
  const last = keys.length - 1;
  const segment = segmentMethod(times, keys, method);
  /** The segment index and h ∈ [0, 1] of a time, one-sided at the keys. */
  const locate = (time: number, side: Side): { index: number; h: number } => {
    if (time <= startTime) return { index: 0, h: 0 };
    if (time >= endTime) return { index: last - 1, h: 1 };
    let low = 0;
    let high = last - 1;
    // The segment i with times[i] ≤ time < times[i+1] ('after'), or < and ≤ ('before').
    while (low < high) {
      const mid = (low + high + 1) >> 1;
      const start = times[mid] as number;
      if (side === 'after' ? start <= time : start < time) low = mid;
      else high = mid - 1;
    }
    const start = times[low] as number;
    const end = times[low + 1] as number;
    return { index: low, h: (time - start) / (end - start) };
  };
  return {
    startTime,
    endTime,
    breakpoints: times,
    at: (time) => {
      if (last === 0) return keys[0] as Quaternion;
      if (time <= startTime) return keys[0] as Quaternion;
      if (time >= endTime) return keys[last] as Quaternion;
      const { index, h } = locate(time, 'after');
      if (h === 0) return keys[index] as Quaternion;
      return segment.value(index, h);
    },
    angularVelocity: (time, side = 'after') => {
      if (last === 0) return [0, 0, 0];
      const effectiveSide: Side = time >= endTime ? 'before' : time <= startTime ? 'after' : side;
      const { index, h } = locate(time, effectiveSide);
      const w = segment.velocity(index, h);
      const span = (times[index + 1] as number) - (times[index] as number);
      return [w[0] / span, w[1] / span, w[2] / span];
    },
  };
}

function segmentMethod(
  times: readonly number[],
  keys: readonly Quaternion[],
  method: InterpolationMethod,
): SegmentMethod {
  const key = (i: number): Quaternion => keys[i] as Quaternion;
  const chordVelocity = (i: number, h: number): Vec3 => {
    const a = key(i);
    const b = key(i + 1);
    return angularVelocityUnchecked(lerpUnchecked(a, b, h), [
      b[0] - a[0],
      b[1] - a[1],
      b[2] - a[2],
      b[3] - a[3],
    ]);
  };
  switch (method) {
    case 'lerp':
      return { value: (i, h) => lerpUnchecked(key(i), key(i + 1), h), velocity: chordVelocity };
    case 'nlerp':
      return { value: (i, h) => nlerpUnchecked(key(i), key(i + 1), h), velocity: chordVelocity };
    case 'slerp':
      return {
        value: (i, h) => slerpArc(key(i), key(i + 1), h),
        velocity: (i) => slerpArcAngularVelocity(key(i), key(i + 1)),
      };
    case 'squad': {
      const { incoming, outgoing } = squadControls(keys, times);
      const evaluate = (i: number, h: number) =>
        squadWithDerivative(
          key(i),
          key(i + 1),
          outgoing[i] as Quaternion,
          incoming[i + 1] as Quaternion,
          h,
        );
      return {
        value: (i, h) => evaluate(i, h).value,
        velocity: (i, h) => {
          const { value, derivative } = evaluate(i, h);
          return angularVelocityUnchecked(value, derivative);
        },
      };
    }
    case 'bezier': {
      const { before, after } = bezierControls(keys, times);
      const evaluate = (i: number, h: number) =>
        quaternionBezierWithDerivative(
          key(i),
          after[i] as Quaternion,
          before[i + 1] as Quaternion,
          key(i + 1),
          h,
        );
      return {
        value: (i, h) => evaluate(i, h).value,
        velocity: (i, h) => {
          const { value, derivative } = evaluate(i, h);
          return angularVelocityUnchecked(value, derivative);
        },
      };
    }
  }
}

const cache = new WeakMap<readonly QuaternionKey[], Map<string, KeyInterpolator>>();

/**
 * The orientation of `keys` at `time` by `method`: `createKeyInterpolator(keys, method,
 * options).at(time)`, with the interpolator cached per keys array (scene values are immutable, so
 * the same array means the same keys) and options: per-frame calls cost one O(log n) evaluation.
 */
export function interpolateKeys(
  keys: readonly QuaternionKey[],
  time: number,
  method: InterpolationMethod,
  options: InterpolationOptions = {},
): Quaternion {
  return cachedInterpolator(keys, method, options).at(requireFinite(time, 'time'));
}

/**
 * The rotation `interpolateKeys` stands for at `time`, always a unit quaternion: what an object
 * is drawn with. For 'lerp' that is its chord normalized, which is exactly nlerp (the same
 * rotation path, the same angular velocity, so also under `constantAngularSpeed`), with nlerp's
 * fallback where the chord passes through 0 (two equal keys the long way round: the segment's
 * first key, see `normalizeQuaternionOr`). The other methods are unit already (to a few ulps) and
 * are returned as `interpolateKeys` gives them. The raw lerp chord stays in `interpolateKeys`,
 * for the ghosts that show how lerp leaves the sphere.
 */
export function rotationOfKeys(
  keys: readonly QuaternionKey[],
  time: number,
  method: InterpolationMethod,
  options: InterpolationOptions = {},
): Quaternion {
  return interpolateKeys(keys, time, method === 'lerp' ? 'nlerp' : method, options);
}

/** The world-frame angular velocity of `interpolateKeys` at `time` (radians per unit of time). */
export function angularVelocityOfKeys(
  keys: readonly QuaternionKey[],
  time: number,
  method: InterpolationMethod,
  options: InterpolationOptions = {},
  side: Side = 'after',
): Vec3 {
  return cachedInterpolator(keys, method, options).angularVelocity(
    requireFinite(time, 'time'),
    side,
  );
}

function cachedInterpolator(
  keys: readonly QuaternionKey[],
  method: InterpolationMethod,
  options: InterpolationOptions,
): KeyInterpolator {
  let byOptions = cache.get(keys);
  if (byOptions === undefined) {
    byOptions = new Map();
    cache.set(keys, byOptions);
  }
  const name = `${method}|${options.longPath === true}|${options.constantAngularSpeed === true}`;
  let interpolator = byOptions.get(name);
  if (interpolator === undefined) {
    interpolator = createKeyInterpolator(keys, method, options);
    byOptions.set(name, interpolator);
  }
  return interpolator;
}
