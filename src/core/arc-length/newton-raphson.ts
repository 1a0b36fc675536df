/**
 * u given s by plain Newton–Raphson (the seed's method, kept plain on purpose): solve
 * f(u) = LEN(u₁, u) − s = 0 with f′(u) = |P′(u)|, pₙ = pₙ₋₁ − f(pₙ₋₁)/f′(pₙ₋₁), LEN by adaptive
 * Gaussian quadrature. Quadratic convergence near a root where |P′| ≠ 0.
 *
 * It fails in exactly the two ways the seed names, and reports them as typed results rather than
 * wandering on:
 * - `left-domain`: an iterate lands outside [0, 1], where the curve is not defined (a step from a
 *   slow stretch overshoots), so every later iterate would be meaningless too;
 * - `zero-derivative`: |P′(p)| ≤ RELATIVE_SPEED_ZERO · LEN(u₁, 1) at an iterate (a cusp): the
 *   step would divide by ~0.
 * `safeguarded-newton.ts` is the version that survives both.
 *
 * Domain: s in scene units, clamped to [0, LEN(u₁, 1)] as bisection and safeguarded Newton do;
 * u₁ ∈ [0, 1]. An iterate past an end by no more than `tolerance` is rounding (at s = L a step can
 * land on 1 + 2e-16) and is clamped to that end; a real overshoot still reports `left-domain`.
 */
import type { Curve } from '../curves/curve';
import { RELATIVE_SPEED_ZERO } from '../tolerance';
import type { ArcLength, Parameter } from '../units';
import type { RootResult } from './method-result';
import {
  ArcLengthFunction,
  checkRootInputs,
  proportionalGuess,
  type RootFinderOptions,
} from './root-finding';

export function newtonRaphsonParameter(
  curve: Curve,
  s: ArcLength,
  options: RootFinderOptions = {},
): RootResult<Parameter> {
  const { start, tolerance, maxIterations } = checkRootInputs(s, options);
  const length = new ArcLengthFunction(curve, start);
  const target = Math.min(Math.max(s, 0), length.total);
  const zeroSpeed = RELATIVE_SPEED_ZERO * length.total;
  let p = options.initialGuess ?? proportionalGuess(start, target, length.total);
  if (p < 0 || p > 1) {
    return {
      ok: false,
      reason: 'left-domain',
      lastIterate: p,
      iterations: 0,
      evaluations: length.evaluations,
    };
  }
  let arc = length.between(start, p);
  for (let iteration = 1; iteration <= maxIterations; iteration++) {
    const f = arc - target;
    const slope = length.speed(p);
    if (!(slope > zeroSpeed)) {
      return {
        ok: false,
        reason: 'zero-derivative',
        lastIterate: p,
        iterations: iteration,
        evaluations: length.evaluations,
      };
    }
    let next = p - f / slope;
    if (next < 0 && next >= -tolerance) next = 0;
    else if (next > 1 && next <= 1 + tolerance) next = 1;
    if (!(next >= 0 && next <= 1)) {
      return {
        ok: false,
        reason: 'left-domain',
        lastIterate: next,
        iterations: iteration,
        evaluations: length.evaluations,
      };
    }
    const step = Math.abs(next - p);
    arc += length.between(p, next);
    p = next;
    if (step <= tolerance) {
      return {
        ok: true,
        value: p as Parameter,
        iterations: iteration,
        evaluations: length.evaluations,
        errorEstimate: step,
      };
    }
  }
  return {
    ok: false,
    reason: 'no-convergence',
    lastIterate: p,
    iterations: maxIterations,
    evaluations: length.evaluations,
  };
}
