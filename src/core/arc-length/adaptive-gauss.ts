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
 * Interior minima of the speed (cusps, `cusps.ts`) are split at before the refinement starts.
 * That sum is returned as the error estimate; it bounds the error of the coarser wholes, and the
 * kept halves are more accurate still (for smooth |P′| by a factor ~2²ⁿ). A cusp inside an
 * interval (a kink in |P′|) converges like O(h²) per level and just costs more levels. A
 * tolerance below rounding (~16 ulps of an interval's length, or the integrand's own noise
 * where halving stops helping) is met at rounding instead.
 */
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import { ARC_LENGTH_RELATIVE_TOLERANCE, MACHINE_EPSILON } from '../tolerance';
import type { ArcLength, Parameter } from '../units';
import { gaussLegendreRule, speedIntegral, type GaussLegendreRule } from './gauss-legendre';
import { locateSpeedMinima } from './cusps';
import { NO_EVALUATIONS, type MethodResult } from './method-result';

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

/** Sums of a few dozen positive terms carry this many ulps of rounding. */
const ROUNDING_FLOOR = 16;
/**
 * Below this relative difference, halves that stop improving on their parent (less than the
 * halving that the shrinking tolerance asks for) show rounding noise of the integrand itself:
 * near a sharp turn |P′| is tiny and |P″| large, so one ulp of u moves |P′| by far more than one
 * ulp. Refining noise would blow the work up exponentially.
 */
const NOISE_LEVEL = 1e-9;

/**
 * A hard budget of first-derivative evaluations per integration, so that no input (a tolerance
 * below what the integrand's own rounding allows) can make the refinement run away; past it the
 * current halves are kept and their difference still enters the error estimate.
 */
const MAX_EVALUATIONS = 200_000;

function refine(
  curve: Curve,
  a: number,
  b: number,
  whole: number,
  tolerance: number,
  rule: GaussLegendreRule,
  depth: number,
  tally: QuadratureTally,
  parentDifference = Infinity,
): void {
  const m = 0.5 * (a + b);
  const left = speedIntegral(curve, a, m, rule);
  const right = speedIntegral(curve, m, b, rule);
  tally.firstDerivatives += 2 * rule.points;
  const value = left + right;
  const difference = Math.abs(value - whole);
  if (
    difference <= tolerance ||
    difference <= ROUNDING_FLOOR * MACHINE_EPSILON * value ||
    (difference <= NOISE_LEVEL * value && difference >= 0.5 * parentDifference) ||
    depth <= 0 ||
    tally.firstDerivatives >= MAX_EVALUATIONS ||
    !(m > a && b > m)
  ) {
    tally.value += value;
    tally.error += difference;
    return;
  }
  refine(curve, a, m, left, 0.5 * tolerance, rule, depth - 1, tally, difference);
  refine(curve, m, b, right, 0.5 * tolerance, rule, depth - 1, tally, difference);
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
  if (!(hi > lo)) return { value: 0 as ArcLength, evaluations: NO_EVALUATIONS, errorEstimate: 0 };
  // Cusps first: a kink in |P′| near an interval's end can fool the halves-versus-whole test.
  const minima = locateSpeedMinima(curve, lo, hi);
  // The tolerance is relative: one rule over [lo, hi] gives the scale.
  const scale = speedIntegral(curve, lo, hi, rule);
  tally.firstDerivatives += rule.points + minima.firstDerivatives;
  const cuts = [lo, ...minima.parameters, hi];
  for (let i = 0; i + 1 < cuts.length; i++) {
    const x = cuts[i] as number;
    const y = cuts[i + 1] as number;
    adaptiveSpeedIntegral(
      curve,
      x,
      y,
      rule,
      (tolerance * scale * (y - x)) / (hi - lo),
      maxDepth,
      tally,
    );
  }
  const sign = b < a ? -1 : 1;
  return {
    value: (sign * tally.value) as ArcLength,
    evaluations: {
      points: 0,
      firstDerivatives: tally.firstDerivatives,
      secondDerivatives: minima.secondDerivatives,
    },
    errorEstimate: tally.error,
  };
}
