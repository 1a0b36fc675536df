/**
 * The data every smoother takes: positions Pᵢ sampled at equal steps (the lecture's chain
 * {Pᵢ}, i = 0 … N), as readonly tuples, plus helpers to split them into coordinate channels
 * (each filtered on its own: every smoother here is applied to x, y and z independently).
 */
import { requireFinite } from '../errors';
import type { Vec3 } from '../vector';

/**
 * Checks a list of samples at the public boundary: every coordinate finite, else a RangeError
 * naming the sample and coordinate. Returns the list.
 */
export function requireFiniteSamples(points: readonly Vec3[], name = 'points'): readonly Vec3[] {
  for (let i = 0; i < points.length; i++) {
    const p = points[i]!;
    if (
      p.length !== 3 ||
      !Number.isFinite(p[0]) ||
      !Number.isFinite(p[1]) ||
      !Number.isFinite(p[2])
    ) {
      throw new RangeError(`${name}[${i}] must be three finite numbers, got [${p.join(', ')}]`);
    }
  }
  return points;
}

/** A positive integer parameter (passes, window, control points), else a RangeError. */
export function requireCount(value: number, name: string, minimum: number): number {
  requireFinite(value, name);
  if (!Number.isInteger(value) || value < minimum) {
    throw new RangeError(`${name} must be an integer ≥ ${minimum}, got ${value}`);
  }
  return value;
}

/** A positive finite number (a width, a cutoff), else a RangeError. */
export function requirePositive(value: number, name: string): number {
  requireFinite(value, name);
  if (!(value > 0)) throw new RangeError(`${name} must be positive, got ${value}`);
  return value;
}

/**
 * Samples stored as three coordinate arrays (x, y, z): the allocation-free form of the
 * smoothers for large captures (10⁵ samples as Vec3 tuples cost more to allocate than to filter;
 * see bench/smoothing.ts). Every smoother has a `…Channels` form that takes and returns these.
 */
export interface Channels {
  readonly x: Float64Array;
  readonly y: Float64Array;
  readonly z: Float64Array;
}

/** Checks that the three channels have one length and only finite values (RangeError). */
export function requireFiniteChannels(channels: Channels, name = 'channels'): Channels {
  const n = channels.x.length;
  if (channels.y.length !== n || channels.z.length !== n) {
    throw new RangeError(`${name}: x, y and z differ in length`);
  }
  for (const axis of ['x', 'y', 'z'] as const) {
    const c = channels[axis];
    for (let i = 0; i < n; i++) {
      if (!Number.isFinite(c[i]!))
        throw new RangeError(`${name}.${axis}[${i}] must be a finite number, got ${c[i]}`);
    }
  }
  return channels;
}

/**
 * Checks a list of times: every entry finite, else a RangeError naming it. The message is only
 * built for the failing entry (building one per sample would cost more than the smoothing).
 */
export function requireFiniteTimes(times: ArrayLike<number>, name = 'times'): void {
  for (let i = 0; i < times.length; i++) {
    if (!Number.isFinite(times[i]!)) {
      throw new RangeError(`${name}[${i}] must be a finite number, got ${String(times[i])}`);
    }
  }
}

/** Three zero channels of n samples (the `out` of an `…Into` smoother). */
export function createChannels(n: number): Channels {
  return { x: new Float64Array(n), y: new Float64Array(n), z: new Float64Array(n) };
}

/**
 * Checks the `out` of an `…Into` smoother: three arrays of the input's length, none of them an
 * input array (filtering in place would read values already overwritten), else RangeError.
 */
export function requireOutputChannels(out: Channels, input: Channels, name = 'out'): Channels {
  const n = input.x.length;
  if (out.x.length !== n || out.y.length !== n || out.z.length !== n) {
    throw new RangeError(`${name}: x, y and z must have the input's length ${n}`);
  }
  for (const o of [out.x, out.y, out.z]) {
    if (o === input.x || o === input.y || o === input.z) {
      throw new RangeError(`${name} must not be an input channel (no filtering in place)`);
    }
  }
  if (out.x === out.y || out.y === out.z || out.x === out.z) {
    throw new RangeError(`${name}: x, y and z must be three different arrays`);
  }
  return out;
}

/** Vec3 samples as channels. */
export function channelsOf(points: readonly Vec3[]): Channels {
  const [x, y, z] = toChannels(points);
  return { x, y, z };
}

/** Channels as Vec3 samples. */
export const pointsOf = (channels: Channels): Vec3[] =>
  fromChannels(channels.x, channels.y, channels.z);

/** @internal The same operation on each channel (axis 0, 1, 2). */
export const mapEachChannel = (
  channels: Channels,
  operation: (channel: Float64Array, axis: number) => Float64Array,
): Channels => ({
  x: operation(channels.x, 0),
  y: operation(channels.y, 1),
  z: operation(channels.z, 2),
});

/** @internal The three coordinate channels of the samples. */
export function toChannels(points: readonly Vec3[]): [Float64Array, Float64Array, Float64Array] {
  const n = points.length;
  const x = new Float64Array(n);
  const y = new Float64Array(n);
  const z = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const p = points[i]!;
    x[i] = p[0];
    y[i] = p[1];
    z[i] = p[2];
  }
  return [x, y, z];
}

/** @internal Samples from three channels. */
export function fromChannels(x: Float64Array, y: Float64Array, z: Float64Array): Vec3[] {
  const out = new Array<Vec3>(x.length);
  for (let i = 0; i < x.length; i++) out[i] = [x[i]!, y[i]!, z[i]!];
  return out;
}

/** @internal Applies a channel operation to x, y and z. */
export function mapChannels(
  points: readonly Vec3[],
  operation: (channel: Float64Array) => Float64Array,
): Vec3[] {
  const [x, y, z] = toChannels(points);
  return fromChannels(operation(x), operation(y), operation(z));
}
