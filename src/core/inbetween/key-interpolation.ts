/**
 * Inbetweens of key shapes with the same number of points (the lecture's case: "the
 * interpolation is quite straightforward if the shapes to be interpolated have the same number of
 * controlling points ... linear interpolation can be used"). The same routine interpolates the
 * control points of shapes of the same curve type (two cubic Bézier paths of equal count): the
 * inbetween is then the Bézier path of the interpolated control points.
 *
 * With more than two keys each point follows, in time, either the polyline through its keyed
 * positions (`'linear'`) or a Catmull-Rom spline through them (`'catmull-rom'`): a cubic Hermite
 * per key interval [tᵢ, tᵢ₊₁] with the tangent in time mᵢ = (Pᵢ₊₁ − Pᵢ₋₁)/(tᵢ₊₁ − tᵢ₋₁) at inner
 * keys and the one-sided difference at the end keys. For equally spaced keys this is exactly the
 * uniform Catmull-Rom (tension ½) with three.js's end extrapolation P₋₁ = 2P₀ − P₁ (tested against
 * `createCatmullRom`); for unequal spacing the tangents are per unit time, so a point's velocity is
 * continuous across a key (C¹ in time).
 *
 * Timing: each key interval has a distance–time function τ from `core/speed` (default constant
 * speed): at time t in [tᵢ, tᵢ₊₁] the local time λ = (t − tᵢ)/(tᵢ₊₁ − tᵢ) becomes the segment
 * parameter σ = τ(λ). Velocities are exact: dP/dt = (dP/dσ) · τ′(λ) / (tᵢ₊₁ − tᵢ).
 *
 * Domain: key times strictly increasing, finite; t outside [t₀, tₙ] is clamped. Units: times in
 * any unit (frames in the app), positions in scene units, velocities in units per time unit.
 * Failures are typed: fewer than one key, counts, kinds or closedness that differ, key times not
 * strictly increasing.
 */
import type { DistanceTime } from '../speed/distance-time';
import { constantSpeed } from '../speed/constant-speed';
import { checkShape, failure, type InbetweenFailure, type KeyShape, type Point2 } from './shape';

export interface ShapeKey {
  /** Time of the key (frames in the app). */
  readonly time: number;
  readonly shape: KeyShape;
}

export type TimeInterpolation = 'linear' | 'catmull-rom';

export interface KeyInterpolationOptions {
  readonly method?: TimeInterpolation;
  /** One distance–time function for every interval, or one per interval (keys − 1). */
  readonly timing?: DistanceTime | readonly DistanceTime[];
}

export type KeyInterpolationResult =
  | { readonly ok: true; readonly shape: KeyShape; readonly velocities: readonly Point2[] }
  | InbetweenFailure;

/** Check that keys can be interpolated point by point; null when they can. */
export function checkSameCountKeys(keys: readonly ShapeKey[]): InbetweenFailure | null {
  if (keys.length === 0) return failure('too-few-keys', 'no key shapes');
  const first = keys[0]!.shape;
  for (let i = 0; i < keys.length; i++) {
    const key = keys[i]!;
    if (!Number.isFinite(key.time)) {
      throw new RangeError(`keys[${i}].time must be a finite number, got ${String(key.time)}`);
    }
    const bad = checkShape(key.shape, `keys[${i}].shape`);
    if (bad) return bad;
    if (key.shape.points.length !== first.points.length) {
      return failure(
        'count-mismatch',
        `key ${i} has ${key.shape.points.length} points, key 0 has ${first.points.length}: resample them (resampled mode)`,
      );
    }
    if (key.shape.kind !== first.kind) {
      return failure('kind-mismatch', `key ${i} is a ${key.shape.kind}, key 0 a ${first.kind}`);
    }
    if (key.shape.closed !== first.closed) {
      return failure('closedness-mismatch', `key ${i} and key 0 differ in being closed`);
    }
    if (i > 0 && !(key.time > keys[i - 1]!.time)) {
      return failure(
        'key-times',
        `key times must increase: key ${i} at ${key.time} follows ${keys[i - 1]!.time}`,
      );
    }
  }
  return null;
}

function timingOf(options: KeyInterpolationOptions, interval: number): DistanceTime {
  const timing = options.timing;
  if (timing === undefined) return constantSpeed;
  if ('position' in timing) return timing;
  return timing[interval] ?? constantSpeed;
}

/** The inbetween at `time` and each point's exact velocity there (see the module comment). */
export function interpolateKeyShapes(
  keys: readonly ShapeKey[],
  time: number,
  options: KeyInterpolationOptions = {},
): KeyInterpolationResult {
  if (!Number.isFinite(time))
    throw new RangeError(`time must be a finite number, got ${String(time)}`);
  const bad = checkSameCountKeys(keys);
  if (bad) return bad;
  const first = keys[0]!;
  const count = first.shape.points.length;
  if (keys.length === 1 || time <= first.time) {
    return { ok: true, shape: first.shape, velocities: zeros(count) };
  }
  const last = keys[keys.length - 1]!;
  if (time >= last.time) return { ok: true, shape: last.shape, velocities: zeros(count) };

  let i = 0;
  while (i < keys.length - 2 && time >= keys[i + 1]!.time) i++;
  const t0 = keys[i]!.time;
  const t1 = keys[i + 1]!.time;
  const h = t1 - t0;
  const timing = timingOf(options, i);
  const local = (time - t0) / h;
  const sigma = timing.position(local);
  const rate = timing.velocity(local) / h; // dσ/dt
  const p0 = keys[i]!.shape.points;
  const p1 = keys[i + 1]!.shape.points;
  const points: Point2[] = [];
  const velocities: Point2[] = [];

  if ((options.method ?? 'linear') === 'linear' || keys.length === 2) {
    for (let k = 0; k < count; k++) {
      const a = p0[k]!;
      const b = p1[k]!;
      const dx = b[0] - a[0];
      const dy = b[1] - a[1];
      points.push([a[0] + sigma * dx, a[1] + sigma * dy]);
      velocities.push([dx * rate, dy * rate]);
    }
    return { ok: true, shape: { ...first.shape, points }, velocities };
  }

  // Hermite basis and its σ-derivative.
  const s2 = sigma * sigma;
  const s3 = s2 * sigma;
  const h00 = 2 * s3 - 3 * s2 + 1;
  const h10 = s3 - 2 * s2 + sigma;
  const h01 = -2 * s3 + 3 * s2;
  const h11 = s3 - s2;
  const d00 = 6 * s2 - 6 * sigma;
  const d10 = 3 * s2 - 4 * sigma + 1;
  const d01 = -6 * s2 + 6 * sigma;
  const d11 = 3 * s2 - 2 * sigma;
  for (let k = 0; k < count; k++) {
    const a = p0[k]!;
    const b = p1[k]!;
    const ma = tangentInTime(keys, i, k);
    const mb = tangentInTime(keys, i + 1, k);
    const x = h00 * a[0] + h10 * h * ma[0] + h01 * b[0] + h11 * h * mb[0];
    const y = h00 * a[1] + h10 * h * ma[1] + h01 * b[1] + h11 * h * mb[1];
    const dx = d00 * a[0] + d10 * h * ma[0] + d01 * b[0] + d11 * h * mb[0];
    const dy = d00 * a[1] + d10 * h * ma[1] + d01 * b[1] + d11 * h * mb[1];
    points.push([x, y]);
    velocities.push([dx * rate, dy * rate]);
  }
  return { ok: true, shape: { ...first.shape, points }, velocities };
}

/** dP/dt of point k at key i: central difference over the neighbouring keys, one-sided at ends. */
function tangentInTime(keys: readonly ShapeKey[], i: number, k: number): Point2 {
  const before = keys[Math.max(i - 1, 0)]!;
  const after = keys[Math.min(i + 1, keys.length - 1)]!;
  const p = before.shape.points[k]!;
  const q = after.shape.points[k]!;
  const dt = after.time - before.time;
  return [(q[0] - p[0]) / dt, (q[1] - p[1]) / dt];
}

const zeros = (count: number): Point2[] => Array.from({ length: count }, () => [0, 0] as const);
