/**
 * u given s by bisection (the seed's "Use subdivision instead"): keep a bracket [lo, hi] with
 * LEN(u₁, lo) ≤ s ≤ LEN(u₁, hi), halve it, keep the half that holds s. LEN of each midpoint is
 * accumulated from lo by adaptive Gaussian quadrature.
 *
 * Always converges, linearly: one bit of u per iteration, ~47 iterations to PARAMETER_TOLERANCE,
 * and it is indifferent to cusps (it never divides by |P′|). The error estimate is the final
 * half-width of the bracket.
 * Domain: s in scene units, clamped to [0, LEN(u₁, 1)]; u₁ ∈ [0, 1] (clamped).
 */
import type { Curve } from '../curves/curve';
import type { ArcLength, Parameter } from '../units';
import type { RootResult } from './method-result';
import { ArcLengthFunction, checkRootInputs, type RootFinderOptions } from './root-finding';

export function bisectionParameter(
  curve: Curve,
  s: ArcLength,
  options: RootFinderOptions = {},
): RootResult<Parameter> {
  const { start, tolerance, maxIterations } = checkRootInputs(s, options);
  const length = new ArcLengthFunction(curve, start);
  const target = Math.min(Math.max(s, 0), length.total);
  let lo = start;
  let hi = 1;
  let arcLo = 0;
  let iterations = 0;
  while (hi - lo > 2 * tolerance && iterations < maxIterations) {
    iterations++;
    const middle = 0.5 * (lo + hi);
    if (!(middle > lo && middle < hi)) break; // the bracket is down to adjacent doubles
    const arcMiddle = arcLo + length.between(lo, middle);
    if (arcMiddle < target) {
      lo = middle;
      arcLo = arcMiddle;
    } else {
      hi = middle;
    }
  }
  return {
    ok: true,
    value: (0.5 * (lo + hi)) as Parameter,
    iterations,
    evaluations: length.evaluations,
    errorEstimate: 0.5 * (hi - lo),
  };
}
