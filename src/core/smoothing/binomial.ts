/**
 * @internal C(n, k) as a double by the multiplicative formula; every partial product
 * C(n − j + i, i) is an integer, so the result is exact while it stays below 2⁵³ (n ≤ 56).
 */
export function binomialCoefficient(n: number, k: number): number {
  if (k < 0 || k > n) return 0;
  const j = Math.min(k, n - k);
  let c = 1;
  for (let i = 1; i <= j; i++) c = (c * (n - j + i)) / i;
  return c;
}
