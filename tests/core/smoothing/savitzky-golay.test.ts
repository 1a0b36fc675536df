import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  savitzkyGolay,
  savitzkyGolayWeights,
  type SavitzkyGolayMode,
} from '../../../src/core/smoothing';
import type { Vec3 } from '../../../src/core/vector';

const series = (values: readonly number[]): Vec3[] => values.map((v) => [v, 0, -v] as const);
const xs = (points: readonly Vec3[]) => points.map((p) => p[0]);

/** The example of SciPy's savgol_filter documentation. */
const SCIPY_EXAMPLE = [2, 2, 5, 2, 1, 0, 1, 4, 9];

describe('savitzkyGolayWeights', () => {
  it('matches the tabulated 5/2, 7/2 and 9/4 weights (Savitzky & Golay 1964, corrected)', () => {
    expect(savitzkyGolayWeights(5, 2).map((w) => w * 35)).toEqual(
      [-3, 12, 17, 12, -3].map((v) => expect.closeTo(v, 12)),
    );
    expect(savitzkyGolayWeights(7, 2).map((w) => w * 21)).toEqual(
      [-2, 3, 6, 7, 6, 3, -2].map((v) => expect.closeTo(v, 12)),
    );
    expect(savitzkyGolayWeights(9, 4).map((w) => w * 429)).toEqual(
      [15, -55, 30, 135, 179, 135, 30, -55, 15].map((v) => expect.closeTo(v, 11)),
    );
  });

  it('gives an odd order the weights of the even order below it', () => {
    for (const [window, order] of [
      [7, 3],
      [9, 5],
      [11, 1],
    ] as const) {
      const odd = savitzkyGolayWeights(window, order);
      const even = savitzkyGolayWeights(window, order - 1);
      odd.forEach((w, k) => expect(w).toBeCloseTo(even[k]!, 12));
    }
  });

  it('order 0 is the moving average', () => {
    savitzkyGolayWeights(7, 0).forEach((w) => expect(w).toBeCloseTo(1 / 7, 15));
  });

  it('refuses an even window and an order not below the window', () => {
    expect(() => savitzkyGolayWeights(6, 2)).toThrow(RangeError);
    expect(() => savitzkyGolayWeights(5, 5)).toThrow(RangeError);
    expect(() => savitzkyGolayWeights(Number.NaN, 2)).toThrow(RangeError);
  });
});

describe('savitzkyGolay end modes (SciPy savgol_filter conventions)', () => {
  it("'interp' gives SciPy's documented example, values derived by hand", () => {
    // Interior: (−3, 12, 17, 12, −3)/35. Ends: the parabola fitted to the first/last window, read
    // at offsets −2, −1 (weights (31, 9, −3, −5, 3)/35 and (9, 13, 12, 6, −5)/35). The last five
    // samples 1, 0, 1, 4, 9 lie on a parabola, so they come back unchanged.
    const expected = [58 / 35, 111 / 35, 124 / 35, 100 / 35, 23 / 35, 6 / 35, 1, 4, 9];
    const out = xs(savitzkyGolay(series(SCIPY_EXAMPLE), { window: 5, order: 2 }).points);
    out.forEach((v, i) => expect(v).toBeCloseTo(expected[i]!, 12));
    // SciPy's docs print [1.66, 3.17, 3.54, 2.86, 0.66, 0.17, 1., 4., 9.].
    [1.66, 3.17, 3.54, 2.86, 0.66, 0.17, 1, 4, 9].forEach((v, i) =>
      expect(Math.abs(out[i]! - v)).toBeLessThan(0.005),
    );
  });

  it("'nearest' repeats the end sample (SciPy's docs: 1.74, 3.03, …, 4.6, 7.97)", () => {
    // Index 0 sees 2 2 | 2 2 5: (−6 + 24 + 34 + 24 − 15)/35 = 61/35; index 8 sees 1 4 9 | 9 9.
    const out = xs(
      savitzkyGolay(series(SCIPY_EXAMPLE), { window: 5, order: 2, mode: 'nearest' }).points,
    );
    expect(out[0]).toBeCloseTo(61 / 35, 13);
    expect(out[1]).toBeCloseTo(106 / 35, 13);
    expect(out[7]).toBeCloseTo(161 / 35, 13);
    expect(out[8]).toBeCloseTo(279 / 35, 13);
    [1.74, 3.03, 3.54, 2.86, 0.66, 0.17, 1, 4.6, 7.97].forEach((v, i) =>
      expect(Math.abs(out[i]! - v)).toBeLessThan(0.005),
    );
  });

  it("'mirror' reflects about the end sample without repeating it (5 2 | 2 2 5)", () => {
    const out = xs(
      savitzkyGolay(series(SCIPY_EXAMPLE), { window: 5, order: 2, mode: 'mirror' }).points,
    );
    expect(out[0]).toBeCloseTo((-3 * 5 + 12 * 2 + 17 * 2 + 12 * 2 - 3 * 5) / 35, 13);
    expect(out[1]).toBeCloseTo((-3 * 2 + 12 * 2 + 17 * 2 + 12 * 5 - 3 * 2) / 35, 13);
    expect(out[8]).toBeCloseTo((-3 * 1 + 12 * 4 + 17 * 9 + 12 * 4 - 3 * 1) / 35, 13);
  });

  it("'wrap' continues from the other end (4 9 | 2 2 5)", () => {
    const out = xs(
      savitzkyGolay(series(SCIPY_EXAMPLE), { window: 5, order: 2, mode: 'wrap' }).points,
    );
    expect(out[0]).toBeCloseTo((-3 * 4 + 12 * 9 + 17 * 2 + 12 * 2 - 3 * 5) / 35, 13);
    expect(out[8]).toBeCloseTo((-3 * 1 + 12 * 4 + 17 * 9 + 12 * 2 - 3 * 2) / 35, 13);
  });

  it("'constant' pads with cval (0 by default, per coordinate when given)", () => {
    const zero = xs(
      savitzkyGolay(series(SCIPY_EXAMPLE), { window: 5, order: 2, mode: 'constant' }).points,
    );
    expect(zero[0]).toBeCloseTo((17 * 2 + 12 * 2 - 3 * 5) / 35, 13);
    const seven = xs(
      savitzkyGolay(series(SCIPY_EXAMPLE), {
        window: 5,
        order: 2,
        mode: 'constant',
        constant: [7, 0, 0],
      }).points,
    );
    expect(seven[0]).toBeCloseTo((-3 * 7 + 12 * 7 + 17 * 2 + 12 * 2 - 3 * 5) / 35, 13);
  });

  it("'mirror' wider than the data reflects again (period 2(N − 1))", () => {
    // N = 3, window 9: positions −4 … 4 around index 0 map to 2 1 0 1 | 0 1 2 | 1 0.
    const data = [1, 10, 100];
    const w = savitzkyGolayWeights(9, 0);
    const out = xs(savitzkyGolay(series(data), { window: 9, order: 0, mode: 'mirror' }).points);
    const seen = [100, 10, 1, 10, 1, 10, 100, 10, 1];
    expect(out[0]).toBeCloseTo(
      seen.reduce((s, v, k) => s + v * w[k]!, 0),
      12,
    );
  });

  it("'interp' reproduces every polynomial of degree ≤ order, ends included", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 6 }),
        fc.integer({ min: 0, max: 5 }),
        fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 6, maxLength: 6 }),
        (m, orderSeed, coefficients) => {
          const window = 2 * m + 1;
          const order = orderSeed % window;
          const poly = (i: number) =>
            coefficients.slice(0, order + 1).reduce((s, c, j) => s + c * (i / 10) ** j, 0);
          const data = Array.from({ length: window + 7 }, (_, i) => poly(i));
          const out = xs(savitzkyGolay(series(data), { window, order }).points);
          out.forEach((v, i) => expect(Math.abs(v - poly(i))).toBeLessThan(1e-10));
        },
      ),
      { numRuns: 60 },
    );
  });

  it("'interp' with fewer samples than the window fits one polynomial to all and says so", () => {
    const result = savitzkyGolay(series([1, 4, 9]), { window: 7, order: 2 });
    expect(xs(result.points)).toEqual([1, 4, 9].map((v) => expect.closeTo(v, 12)));
    expect(result.fallback).toMatch(/fewer than the window/);
  });

  it.each(['mirror', 'nearest', 'wrap', 'interp'] as SavitzkyGolayMode[])(
    "keeps a constant under '%s'",
    (mode) => {
      const out = xs(
        savitzkyGolay(series(new Array(12).fill(3.5)), { window: 7, order: 3, mode }).points,
      );
      out.forEach((v) => expect(v).toBeCloseTo(3.5, 13));
    },
  );
});
