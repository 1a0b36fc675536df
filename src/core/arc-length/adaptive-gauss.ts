/**
 * Adaptive Gaussian quadrature of arc length (Guenter & Parent, "Computing the arc length of
 * parametric curves", IEEE CG&A 10(3), 1990; the seed's "Adaptive Gaussian quadrature"): an
 * interval's n-point Gauss–Legendre length is compared with the sum over its two halves; where
 * they differ by more than the interval's share of the tolerance the halves are refined in turn,
 * elsewhere the halves' sum is kept. The curve's breakpoints are split at first, so no rule
 * straddles a kink between segments.
 *
 * Domain: 0 ≤ a, b ≤ 1 (b < a gives the negated length). Units: scene units.
 * Error: the tolerance is relative to the length and shared among intervals in proportion to
 * their width, so Σ|halves − whole| ≤ tolerance · L unless `maxDepth` stops a refinement first.
 * That sum is returned as the error estimate; it bounds the error of the coarser wholes, and the
 * kept halves are more accurate still (for smooth |P′| by a factor ~2²ⁿ). A cusp inside an
 * interval (a kink in |P′|) converges like O(h²) per level and just costs more levels.
 */
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import { ARC_LENGTH_RELATIVE_TOLERANCE } from '../tolerance';
import type { ArcLength, Parameter } from '../units';
import { gaussLegendreRule, speedIntegral, type GaussLegendreRule } from './gauss-legendre';
import { type MethodResult } from './method-result';

export interface AdaptiveGaussOptions {
  /** Relative tolerance on the length (default ARC_LENGTH_RELATIVE_TOLERANCE, 1e-13). */
  readonly tolerance?: number;
  /** Gauss–Legendre points per interval, 2…24 (default 5, Guenter & Parent's choice). */
  readonly points?: number;
  /** Deepest bisection of an interval (default 50). */
  readonly maxDepth?: number;
}

/** @internal Running totals of one adaptive integration. */
export interface QuadratureTally {
  value: number;
  error: number;
  firstDerivatives: number;
}

/**
 * @internal The unchecked adaptive integral of |P′| over [a, b] (a ≤ b), adding into `tally`.
 * `absoluteTolerance` is the allowance for the whole [a, b].
 */
export function adaptiveSpeedIntegral(
  curve: Curve,
  a: number,
  b: number,
  rule: GaussLegendreRule,
  absoluteTolerance: number,
  maxDepth: number,
  tally: QuadratureTally,
): void {
  if (!(b > a)) return;
  const width = b - a;
  const breakpoints = curve.breakpoints;
  let start = a;
  for (let i = 0; i <= breakpoints.length; i++) {
    const point = i < breakpoints.length ? (breakpoints[i] as number) : b;
    if (!(point > start) || point > b) continue;
    const whole = speedIntegral(curve, start, point, rule);
    tally.firstDerivatives += rule.points;
    refine(
      curve,
      start,
      point,
      whole,
      (absoluteTolerance * (point - start)) / width,
      rule,
      maxDepth,
      tally,
    );
    start = point;
  }
}

function refine(
  curve: Curve,
  a: number,
  b: number,
  whole: number,
  tolerance: number,
  rule: GaussLegendreRule,
  depth: number,
  tally: QuadratureTally,
): void {
  const m = 0.5 * (a + b);
  const left = speedIntegral(curve, a, m, rule);
  const right = speedIntegral(curve, m, b, rule);
  tally.firstDerivatives += 2 * rule.points;
  const difference = Math.abs(left + right - whole);
  if (difference <= tolerance || depth <= 0 || !(m > a && b > m)) {
    tally.value += left + right;
    tally.error += difference;
    return;
  }
  refine(curve, a, m, left, 0.5 * tolerance, rule, depth - 1, tally);
  refine(curve, m, b, right, 0.5 * tolerance, rule, depth - 1, tally);
}

/** LEN(a, b) by adaptive Gaussian quadrature (see the file comment for method and bound). */
export function adaptiveGaussArcLength(
  curve: Curve,
  a: Parameter,
  b: Parameter,
  options: AdaptiveGaussOptions = {},
): MethodResult<ArcLength> {
  requireFinite(a, 'a');
  requireFinite(b, 'b');
  const tolerance = requireFinite(options.tolerance ?? ARC_LENGTH_RELATIVE_TOLERANCE, 'tolerance');
  const rule = gaussLegendreRule(options.points ?? 5);
  const maxDepth = options.maxDepth ?? 50;
  const lo = Math.min(Math.max(Math.min(a, b), 0), 1);
  const hi = Math.min(Math.max(Math.max(a, b), 0), 1);
  const tally: QuadratureTally = { value: 0, error: 0, firstDerivatives: 0 };
  // The tolerance is relative: a first pass of one rule per piece gives the scale.
  const scale = speedIntegral(curve, lo, hi, rule);
  tally.firstDerivatives += rule.points;
  adaptiveSpeedIntegral(curve, lo, hi, rule, tolerance * scale, maxDepth, tally);
  const sign = b < a ? -1 : 1;
  return {
    value: (sign * tally.value) as ArcLength,
    evaluations: { points: 0, firstDerivatives: tally.firstDerivatives, secondDerivatives: 0 },
    errorEstimate: tally.error,
  };
}
