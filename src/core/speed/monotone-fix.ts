/**
 * The monotone fix for keyed distance–time curves: Fritsch & Carlson, "Monotone Piecewise Cubic
 * Interpolation", SIAM J. Numer. Anal. 17(2), 1980. Returns new keys whose velocities make the
 * cubic Hermite curve monotone on every interval where the keys are (so the object never runs
 * backwards unless the positions themselves go back).
 *
 * Algorithm (their steps 1–5): start from the curve's velocities mᵢ (given, or resolved from the
 * data); with secants δₖ = Δsₖ/Δtₖ, set mᵢ = 0 where it points against a neighbouring secant or a
 * neighbouring secant is 0 (a flat interval or a local extremum of the keys); then on each
 * interval with α = mₖ/δₖ, β = mₖ₊₁/δₖ and α² + β² > 9, scale both by τ = 3/√(α² + β²). The
 * circle α² + β² ≤ 9 lies inside their monotonicity region, so each interval is monotone, and
 * shrinking a slope never breaks the interval before it. Keys that already satisfy the
 * conditions keep their velocities exactly.
 *
 * Accelerations are dropped (a = null): the conditions are for cubic pieces. Keys must pass
 * `checkKeys`; raises RangeError otherwise. Cost O(n).
 */
import {
  checkKeys,
  resolveVelocities,
  type DistanceTimeKey,
  type ResolvedKey,
} from './general-distance-time';

export function monotoneKeys(keys: readonly DistanceTimeKey[]): ResolvedKey[] {
  const check = checkKeys(keys);
  if (!check.ok) throw new RangeError(`distance–time keys: ${check.message}`);
  const slopes = resolveVelocities(keys);
  const secants: number[] = [];
  for (let k = 0; k + 1 < keys.length; k++) {
    secants.push((keys[k + 1]!.s - keys[k]!.s) / (keys[k + 1]!.t - keys[k]!.t));
  }
  for (let i = 0; i < keys.length; i++) {
    for (const secant of [secants[i - 1], secants[i]]) {
      if (secant === undefined) continue;
      if (secant === 0 || slopes[i]! * secant < 0) slopes[i] = 0;
    }
  }
  secants.forEach((secant, k) => {
    if (secant === 0) return;
    // α² + β² > 9 and the scaling by τ, written without dividing by δ (which may be denormal):
    // mₖ² + mₖ₊₁² > 9δ², then mₖ ← 3|δ| mₖ / √(mₖ² + mₖ₊₁²), likewise mₖ₊₁.
    const norm = Math.hypot(slopes[k]!, slopes[k + 1]!);
    const limit = 3 * Math.abs(secant);
    if (norm > limit) {
      slopes[k] = (limit * slopes[k]!) / norm;
      slopes[k + 1] = (limit * slopes[k + 1]!) / norm;
    }
  });
  return keys.map((key, i) => ({ t: key.t, s: key.s, v: slopes[i]!, a: null }));
}
