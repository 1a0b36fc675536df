/**
 * Test helper: composite 8-point Gauss–Legendre quadrature, used to check that velocity is the
 * derivative of position by integrating it (∫ₐᵇ v dt = s(b) − s(a)), never by differencing.
 * Exact for polynomials of degree ≤ 15 on each cell; error O(h¹⁶) for smooth integrands.
 */
const NODES = [
  0.1834346424956498, 0.525532409916329, 0.7966664774136267, 0.9602898564975363,
] as const;
const WEIGHTS = [
  0.362683783378362, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763,
] as const;

export function integrate(f: (t: number) => number, a: number, b: number, cells = 16): number {
  let sum = 0;
  const h = (b - a) / cells;
  for (let c = 0; c < cells; c++) {
    const middle = a + (c + 0.5) * h;
    for (let i = 0; i < NODES.length; i++) {
      const offset = 0.5 * h * NODES[i]!;
      sum += WEIGHTS[i]! * (f(middle - offset) + f(middle + offset));
    }
  }
  return 0.5 * h * sum;
}
