import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  alignClosedShapes,
  alignmentCost,
  applyAlignment,
  type Point2,
} from '../../../src/core/inbetween';
import { polygon } from './helpers';

const bruteForce = (a: readonly Point2[], b: readonly Point2[]) => {
  const costs: number[] = [];
  const reversedCosts: number[] = [];
  for (let o = 0; o < a.length; o++) {
    costs.push(alignmentCost(a, b, { offset: o, reversed: false }));
    reversedCosts.push(alignmentCost(a, b, { offset: o, reversed: true }));
  }
  return { costs, reversedCosts };
};

const pointList = (min: number, max: number) =>
  fc.integer({ min, max }).chain((n) =>
    fc.tuple(
      fc.array(
        fc.tuple(
          fc.double({ min: -10, max: 10, noNaN: true }),
          fc.double({ min: -10, max: 10, noNaN: true }),
        ),
        {
          minLength: n,
          maxLength: n,
        },
      ),
      fc.array(
        fc.tuple(
          fc.double({ min: -10, max: 10, noNaN: true }),
          fc.double({ min: -10, max: 10, noNaN: true }),
        ),
        {
          minLength: n,
          maxLength: n,
        },
      ),
    ),
  );

describe('alignClosedShapes', () => {
  it('finds the rotation of a shifted copy: b = a started 7 points later gives offset 7, cost 0', () => {
    const a = polygon(40, 1, 0, 0, 0.1);
    const b = applyAlignment(a, { offset: 33, reversed: false }); // b[i] = a[i + 33]
    const result = alignClosedShapes(a, b);
    expect(result.reversed).toBe(false);
    expect(result.offset).toBe(7);
    expect(result.cost).toBeLessThan(1e-12);
  });

  it('finds the reversed winding of a shape drawn clockwise', () => {
    const a = polygon(50, 2, 0, 0, 0.3).map(([x, y]) => [x * 1.5, y] as const);
    const b = applyAlignment(a, { offset: 12, reversed: true });
    const result = alignClosedShapes(a, b);
    expect(result.reversed).toBe(true);
    expect(alignmentCost(a, b, result)).toBeLessThan(1e-12);
  });

  it('agrees with the direct sums for every offset and both windings (FFT path, 1e-12 relative)', () => {
    fc.assert(
      fc.property(pointList(33, 80), ([a, b]) => {
        const result = alignClosedShapes(a, b);
        const direct = bruteForce(a, b);
        const scale = 1 + a.concat(b).reduce((s, p) => s + p[0] * p[0] + p[1] * p[1], 0);
        for (let o = 0; o < a.length; o++) {
          expect(Math.abs(result.costs[o]! - direct.costs[o]!)).toBeLessThan(1e-12 * scale);
          expect(Math.abs(result.reversedCosts[o]! - direct.reversedCosts[o]!)).toBeLessThan(
            1e-12 * scale,
          );
        }
        const least = Math.min(...direct.costs, ...direct.reversedCosts);
        expect(result.cost - least).toBeLessThan(1e-9 * scale);
      }),
      { numRuns: 40 },
    );
  });

  it('agrees with the direct sums on the small-n path too (n ≤ 32)', () => {
    fc.assert(
      fc.property(pointList(1, 32), ([a, b]) => {
        const result = alignClosedShapes(a, b);
        const direct = bruteForce(a, b);
        const least = Math.min(...direct.costs, ...direct.reversedCosts);
        expect(Math.abs(result.cost - least)).toBeLessThan(1e-9 * (1 + least));
      }),
      { numRuns: 60 },
    );
  });

  it('compares about the centroids when asked: a far-away shifted copy aligns as if in place', () => {
    const a = polygon(36, 1, 0, 0, 0.2);
    const b = applyAlignment(
      a.map(([x, y]) => [x + 100, y - 50] as const),
      { offset: 5, reversed: false },
    );
    const result = alignClosedShapes(a, b, { centroids: 'subtract' });
    expect(result.offset).toBe(31);
    expect(result.cost).toBeLessThan(1e-9);
  });

  it('keeps the first of equal costs (a circle against itself: offset 0, same winding)', () => {
    const a = polygon(64);
    const result = alignClosedShapes(a, a);
    expect(result.offset).toBe(0);
    expect(result.reversed).toBe(false);
  });

  it('refuses lists of unequal length or non-finite points', () => {
    expect(() => alignClosedShapes(polygon(3), polygon(4))).toThrow(RangeError);
    expect(() => alignClosedShapes([[NaN, 0]], [[0, 0]])).toThrow(RangeError);
  });

  it('never gives NaN, even for coincident points', () => {
    const a: Point2[] = Array.from({ length: 40 }, () => [1, 1]);
    const result = alignClosedShapes(a, a);
    expect(Number.isFinite(result.cost)).toBe(true);
    expect(result.costs.every(Number.isFinite)).toBe(true);
  });
});
