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
