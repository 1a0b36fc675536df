/**
 * Where the speed |P′| has an interior minimum: cusps (|P′| = 0) and near-cusps (a sharp turn
 * traced slowly). Quadrature rules assume a smooth integrand; |P′| has a kink at a cusp, and an
 * adaptive rule can be fooled by one lying close to an interval's end (the whole and the half
 * that share that end miss it alike and agree). Splitting there first removes the kink: on each
 * side |P′| is smooth again.
 *
 * Method: the sign of (P′ · P″) = |P′| d|P′|/du is sampled at `samples` equal steps per piece
 * between breakpoints; each change from − to + brackets a minimum, located by Gauss–Newton on
 * P′(u) = 0, u ← u − (P′ · P″)/|P″|² (quadratic convergence at a true cusp, where the residual is
 * zero; linear at a near-cusp), kept in the bracket and bisecting when a step would leave it.
 * Converges to PARAMETER_TOLERANCE. Minima closer than `samples` steps can hide from the sampling;
 * the pieces and the adaptive refinement then still cope, only more slowly.
 */
import type { Curve } from '../curves/curve';
import { PARAMETER_TOLERANCE } from '../tolerance';

export interface SpeedMinima {
  /** Interior parameters of speed minima in (a, b), ascending. */
  readonly parameters: readonly number[];
  readonly firstDerivatives: number;
  readonly secondDerivatives: number;
}

const rateAt = (curve: Curve, u: number): number => {
  const d1 = curve.firstDerivative(u);
  const d2 = curve.secondDerivative(u);
  return d1[0] * d2[0] + d1[1] * d2[1] + d1[2] * d2[2];
};

/** @internal Speed minima of `curve` inside (a, b), 0 ≤ a < b ≤ 1 (see the file comment). */
export function locateSpeedMinima(curve: Curve, a: number, b: number, samples = 8): SpeedMinima {
  const parameters: number[] = [];
  let evaluations = 0;
  const cuts = [a, ...curve.breakpoints.filter((u) => u > a && u < b), b];
  for (let piece = 0; piece + 1 < cuts.length; piece++) {
    const start = cuts[piece] as number;
    const end = cuts[piece + 1] as number;
    // Sample just inside the ends, so a piecewise curve's one-sided derivatives are its own.
    const inset = (end - start) * 1e-9;
    let previousU = start + inset;
    let previousRate = rateAt(curve, previousU);
    evaluations++;
    for (let k = 1; k <= samples; k++) {
      const u = k === samples ? end - inset : start + ((end - start) * k) / samples;
      const rate = rateAt(curve, u);
      evaluations++;
      if (previousRate < 0 && rate >= 0) {
        let lo = previousU;
        let hi = u;
        let x = 0.5 * (lo + hi);
        for (let iteration = 0; iteration < 60; iteration++) {
          const d1 = curve.firstDerivative(x);
          const d2 = curve.secondDerivative(x);
          evaluations++;
          const r = d1[0] * d2[0] + d1[1] * d2[1] + d1[2] * d2[2];
          const bend = d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2];
          if (r < 0) lo = x;
          else if (r > 0) hi = x;
          else break;
          let next = bend > 0 ? x - r / bend : 0.5 * (lo + hi);
          if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
          const step = Math.abs(next - x);
          x = next;
          if (step <= PARAMETER_TOLERANCE || hi - lo <= PARAMETER_TOLERANCE) break;
        }
        if (x > a && x < b) parameters.push(x);
      }
      previousU = u;
      previousRate = rate;
    }
  }
  return { parameters, firstDerivatives: evaluations, secondDerivatives: evaluations };
}
