import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { adaptiveForwardDifferenceTable } from '../../../src/core/arc-length/adaptive-forward-differences';
import { adaptiveGaussArcLength } from '../../../src/core/arc-length/adaptive-gauss';
import { forwardDifferenceTable } from '../../../src/core/arc-length/forward-differences';
import { createCubicBezier } from '../../../src/core/curves/bezier';
import { createPolyline } from '../../../src/core/curves/polyline';
import type { Curve } from '../../../src/core/curves/curve';
import type { Parameter } from '../../../src/core/units';
import type { Vec3 } from '../../../src/core/vector';
import { cuspCubic, gentleCubic, quadratic } from './fixtures';

const u = (x: number) => x as Parameter;

/** The cubic Bézier through P₀, P₁, P₂ whose P₃ puts a cusp at u = c: P′(c) = 0. */
function cuspAt(p0: Vec3, p1: Vec3, p2: Vec3, c: number) {
  const p3 = [0, 1, 2].map(
    (i) =>
      p2[i]! - ((1 - c) ** 2 * (p1[i]! - p0[i]!) + 2 * c * (1 - c) * (p2[i]! - p1[i]!)) / c ** 2,
  ) as unknown as Vec3;
  const curve = createCubicBezier(p0, p1, p2, p3);
  // The reference is cut at the known cusp, so it needs no cusp search of its own.
  const options = { tolerance: 1e-15 };
  const exact =
    adaptiveGaussArcLength(curve, u(0), u(c), options).value +
    adaptiveGaussArcLength(curve, u(c), u(1), options).value;
  return { curve, exact };
}

/**
 * Whether the speed minima of `curve` are at least `gap` apart in u (brute force on a fine grid):
 * the cusp search samples 64 steps per piece and documents that closer minima can hide.
 */
function minimaSeparated(curve: Curve, gap: number): boolean {
  const n = 4096;
  const speed = (k: number) => Math.hypot(...curve.firstDerivative(u(k / n)));
  const minima: number[] = [];
  for (let k = 1; k < n; k++) {
    const here = speed(k);
    if (here < speed(k - 1) && here <= speed(k + 1)) minima.push(k / n);
  }
  return minima.every((x, i) => i === 0 || x - minima[i - 1]! > gap);
}

describe('adaptiveForwardDifferenceTable', () => {
  it('reaches the length within its own error estimate', () => {
    const curve = gentleCubic();
    const exact = adaptiveGaussArcLength(curve, u(0), u(1)).value;
    const result = adaptiveForwardDifferenceTable(curve, { tolerance: 1e-8 });
    const length = result.value.lengths.at(-1)!;
    expect(exact - length).toBeGreaterThan(0);
    expect(exact - length).toBeLessThan(3 * result.errorEstimate!);
    expect(exact - length).toBeGreaterThan(result.errorEstimate! / 3);
  });

  it('bounds its error on a cusp at a non-dyadic u (the back-and-forth interval)', () => {
    // Found by an independent check: the interval holding the cusp passed the chord test.
    const { curve, exact } = cuspAt([-0.2, 0.4, 0.1], [0.9, -0.3, 0.5], [0.6, 0.8, -0.7], 0.3);
    for (const tolerance of [1e-6, 1e-9]) {
      const result = adaptiveForwardDifferenceTable(curve, { tolerance });
      const error = exact - result.value.lengths.at(-1)!;
      expect(error).toBeGreaterThan(0);
      expect(result.errorEstimate!).toBeGreaterThanOrEqual(error);
      expect(result.errorEstimate!).toBeLessThan(10 * error); // and not wildly pessimistic
    }
  });

  it('never estimates below the true error on random cusp cubics (tolerance 1e-10 … 1e-5)', () => {
    const coordinate = fc.double({ min: -1, max: 1, noNaN: true });
    const point = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;
    fc.assert(
      fc.property(
        point,
        point,
        point,
        fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        fc.double({ min: 5, max: 10, noNaN: true }),
        (p0, p1, p2, c, digits) => {
          const { curve, exact } = cuspAt(p0, p1, p2, c);
          // A flat control polygon (P₀, P₁, P₂ within 1e-2 of a line) makes hooks and hairpins far
          // narrower than any interval, which no point evaluation sees (the method's comment).
          const e1 = [0, 1, 2].map((i) => p1[i]! - p0[i]!);
          const e2 = [0, 1, 2].map((i) => p2[i]! - p1[i]!);
          const area = Math.hypot(
            e1[1]! * e2[2]! - e1[2]! * e2[1]!,
            e1[2]! * e2[0]! - e1[0]! * e2[2]!,
            e1[0]! * e2[1]! - e1[1]! * e2[0]!,
          );
          fc.pre(area > 1e-2 * Math.max(Math.hypot(...e1), Math.hypot(...e2)) && exact > 1e-3);
          fc.pre(minimaSeparated(curve, 1 / 16));
          const result = adaptiveForwardDifferenceTable(curve, { tolerance: 10 ** -digits });
          const error = Math.abs(exact - result.value.lengths.at(-1)!);
          // Below 1e-13 of the length the comparison sees rounding: the chord sum's (an ulp or so
          // per point) and the reference's (16 ulps per interval).
          expect(result.errorEstimate! + 1e-13 * exact).toBeGreaterThanOrEqual(error);
        },
      ),
      { numRuns: 100 },
    );
  });

  it('spends its points where the polyline is far from the curve', () => {
    // The quadratic's tight bend is at u ≈ 0.4; its ends are nearly straight.
    const { value } = adaptiveForwardDifferenceTable(quadratic(), { tolerance: 1e-8 });
    const gaps = value.parameters.slice(1).map((x, i) => x - value.parameters[i]!);
    const bend = gaps.filter((_, i) => Math.abs(value.parameters[i]! - 0.4) < 0.1);
    const ends = gaps.filter((_, i) => value.parameters[i]! > 0.9);
    expect(Math.max(...bend)).toBeLessThan(Math.min(...ends));
  });

  it('is more accurate than the uniform table for the same number of points', () => {
    const curve = cuspCubic();
    const exact = adaptiveGaussArcLength(curve, u(0), u(1)).value;
    const adaptive = adaptiveForwardDifferenceTable(curve, { tolerance: 1e-7 });
    const points = adaptive.evaluations.points;
    const uniform = forwardDifferenceTable(curve, points - 1).value;
    expect(exact - adaptive.value.lengths.at(-1)!).toBeLessThan(exact - uniform.lengths.at(-1)!);
  });

  it('adds nothing to a straight run: every midpoint lies on its chord', () => {
    const line = createPolyline([
      [0, 0, 0],
      [2, 0, 0],
    ]);
    const { value, evaluations, errorEstimate } = adaptiveForwardDifferenceTable(line);
    expect(value.lengths.at(-1)).toBeCloseTo(2, 15);
    expect(evaluations.points).toBe(9 + 8); // 8 starting intervals and their midpoints
    expect(errorEstimate).toBe(0);
  });

  it('keeps the table ascending in u and in s', () => {
    const { value } = adaptiveForwardDifferenceTable(cuspCubic(), { tolerance: 1e-6 });
    for (let i = 1; i < value.parameters.length; i++) {
      expect(value.parameters[i]!).toBeGreaterThan(value.parameters[i - 1]!);
      expect(value.lengths[i]!).toBeGreaterThanOrEqual(value.lengths[i - 1]!);
    }
  });

  it('rejects a NaN tolerance with a RangeError', () => {
    expect(() => adaptiveForwardDifferenceTable(gentleCubic(), { tolerance: NaN })).toThrow(
      RangeError,
    );
  });
});
