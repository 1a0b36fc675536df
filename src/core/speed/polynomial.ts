/**
 * Polynomials in the power basis on a local parameter u ∈ [0, 1], c₀ + c₁u + … + c_d u^d: the
 * pieces of the keyed distance–time curves. Internal to src/core/speed.
 * @internal
 */

export type Polynomial = readonly number[];

/** p(u) by Horner's rule; error ≤ (2d + 1)·ε·Σ|c_k| for u ∈ [0, 1]. */
export function evaluatePolynomial(coefficients: Polynomial, u: number): number {
  let value = 0;
  for (let k = coefficients.length - 1; k >= 0; k--) value = value * u + coefficients[k]!;
  return value;
}

/** Coefficients of p′ (exact: integer multiples). The derivative of a constant is [0]. */
export function derivativePolynomial(coefficients: Polynomial): Polynomial {
  if (coefficients.length <= 1) return [0];
  return coefficients.slice(1).map((c, k) => (k + 1) * c);
}

/**
 * The real roots of p in the open interval (0, 1), sorted, found by isolation through the
 * derivative: the roots of p′ split [0, 1] into pieces where p is monotone, each holding at most
 * one root, found by bisection on a sign change (52+ halvings: to the last bit of u). Roots of
 * even multiplicity (touching zero without a sign change) are reported only where they coincide
 * with a root of p′ at which |p| ≤ `zero`. Degree ≤ ~6 is intended (recursion depth = degree).
 * A polynomial that is identically zero (all |c| ≤ `zero`) has no isolated roots: [] is returned.
 */
export function rootsInUnitInterval(coefficients: Polynomial, zero = 0): number[] {
  const degree = effectiveDegree(coefficients, zero);
  if (degree <= 0) return [];
  if (degree === 1) {
    const root = -coefficients[0]! / coefficients[1]!;
    return root > 0 && root < 1 ? [root] : [];
  }
  const critical = rootsInUnitInterval(derivativePolynomial(coefficients), zero);
  const knots = [0, ...critical, 1];
  const roots: number[] = [];
  for (let i = 0; i + 1 < knots.length; i++) {
    const low = knots[i]!;
    const high = knots[i + 1]!;
    const valueLow = evaluatePolynomial(coefficients, low);
    const valueHigh = evaluatePolynomial(coefficients, high);
    if (i > 0 && Math.abs(valueLow) <= zero) {
      if (roots[roots.length - 1] !== low) roots.push(low);
      continue;
    }
    if (valueLow * valueHigh < 0) roots.push(bisect(coefficients, low, high, valueLow));
  }
  return roots.filter((r) => r > 0 && r < 1);
}

function effectiveDegree(coefficients: Polynomial, zero: number): number {
  for (let k = coefficients.length - 1; k >= 0; k--) {
    if (Math.abs(coefficients[k]!) > zero) return k;
  }
  return -1;
}

function bisect(coefficients: Polynomial, low: number, high: number, valueLow: number): number {
  let a = low;
  let b = high;
  const signLow = Math.sign(valueLow);
  for (let iteration = 0; iteration < 200; iteration++) {
    const middle = 0.5 * (a + b);
    if (middle <= a || middle >= b) break;
    if (Math.sign(evaluatePolynomial(coefficients, middle)) === signLow) a = middle;
    else b = middle;
  }
  return 0.5 * (a + b);
}
