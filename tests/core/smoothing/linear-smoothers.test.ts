import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  FIVE_POINT_CUBIC_WEIGHTS,
  THREE_POINT_WEIGHTS,
  filterPoints,
  fivePointCubic,
  noiseGain,
  savitzkyGolayWeights,
  threePointAverage,
  threePointWeights,
} from '../../../src/core/smoothing';
import type { Vec3 } from '../../../src/core/vector';

const along = (f: (i: number) => number, n: number): Vec3[] =>
  Array.from({ length: n }, (_, i) => [f(i), 2 * f(i) - 1, -f(i)] as const);

/** Lagrange basis of `nodes` at x, computed directly from its product formula. */
const lagrange = (nodes: readonly number[], x: number): number[] =>
  nodes.map((xi, i) =>
    nodes.reduce((product, xj, j) => (j === i ? product : (product * (x - xj)) / (xi - xj)), 1),
  );

describe('threePointAverage', () => {
  it('has the lecture weights ¼, ½, ¼', () => {
    expect(THREE_POINT_WEIGHTS).toEqual([0.25, 0.5, 0.25]);
    expect(threePointWeights(1)).toEqual([0.25, 0.5, 0.25]);
  });

  it('halves a one-sample spike and gives a quarter to each neighbour', () => {
    const points = along((i) => (i === 5 ? 1 : 0), 11);
    const out = threePointAverage(points).points;
    expect(out[4]![0]).toBe(0.25);
    expect(out[5]![0]).toBe(0.5);
    expect(out[6]![0]).toBe(0.25);
  });

  it('keeps a straight line exactly, ends included, with the default fixed ends', () => {
    const line = along((i) => 0.3 * i - 2, 20);
    const out = threePointAverage(line, { passes: 3 }).points;
    out.forEach((p, i) => expect(p[0]).toBeCloseTo(line[i]![0], 13));
  });

  it('pulls a parabola i² inwards by P″/4 = ½ per pass in the interior', () => {
    const out = threePointAverage(along((i) => i * i, 12)).points;
    for (let i = 1; i < 11; i++) expect(out[i]![0]).toBeCloseTo(i * i + 0.5, 12);
  });

  it('n passes equal the binomial kernel C(2n, n + k)/4ⁿ away from the ends', () => {
    const n = 4;
    const points = along((i) => Math.sin(i * 0.7) + (i % 3), 40);
    const passes = threePointAverage(points, { passes: n, ends: 'nearest' }).points;
    const once = filterPoints(points, threePointWeights(n), 'nearest');
    expect(threePointWeights(n)).toEqual([1, 8, 28, 56, 70, 56, 28, 8, 1].map((c) => c / 256));
    for (let i = n; i < 40 - n; i++) expect(passes[i]![0]).toBeCloseTo(once[i]![0], 13);
  });

  it('has noise gain C(4n, 2n)/16ⁿ after n passes (6/16 for one, 70/256 for two)', () => {
    expect(noiseGain(threePointWeights(1))).toBeCloseTo(6 / 16, 15);
    expect(noiseGain(threePointWeights(2))).toBeCloseTo(70 / 256, 15);
  });
});

describe('fivePointCubic', () => {
  it('has the weights of the cubic through u = 0, ¼, ¾, 1 read at ½, averaged with Pᵢ', () => {
    const [a, b, c, d] = lagrange([0, 0.25, 0.75, 1], 0.5) as [number, number, number, number];
    expect([a, b, c, d].map((v) => v * 6)).toEqual(
      [-1, 4, 4, -1].map((v) => expect.closeTo(v, 14)),
    );
    const derived = [a / 2, b / 2, 0.5, c / 2, d / 2];
    derived.forEach((w, k) => expect(FIVE_POINT_CUBIC_WEIGHTS[k]).toBeCloseTo(w, 15));
    expect(FIVE_POINT_CUBIC_WEIGHTS.map((w) => w * 12)).toEqual(
      [-1, 4, 6, 4, -1].map((v) => expect.closeTo(v, 13)),
    );
  });

  it('reproduces every cubic exactly in the interior', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -2, max: 2, noNaN: true }),
          fc.double({ min: -2, max: 2, noNaN: true }),
          fc.double({ min: -2, max: 2, noNaN: true }),
          fc.double({ min: -2, max: 2, noNaN: true }),
        ),
        ([a, b, c, d]) => {
          const cubic = (i: number) => ((a * (i / 10) + b) * (i / 10) + c) * (i / 10) + d;
          const points = along(cubic, 25);
          const out = fivePointCubic(points).points;
          for (let i = 2; i < 23; i++) {
            expect(Math.abs(out[i]![0] - cubic(i))).toBeLessThan(1e-12);
          }
        },
      ),
      { numRuns: 60 },
    );
  });

  it('applies the printed end rule P′₁ = P₂ + (P₀ − P₃)/3 and keeps P₀, Pₙ', () => {
    const points = along((i) => [3, -1, 4, 1, 5, 9, 2, 6][i]!, 8);
    const out = fivePointCubic(points).points;
    expect(out[0]).toEqual(points[0]);
    expect(out[7]).toEqual(points[7]);
    expect(out[1]![0]).toBeCloseTo(4 + (3 - 1) / 3, 14);
    // Pₙ₋₁ = Pₙ₋₂ + (Pₙ − Pₙ₋₃)/3 with P₅ = 9, P₇ = 6, P₄ = 5.
    expect(out[6]![0]).toBeCloseTo(9 + (6 - 5) / 3, 14);
  });

  it('end rule: the parabola through the points at 0, 2, 3 read at 1 (Lagrange weights ⅓, 1, −⅓)', () => {
    expect(lagrange([0, 2, 3], 1)).toEqual([1 / 3, 1, -1 / 3].map((v) => expect.closeTo(v, 15)));
    const parabola = (i: number) => 0.7 * i * i - 2 * i + 0.4;
    for (const ends of ['lecture', 'lecture-averaged'] as const) {
      const out = fivePointCubic(along(parabola, 9), { ends }).points;
      expect(out[1]![0]).toBeCloseTo(parabola(1), 13);
      expect(out[7]![0]).toBeCloseTo(parabola(7), 13);
    }
  });

  it('the printed end rule amplifies noise (Σw² = 11/9), the averaged one halves it (5/9)', () => {
    expect(noiseGain([1 / 3, 0, 1, -1 / 3])).toBeCloseTo(11 / 9, 15);
    expect(noiseGain([1 / 6, 1 / 2, 1 / 2, -1 / 6])).toBeCloseTo(5 / 9, 15);
  });

  it('sits in the cubic-exact 5-tap family (a, −4a, 1 + 6a, −4a, a) next to Savitzky–Golay', () => {
    const sg = savitzkyGolayWeights(5, 3);
    const gain = (a: number) => 70 * a * a + 12 * a + 1;
    expect(sg.map((w) => w * 35)).toEqual([-3, 12, 17, 12, -3].map((v) => expect.closeTo(v, 12)));
    expect(noiseGain(sg)).toBeCloseTo(gain(-3 / 35), 14);
    expect(noiseGain(sg)).toBeCloseTo(17 / 35, 14);
    expect(noiseGain(FIVE_POINT_CUBIC_WEIGHTS)).toBeCloseTo(gain(-1 / 12), 15);
    expect(noiseGain(FIVE_POINT_CUBIC_WEIGHTS)).toBeCloseTo(35 / 72, 15);
    // Savitzky–Golay is the minimum of the family's noise gain.
    for (const a of [-0.1, -1 / 12, -0.07]) expect(gain(a)).toBeGreaterThan(noiseGain(sg));
  });

  it('returns fewer than 4 samples unchanged and says why', () => {
    const points = along((i) => i, 3);
    const result = fivePointCubic(points);
    expect(result.points).toEqual(points);
    expect(result.fallback).toMatch(/at least 4/);
  });

  it('applies only the two end rules to 4 samples', () => {
    const points = along((i) => [0, 5, 1, 2][i]!, 4);
    const out = fivePointCubic(points).points;
    expect(out[1]![0]).toBeCloseTo(1 + (0 - 2) / 3, 14);
    expect(out[2]![0]).toBeCloseTo(5 + (2 - 0) / 3, 14);
  });
});
