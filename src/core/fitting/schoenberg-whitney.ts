/**
 * The Schoenberg–Whitney condition (Schoenberg & Whitney 1953; de Boor, A Practical Guide to
 * Splines, ch. XIII): the least-squares matrix N (Nⱼᵢ = Nᵢ,ₖ(uⱼ)) has full column rank n exactly
 * when some n of the distinct parameters u₍₀₎ < … < u₍ₙ₋₁₎ can be matched to the basis functions
 * in order with Nᵢ,ₖ(u₍ᵢ₎) ≠ 0, i.e. every control point has "its own" sample inside its support
 * [τᵢ, τᵢ₊ₖ]. When it fails, some stretch of knot spans holds fewer samples than the control points
 * that act on it, and those control points are not determined.
 *
 * Algorithm: greedy matching, each basis function in turn taking the earliest unused parameter in
 * its support. The supports' ends increase with i, so the greedy choice is optimal (it fails only
 * when no matching exists). The support test uses the basis values themselves (Nᵢ,ₖ(u) > 0), so
 * the endpoint conventions of bspline-basis.ts apply. Cost O(m·k²).
 */
import { nonZeroBasis, type KnotVector } from '../curves/bspline-basis';

export type SchoenbergWhitney =
  | { readonly ok: true }
  | {
      readonly ok: false;
      /** The first control point (basis function) left without a sample of its own. */
      readonly controlPoint: number;
      /** Its support [τᵢ, τᵢ₊ₖ] in the knot parameter. */
      readonly support: readonly [number, number];
    };

/** `parameters`: distinct, sorted increasingly, inside the knot domain. */
export function checkSchoenbergWhitney(
  knots: KnotVector,
  order: number,
  parameters: readonly number[],
): SchoenbergWhitney {
  const count = knots.length - order;
  // For each parameter, the range of basis indices that are non-zero there.
  const nonZero = parameters.map((u) => {
    const basis = nonZeroBasis(knots, order, u);
    let first = -1;
    let last = -1;
    basis.values.forEach((value, j) => {
      if (value > 0) {
        if (first < 0) first = basis.firstIndex + j;
        last = basis.firstIndex + j;
      }
    });
    return [first, last] as const;
  });
  let next = 0;
  for (let i = 0; i < count; i++) {
    // Parameters whose non-zero functions all end before i lie left of its support: skip them.
    while (next < parameters.length && nonZero[next]![1] < i) next++;
    const candidate = nonZero[next];
    // The next parameter starts right of the support (or none is left): i has no sample.
    if (candidate === undefined || candidate[0] > i) {
      return { ok: false, controlPoint: i, support: [knots[i]!, knots[i + order]!] };
    }
    next++;
  }
  return { ok: true };
}
