/**
 * Arc length by forward differences (the seed's first method): the table
 *
 *   u:  0,   Δu,             2Δu,                           …, 1
 *   G:  0,   |P(Δu) − P(0)|, G(Δu) + |P(2Δu) − P(Δu)|,      …, G(1)
 *
 * of cumulative chord lengths, and lookups in both directions: s = G(u) and u = G⁻¹(s), each by
 * first-order (linear) or higher-order interpolation between the entries.
 *
 * The higher order is the monotone piecewise cubic Hermite interpolant (Fritsch & Carlson,
 * "Monotone piecewise cubic interpolation", SIAM J. Numer. Anal. 17, 1980): three-point slopes,
 * limited where needed; third order where the data are smooth, and it never overshoots, so
 * u = G⁻¹(s) stays monotone as the true inverse is.
 *
 * Error: a chord is shorter than its arc by ~κ²h³/24 (κ the curvature, h the arc), so with N
 * intervals G(1) is short by O(N⁻²): the table, not the interpolation, limits the accuracy (the
 * seed's "main problem with this approach is controlling the error"). The estimate returned is
 * Richardson's (G_N − G_{N/2})/3 from the even entries, free of extra evaluations.
 */
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import type { ArcLength, Parameter } from '../units';
import { NO_EVALUATIONS, type MethodResult } from './method-result';

/** A table of parameters uᵢ (ascending, 0 … 1) and cumulative chord lengths G(uᵢ) (ascending). */
export interface ArcLengthTable {
  readonly parameters: readonly number[];
  readonly lengths: readonly number[];
}

export type TableInterpolation = 'linear' | 'cubic';

/**
 * The forward-difference table with `intervals` equal steps Δu = 1/intervals (an integer ≥ 1):
 * intervals + 1 point evaluations.
 */
export function forwardDifferenceTable(
  curve: Curve,
  intervals: number,
): MethodResult<ArcLengthTable> {
  if (!Number.isInteger(intervals) || intervals < 1) {
    throw new RangeError(`intervals must be a positive integer, got ${intervals}`);
  }
  const parameters = new Array<number>(intervals + 1);
  const lengths = new Array<number>(intervals + 1);
  let previous = curve.point(0);
  let sum = 0;
  let evenSum = 0;
  let evenPrevious = previous;
  parameters[0] = 0;
  lengths[0] = 0;
  for (let i = 1; i <= intervals; i++) {
    const u = i / intervals;
    const p = curve.point(u);
    const dx = p[0] - previous[0];
    const dy = p[1] - previous[1];
    const dz = p[2] - previous[2];
    sum += Math.sqrt(dx * dx + dy * dy + dz * dz);
    parameters[i] = u;
    lengths[i] = sum;
    previous = p;
    if (i % 2 === 0) {
      const ex = p[0] - evenPrevious[0];
      const ey = p[1] - evenPrevious[1];
      const ez = p[2] - evenPrevious[2];
      evenSum += Math.sqrt(ex * ex + ey * ey + ez * ez);
      evenPrevious = p;
    }
  }
  return {
    value: { parameters, lengths },
    evaluations: { points: intervals + 1, firstDerivatives: 0, secondDerivatives: 0 },
    errorEstimate: intervals % 2 === 0 ? (sum - evenSum) / 3 : null,
  };
}

/**
 * s = G(u) from a table by the chosen interpolation; u ∈ [0, 1] (clamped to the table's range).
 * No curve evaluations. The error is the table's (above) plus the interpolation's: O(Δu²)
 * linear, O(Δu³) or better cubic where |P′| is smooth.
 */
export function arcLengthFromTable(
  table: ArcLengthTable,
  u: Parameter,
  interpolation: TableInterpolation = 'linear',
): MethodResult<ArcLength> {
  requireFinite(u, 'u');
  return {
    value: interpolate(table.parameters, table.lengths, u, interpolation) as ArcLength,
    evaluations: NO_EVALUATIONS,
    errorEstimate: null,
  };
}

/**
 * u = G⁻¹(s) from a table by the chosen interpolation (the seed's "use similar methods to deduce
 * from the right hand column the corresponding value of u"); s ∈ [0, G(1)] (clamped). Where the
 * table has a stationary stretch (equal lengths) the smallest such u is returned; a table of
 * total length 0 returns its first parameter.
 */
export function parameterFromTable(
  table: ArcLengthTable,
  s: ArcLength,
  interpolation: TableInterpolation = 'linear',
): MethodResult<Parameter> {
  requireFinite(s, 's');
  return {
    value: interpolate(table.lengths, table.parameters, s, interpolation) as Parameter,
    evaluations: NO_EVALUATIONS,
    errorEstimate: null,
  };
}

/**
 * @internal y(x) through the points (xᵢ, yᵢ), xs non-decreasing, x clamped to [x₀, xₙ]; the
 * interval is the first with x ≤ xᵢ₊₁, so a run of equal xs resolves to its first entry.
 */
export function interpolate(
  xs: readonly number[],
  ys: readonly number[],
  x: number,
  interpolation: TableInterpolation,
): number {
  const last = xs.length - 1;
  if (last <= 0 || !(x > (xs[0] as number))) return ys[0] as number;
  if (x >= (xs[last] as number)) {
    // The first entry equal to the end (a stationary tail maps to its start).
    let k = last;
    while (k > 0 && (xs[k - 1] as number) >= x) k--;
    return ys[k] as number;
  }
  // Binary search: xs[i] < x ≤ xs[i + 1].
  let lo = 0;
  let hi = last;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if ((xs[mid] as number) < x) lo = mid;
    else hi = mid;
  }
  const x0 = xs[lo] as number;
  const x1 = xs[lo + 1] as number;
  const y0 = ys[lo] as number;
  const y1 = ys[lo + 1] as number;
  const h = x1 - x0;
  const t = (x - x0) / h;
  if (interpolation === 'linear') return y0 + (y1 - y0) * t;
  const m0 = monotoneSlope(xs, ys, lo);
  const m1 = monotoneSlope(xs, ys, lo + 1);
  const t2 = t * t;
  const t3 = t2 * t;
  return (
    (2 * t3 - 3 * t2 + 1) * y0 +
    (t3 - 2 * t2 + t) * h * m0 +
    (-2 * t3 + 3 * t2) * y1 +
    (t3 - t2) * h * m1
  );
}

/** Secant slope of interval i, or null for an interval of zero width. */
function secant(xs: readonly number[], ys: readonly number[], i: number): number | null {
  const h = (xs[i + 1] as number) - (xs[i] as number);
  return h > 0 ? ((ys[i + 1] as number) - (ys[i] as number)) / h : null;
}

/**
 * Slope at entry i: the three-point (Bessel) estimate, exact for quadratic data, limited as
 * Fritsch & Carlson prescribe for monotone data: 0 where the neighbouring secants differ in sign,
 * and at most 3× the smaller secant (their sufficient condition for a monotone cubic). At the
 * ends the one-sided three-point estimate, limited the same way; next to a zero-width interval
 * the plain secant.
 */
function monotoneSlope(xs: readonly number[], ys: readonly number[], i: number): number {
  const last = xs.length - 1;
  const before = i > 0 ? secant(xs, ys, i - 1) : null;
  const after = i < last ? secant(xs, ys, i) : null;
  if (before === null || after === null) {
    // An end: extrapolate the parabola through three entries if there are three.
    const inner = before ?? after;
    if (inner === null) return 0;
    const j = before === null ? i + 1 : i - 2;
    const outer = j >= 0 && j < last ? secant(xs, ys, j) : null;
    if (outer === null) return inner;
    const h0 = before === null ? xs[i + 1]! - xs[i]! : xs[i]! - xs[i - 1]!;
    const h1 = before === null ? xs[i + 2]! - xs[i + 1]! : xs[i - 1]! - xs[i - 2]!;
    const slope = ((2 * h0 + h1) * inner - h0 * outer) / (h0 + h1);
    return limit(slope, inner, inner);
  }
  const h0 = (xs[i] as number) - (xs[i - 1] as number);
  const h1 = (xs[i + 1] as number) - (xs[i] as number);
  return limit((h1 * before + h0 * after) / (h0 + h1), before, after);
}

/** Fritsch–Carlson limiter: same sign as both secants and at most 3× the smaller one. */
function limit(slope: number, before: number, after: number): number {
  if (before * after <= 0 || slope * before <= 0) return 0;
  const bound = 3 * Math.min(Math.abs(before), Math.abs(after));
  return Math.abs(slope) > bound ? Math.sign(slope) * bound : slope;
}
