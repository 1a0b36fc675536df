/**
 * The lecture's last smoothing method ("Smoothing paths: B-spline approximation"): the path need
 * not pass through the samples, so a B-spline with fewer control points than samples is fitted
 * by least squares — the fit of core/fitting (same knots `fitKnots`, same time-to-parameter map
 * uⱼ = (tⱼ − t₀)/(t_N − t₀), same `createBSpline` curve) — and read back at the sample times.
 *
 * Why not `fitBSpline` itself: it builds the dense m × n matrix N and factors it by QR (plus a
 * singular value decomposition for κ(N)), O(m n²) with an array per row: 2.9–3.8 s for 10⁵
 * samples and 40 control points here. This routine forms the normal equations NᵀN B = NᵀP
 * directly from the k non-zero basis functions of each sample (Piegl & Tiller A2.2, BasisFuns),
 * so NᵀN is banded with half-bandwidth k − 1, and solves them by banded Cholesky: O(m k² + n k²).
 * Error: the normal equations' κ(N)²·ε; for samples spread over the whole domain, uniform
 * control spacing and n ≪ m, κ(N) stays below ~10 (measured in the tests), so the control points
 * carry ~14 digits; the tests check them against fitBSpline's QR solution.
 *
 * Domain: times finite and not all equal (sample indices when omitted), 2 ≤ order ≤ control
 * points ≤ distinct times. "No solution" is typed: `{ ok: false, reason, message }` for too few
 * samples and for a breakdown of the Cholesky factorization (a control point without samples in
 * its support: the Schoenberg–Whitney condition, which core/fitting's `checkSchoenbergWhitney`
 * names; the message points there). NaN or ±Infinity raise RangeError.
 */
import { findSpan } from '../curves/bspline-basis';
import { createBSpline, type BSplineCurve } from '../curves/bspline';
import { bandCholeskyFactor, bandCholeskySolveColumns } from '../fitting/band-cholesky';
import { fitKnots } from '../fitting/bspline-fit';
import { CHOLESKY_PIVOT_RELATIVE } from '../tolerance';
import type { Vec3 } from '../vector';
import type { ChannelSmoothing, Smoothing } from './linear-smoothing';
import {
  channelsOf,
  createChannels,
  pointsOf,
  requireCount,
  requireFiniteChannels,
  requireFiniteSamples,
  requireFiniteTimes,
  requireOutputChannels,
  type Channels,
} from './samples';

export interface BSplineApproximationOptions {
  /** Number n of control points. */
  readonly controlPoints: number;
  /** Order k (default 4, cubic). */
  readonly order?: number;
  /** Clamped knots (default true, as core/fitting). */
  readonly clamped?: boolean;
  /** Sample times (default: the indices 0 … N − 1). */
  readonly times?: ArrayLike<number>;
}

export type BSplineApproximation =
  | (Smoothing & {
      readonly ok: true;
      readonly controlPoints: readonly Vec3[];
      readonly curve: BSplineCurve;
      /** [t₀, t_N] mapped onto u ∈ [0, 1]. */
      readonly timeRange: readonly [number, number];
    })
  | {
      readonly ok: false;
      readonly reason: 'too-few-samples' | 'singular';
      readonly message: string;
    };

/**
 * @internal Piegl & Tiller A2.2 (BasisFuns): the k non-zero Nᵢ,ₖ(u) on span `span` into `out`
 * (N_{span−k+1} … N_span), by the triangular Cox–de Boor scheme without division by zero.
 */
export function basisValuesInto(
  knots: readonly number[],
  span: number,
  order: number,
  u: number,
  out: Float64Array,
  left: Float64Array,
  right: Float64Array,
): void {
  out[0] = 1;
  for (let j = 1; j < order; j++) {
    left[j] = u - knots[span + 1 - j]!;
    right[j] = knots[span + j]! - u;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      const temp = out[r]! / (right[r + 1]! + left[j - r]!);
      out[r] = saved + right[r + 1]! * temp;
      saved = left[j - r]! * temp;
    }
    out[j] = saved;
  }
}

export type BSplineApproximationChannels =
  | (ChannelSmoothing & {
      readonly ok: true;
      readonly controlPoints: readonly Vec3[];
      readonly curve: BSplineCurve;
      readonly timeRange: readonly [number, number];
    })
  | {
      readonly ok: false;
      readonly reason: 'too-few-samples' | 'singular';
      readonly message: string;
    };

export function bsplineApproximation(
  points: readonly Vec3[],
  options: BSplineApproximationOptions,
): BSplineApproximation {
  requireFiniteSamples(points);
  const result = bsplineApproximationChannels(channelsOf(points), options);
  if (!result.ok) return result;
  const { channels, ...rest } = result;
  return { ...rest, points: pointsOf(channels) };
}

/** The channel form (the same fit; the samples as three coordinate arrays). */
export function bsplineApproximationChannels(
  channels: Channels,
  options: BSplineApproximationOptions,
): BSplineApproximationChannels {
  return bsplineApproximationChannelsInto(createChannels(channels.x.length), channels, options);
}

/**
 * The channel form into `out` (three arrays of the input's length, none an input array; left
 * unchanged when the fit fails).
 */
export function bsplineApproximationChannelsInto(
  out: Channels,
  channels: Channels,
  options: BSplineApproximationOptions,
): BSplineApproximationChannels {
  requireFiniteChannels(channels);
  requireOutputChannels(out, channels);
  const n = requireCount(options.controlPoints, 'controlPoints', 2);
  const order = requireCount(options.order ?? 4, 'order', 2);
  if (order > n) throw new RangeError(`order must be ≤ controlPoints, got ${order} > ${n}`);
  const clamped = options.clamped ?? true;
  const m = channels.x.length;
  const times = options.times ?? Array.from({ length: m }, (_, i) => i);
  if (times.length !== m) {
    throw new RangeError(`times (${times.length}) and points (${m}) differ in length`);
  }
  let start = Infinity;
  let end = -Infinity;
  requireFiniteTimes(times);
  for (let i = 0; i < m; i++) {
    const t = times[i]!;
    start = Math.min(start, t);
    end = Math.max(end, t);
  }
  if (m < n || !(end > start)) {
    return {
      ok: false,
      reason: 'too-few-samples',
      message: `${n} control points need at least ${n} samples at different times, got ${m}`,
    };
  }
  const knots = fitKnots(order, n, clamped);
  const low = knots[order - 1]!;
  const high = knots[n]!;
  const toParameter = (t: number) => low + ((t - start) / (end - start)) * (high - low);
  // Banded NᵀN in the lower-band layout of fitting/band-cholesky.ts (w = k):
  // band[i·k + (k − 1) − d] = (NᵀN)[i][i − d], d = 0 … k − 1; right side NᵀP (n × 3).
  const band = new Float64Array(n * order);
  const rhs = new Float64Array(n * 3);
  const values = new Float64Array(order);
  const left = new Float64Array(order);
  const right = new Float64Array(order);
  const spans = new Int32Array(m);
  const basis = new Float64Array(m * order);
  const { x: cx, y: cy, z: cz } = channels;
  for (let j = 0; j < m; j++) {
    const u = toParameter(times[j]!);
    const span = findSpan(knots, order, u);
    basisValuesInto(knots, span, order, u, values, left, right);
    spans[j] = span;
    basis.set(values, j * order);
    const first = span - order + 1;
    for (let a = 0; a < order; a++) {
      const va = values[a]!;
      if (va === 0) continue;
      const row = first + a;
      // (NᵀN)[first + b][row] for b ≥ a, in row first + b at column offset a − b.
      for (let b = a; b < order; b++)
        band[(first + b) * order + (order - 1) + (a - b)]! += va * values[b]!;
      rhs[row * 3]! += va * cx[j]!;
      rhs[row * 3 + 1]! += va * cy[j]!;
      rhs[row * 3 + 2]! += va * cz[j]!;
    }
  }
  const solved = solveNormalEquations(band, rhs, n, order);
  if (!solved) {
    return {
      ok: false,
      reason: 'singular',
      message:
        'the normal equations are singular: some control point has too few samples in its support (Schoenberg–Whitney); use fewer control points',
    };
  }
  const controlPoints: Vec3[] = Array.from(
    { length: n },
    (_, i) => [rhs[i * 3]!, rhs[i * 3 + 1]!, rhs[i * 3 + 2]!] as const,
  );
  const { x, y, z } = out;
  for (let j = 0; j < m; j++) {
    const first = spans[j]! - order + 1;
    let sx = 0;
    let sy = 0;
    let sz = 0;
    for (let a = 0; a < order; a++) {
      const w = basis[j * order + a]!;
      const row = (first + a) * 3;
      sx += w * rhs[row]!;
      sy += w * rhs[row + 1]!;
      sz += w * rhs[row + 2]!;
    }
    x[j] = sx;
    y[j] = sy;
    z[j] = sz;
  }
  return {
    ok: true,
    method: `B-spline approximation (${n} control points, order ${order})`,
    channels: out,
    weights: null,
    ends: clamped ? 'clamped' : 'uniform',
    fallback: null,
    controlPoints,
    curve: createBSpline(controlPoints, order, { clamped }),
    timeRange: [start, end],
  };
}

/**
 * The banded normal equations (lower-band layout, w = k) solved for the three right-hand columns
 * of rhs (overwritten), by core/fitting's banded Cholesky; false on a pivot below
 * CHOLESKY_PIVOT_RELATIVE × the largest diagonal entry (as core/fitting's dense Cholesky).
 */
function solveNormalEquations(
  band: Float64Array,
  rhs: Float64Array,
  n: number,
  width: number,
): boolean {
  let largest = 0;
  for (let i = 0; i < n; i++) largest = Math.max(largest, band[i * width + width - 1]!);
  if (!bandCholeskyFactor(band, n, width, CHOLESKY_PIVOT_RELATIVE * largest)) return false;
  bandCholeskySolveColumns(band, n, width, rhs, 3);
  return true;
}

/**
 * @internal In-place banded Cholesky LLᵀ of the symmetric positive definite matrix stored as
 * band[i·w + d] = A[i][i + d] (w = half-bandwidth + 1; the factor is left there transposed,
 * band[p·w + (i − p)] = L[i][p]), then forward and back substitution on the three right-hand
 * columns of rhs (overwritten with the solution). False on a pivot below
 * CHOLESKY_PIVOT_RELATIVE × the largest diagonal entry (as core/fitting's dense Cholesky).
 * Kept for its callers; it runs core/fitting/band-cholesky.ts on the lower band (the same
 * arithmetic in the same order).
 */
export function bandCholeskySolve(
  band: Float64Array,
  rhs: Float64Array,
  n: number,
  width: number,
): boolean {
  const lower = new Float64Array(n * width);
  for (let i = 0; i < n; i++) {
    for (let d = 0; d < width && i + d < n; d++) {
      lower[(i + d) * width + width - 1 - d] = band[i * width + d]!;
    }
  }
  if (!solveNormalEquations(lower, rhs, n, width)) return false;
  for (let i = 0; i < n; i++) {
    for (let d = 0; d < width && i + d < n; d++) {
      band[i * width + d] = lower[(i + d) * width + width - 1 - d]!;
    }
  }
  return true;
}
