/**
 * u given s by safeguarded Newton (Press et al., Numerical Recipes, 3rd ed., §9.4, `rtsafe`):
 * Newton on f(u) = LEN(u₁, u) − s with f′ = |P′(u)|, inside a bracket [lo, hi] that always holds
 * the root (f(lo) ≤ 0 ≤ f(hi), f increasing). A Newton step that would leave the bracket, or that
 * fails to halve the previous step (a stretch of slow, nearly stationary speed), is replaced by a
 * bisection step; each new iterate shrinks the bracket. So it keeps the seed's quadratic
 * convergence where |P′| is healthy and survives both of plain Newton's failures: iterates cannot
 * leave the curve's domain, and a zero derivative at a cusp only triggers a bisection.
 *
 * Converges at worst like bisection (one bit per step), usually in 3–6 steps; `no-convergence`
 * only if `maxIterations` is set below the ~50 that bisection alone needs.
 * Domain: s in scene units, clamped to [0, LEN(u₁, 1)]; u₁ ∈ [0, 1] (clamped). The error estimate
 * is the last step's size.
 */
import type { Curve } from '../curves/curve';
import type { ArcLength, Parameter } from '../units';
import type { RootResult } from './method-result';
import {
  ArcLengthFunction,
  checkRootInputs,
  proportionalGuess,
  type RootFinderOptions,
} from './root-finding';

export function safeguardedNewtonParameter(
  curve: Curve,
  s: ArcLength,
  options: RootFinderOptions = {},
): RootResult<Parameter> {
  const { start, tolerance, maxIterations } = checkRootInputs(s, options);
  const length = new ArcLengthFunction(curve, start);
  const target = Math.min(Math.max(s, 0), length.total);
  let lo = start;
  let hi = 1;
  const guess = options.initialGuess ?? proportionalGuess(start, target, length.total);
  let p = Math.min(Math.max(guess, lo), hi);
  let f = length.between(start, p) - target;
  let previousStep = hi - lo;
  for (let iteration = 1; iteration <= maxIterations; iteration++) {
    if (f < 0) lo = p;
    else if (f > 0) hi = p;
    else {
      return {
        ok: true,
        value: p as Parameter,
        iterations: iteration,
        evaluations: length.evaluations,
        errorEstimate: 0,
      };
    }
    const slope = length.speed(p);
    let next = p - f / slope;
    const newtonIsSafe =
      next > lo && next < hi && Math.abs(2 * f) <= Math.abs(previousStep * slope);
    if (!newtonIsSafe) next = 0.5 * (lo + hi);
    const step = next - p;
    previousStep = step;
    if (Math.abs(step) <= tolerance || hi - lo <= tolerance) {
      return {
        ok: true,
        value: next as Parameter,
        iterations: iteration,
        evaluations: length.evaluations,
        errorEstimate: Math.abs(step),
      };
    }
    f += length.between(p, next);
    p = next;
  }
  return {
    ok: false,
    reason: 'no-convergence',
    lastIterate: p,
    iterations: maxIterations,
    evaluations: length.evaluations,
  };
}
