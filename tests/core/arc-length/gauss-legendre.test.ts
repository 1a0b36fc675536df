import { describe, expect, it } from 'vitest';
import {
  gaussLegendreArcLength,
  gaussLegendreRule,
  integrateGaussLegendre,
} from '../../../src/core/arc-length/gauss-legendre';
import { createHelix } from '../../../src/core/curves/helix';
import { createPolyline } from '../../../src/core/curves/polyline';
import type { Parameter } from '../../../src/core/units';

const u = (x: number) => x as Parameter;

describe('gaussLegendreRule', () => {
  // Abramowitz & Stegun, Table 25.4 (positive nodes, ascending, with their weights).
  const tabulated: Record<number, readonly (readonly [number, number])[]> = {
    2: [[0.5773502691896257, 1]],
    3: [
      [0, 0.8888888888888888],
      [0.7745966692414834, 0.5555555555555556],
    ],
    4: [
      [0.3399810435848563, 0.6521451548625461],
      [0.8611363115940526, 0.3478548451374538],
    ],
    5: [
      [0, 0.5688888888888889],
      [0.5384693101056831, 0.4786286704993665],
      [0.906179845938664, 0.2369268850561891],
    ],
    24: [
      [0.0640568928626056, 0.1279381953467522],
      [0.9382745520027328, 0.0442774388174198],
      [0.9747285559713095, 0.0285313886289337],
      [0.9951872199970214, 0.0123412297999872],
    ],
  };
  for (const [n, entries] of Object.entries(tabulated)) {
    it(`matches the tabulated ${n}-point nodes and weights`, () => {
      const rule = gaussLegendreRule(Number(n));
      for (const [node, weight] of entries) {
        const i = rule.nodes.findIndex((x) => Math.abs(x - node) < 1e-12);
        expect(i).toBeGreaterThanOrEqual(0);
        expect(rule.nodes[i]).toBeCloseTo(node, 15);
        expect(rule.weights[i]).toBeCloseTo(weight, 15);
      }
    });
  }

  it('has symmetric nodes and weights summing to 2 for every n = 2…24', () => {
    for (let n = 2; n <= 24; n++) {
      const { nodes, weights } = gaussLegendreRule(n);
      expect(nodes.length).toBe(n);
      expect(weights.reduce((a, b) => a + b, 0)).toBeCloseTo(2, 14);
      for (let i = 0; i < n; i++) {
        expect(nodes[i]! + nodes[n - 1 - i]!).toBeCloseTo(0, 15);
        expect(weights[i]).toBeCloseTo(weights[n - 1 - i]!, 15);
        if (i > 0) expect(nodes[i]!).toBeGreaterThan(nodes[i - 1]!);
      }
    }
  });

  it('integrates every monomial of degree ≤ 2n − 1 exactly on [a, b] for n = 2…24', () => {
    const a = -0.3;
    const b = 0.9;
    for (let n = 2; n <= 24; n++) {
      for (let k = 0; k < 2 * n; k++) {
        const exact = (b ** (k + 1) - a ** (k + 1)) / (k + 1);
        const value = integrateGaussLegendre((x) => x ** k, a, b, n);
        expect(Math.abs(value - exact)).toBeLessThan(1e-14);
      }
    }
  });

  it('misses x²ⁿ by exactly the error term (b − a)²ⁿ⁺¹ (n!)⁴ / ((2n + 1)((2n)!)³) · (2n)!', () => {
    const factorial = (m: number): number => (m <= 1 ? 1 : m * factorial(m - 1));
    const a = 0.5;
    const b = 2.5;
    for (let n = 2; n <= 8; n++) {
      const k = 2 * n;
      const exact = (b ** (k + 1) - a ** (k + 1)) / (k + 1);
      const predicted =
        ((b - a) ** (k + 1) * factorial(n) ** 4 * factorial(k)) / ((k + 1) * factorial(k) ** 3);
      const missed = exact - integrateGaussLegendre((x) => x ** k, a, b, n);
      expect(missed / predicted).toBeCloseTo(1, 4);
    }
  });

  it('applies the Jacobian (b − a)/2 of the change of variable, and b < a negates', () => {
    expect(integrateGaussLegendre(() => 1, 2, 5, 3)).toBeCloseTo(3, 14);
    expect(integrateGaussLegendre((x) => x, 5, 2, 3)).toBeCloseTo(-10.5, 14);
  });

  it('rejects point counts outside 2…24 and non-integers with a RangeError', () => {
    for (const n of [1, 25, 2.5, NaN]) expect(() => gaussLegendreRule(n)).toThrow(RangeError);
  });
});

describe('gaussLegendreArcLength', () => {
  it('measures a helix exactly (constant speed): t·√(r² + c²)', () => {
    const helix = createHelix(2, 0.5, 1.5);
    const theta = 2 * Math.PI * 1.5;
    const result = gaussLegendreArcLength(helix, u(0), u(1), 8);
    // The helix's speed is constant, so even one rule is exact to rounding.
    expect(result.value).toBeCloseTo(theta * Math.sqrt(4 + 0.25), 12);
    expect(result.evaluations).toEqual({ points: 0, firstDerivatives: 8, secondDerivatives: 0 });
    expect(result.errorEstimate).toBeNull();
  });

  it('measures a straight segment exactly', () => {
    const line = createPolyline([
      [1, 2, 3],
      [4, 6, 3],
    ]);
    expect(gaussLegendreArcLength(line, u(0.25), u(0.75), 2).value).toBeCloseTo(2.5, 15);
  });

  it('rejects NaN bounds with a RangeError', () => {
    const line = createPolyline([
      [0, 0, 0],
      [1, 0, 0],
    ]);
    expect(() => gaussLegendreArcLength(line, u(NaN), u(1))).toThrow(RangeError);
  });
});
