/**
 * Inbetweens of key shapes with different point counts: both are resampled by arc length to a
 * common count n (`resample.ts`), closed shapes are aligned (start point and winding, `align.ts`),
 * and the corresponding points are interpolated linearly, with a distance–time function τ for
 * the timing: Pᵢ(t) = aᵢ + τ(t)(bᵢ − aᵢ), velocity τ′(t)(bᵢ − aᵢ) (exact).
 *
 * The alignment is shown (returned with every candidate's cost) and overridable (pass
 * `alignment`). Open shapes are matched end to end (b reversed when `alignment.reversed`).
 *
 * Failures are typed: an empty shape, a closed shape against an open one, a Bézier path with a
 * partial cubic. Degenerate shapes (one point, coincident points, zero area) resample to
 * copies of their points and give finite inbetweens.
 */
import type { DistanceTime } from '../speed/distance-time';
import { constantSpeed } from '../speed/constant-speed';
import {
  alignClosedShapes,
  applyAlignment,
  type Alignment,
  type AlignmentOptions,
  type AlignmentResult,
} from './align';
import { measureShape, requireSampleCount, resampleByArcLength } from './resample';
import { checkShape, failure, type InbetweenFailure, type KeyShape, type Point2 } from './shape';

/** Default common count of resampled shapes: fine enough to look smooth at any zoom a lab has. */
export const DEFAULT_RESAMPLE_COUNT = 100;

export interface ResampleOptions extends AlignmentOptions {
  readonly count?: number;
  /** A user's choice of start point and winding, instead of the least-squares one. */
  readonly alignment?: Alignment;
}

export interface ResampledPair {
  readonly ok: true;
  readonly a: readonly Point2[];
  /** b resampled and re-indexed so that b[i] corresponds to a[i]. */
  readonly b: readonly Point2[];
  readonly closed: boolean;
  /** What was applied to b (the override if given). */
  readonly alignment: Alignment;
  /** The least-squares search (closed shapes), shown so the user can pick another candidate. */
  readonly search: AlignmentResult | null;
}

export function resamplePair(
  a: KeyShape,
  b: KeyShape,
  options: ResampleOptions = {},
): ResampledPair | InbetweenFailure {
  const bad = checkShape(a, 'a') ?? checkShape(b, 'b');
  if (bad) return bad;
  if (a.closed !== b.closed)
    return failure('closedness-mismatch', 'one key shape is closed, the other open');
  const count = options.count ?? DEFAULT_RESAMPLE_COUNT;
  requireSampleCount(count);
  const pointsA = resampleByArcLength(measureShape(a), count);
  const pointsB = resampleByArcLength(measureShape(b), count);
  if (!a.closed) {
    const reversed = options.alignment?.reversed ?? false;
    const alignment = { offset: reversed ? count - 1 : 0, reversed };
    return {
      ok: true,
      a: pointsA,
      b: applyAlignment(pointsB, alignment),
      closed: false,
      alignment,
      search: null,
    };
  }
  const search = alignClosedShapes(pointsA, pointsB, options);
  const alignment = options.alignment ?? { offset: search.offset, reversed: search.reversed };
  return {
    ok: true,
    a: pointsA,
    b: applyAlignment(pointsB, alignment),
    closed: true,
    alignment,
    search,
  };
}

/** Points and exact velocities of a resampled pair at time fraction t ∈ [0, 1] (clamped). */
export function interpolateResampled(
  pair: ResampledPair,
  t: number,
  timing: DistanceTime = constantSpeed,
): { readonly shape: KeyShape; readonly velocities: readonly Point2[] } {
  if (!Number.isFinite(t)) throw new RangeError(`time must be a finite number, got ${String(t)}`);
  const sigma = timing.position(t);
  const rate = t <= 0 || t >= 1 ? 0 : timing.velocity(t);
  const points: Point2[] = [];
  const velocities: Point2[] = [];
  for (let i = 0; i < pair.a.length; i++) {
    const p = pair.a[i]!;
    const q = pair.b[i]!;
    const dx = q[0] - p[0];
    const dy = q[1] - p[1];
    points.push([p[0] + sigma * dx, p[1] + sigma * dy]);
    velocities.push([rate * dx, rate * dy]);
  }
  return { shape: { kind: 'polyline', points, closed: pair.closed }, velocities };
}
