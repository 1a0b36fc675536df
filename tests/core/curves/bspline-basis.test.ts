import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  basisDerivatives,
  basisFunction,
  basisFunctionDerivative,
  basisRow,
  clampedKnots,
  findSpan,
  knotDomain,
  nonZeroBasis,
  uniformKnots,
} from '../../../src/core/curves/bspline-basis';
import { bernstein } from '../../../src/core/curves/bezier';
import { interiorSamples } from './numeric-reference';

// A fixed seed keeps the properties deterministic; change it to explore other cases.
fc.configureGlobal({ seed: 20261215 });

const dimensions = fc
  .integer({ min: 1, max: 6 })
  .chain((order) => fc.tuple(fc.constant(order), fc.integer({ min: order, max: order + 7 })));
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const knotKinds = [
  ['uniform', uniformKnots],
  ['clamped', clampedKnots],
] as const;

describe('knot vectors', () => {
  it('where the knots are uniform for k = 4, n = 6, they are equally spaced with domain [0, 1]', () => {
    expect(uniformKnots(4, 6)).toEqual([-1, -2 / 3, -1 / 3, 0, 1 / 3, 2 / 3, 1, 4 / 3, 5 / 3, 2]);
    expect(knotDomain(uniformKnots(4, 6), 4)).toEqual([0, 1]);
  });

  it('where the knots are clamped for k = 3, n = 5, the ends are repeated k times', () => {
    expect(clampedKnots(3, 5)).toEqual([0, 0, 0, 1 / 3, 2 / 3, 1, 1, 1]);
    expect(knotDomain(clampedKnots(3, 5), 3)).toEqual([0, 1]);
  });

  it('where the order is not an integer ≥ 1 or exceeds the point count, a RangeError is raised', () => {
    expect(() => uniformKnots(0, 4)).toThrow(RangeError);
    expect(() => uniformKnots(2.5, 4)).toThrow(RangeError);
    expect(() => clampedKnots(5, 4)).toThrow(RangeError);
  });
});

describe('findSpan (Piegl & Tiller A2.1)', () => {
  it('where t is inside, on a knot, or at either end, the span holds t and has positive length', () => {
    fc.assert(
      fc.property(dimensions, unit, ([order, count], t) => {
        for (const [, make] of knotKinds) {
          const knots = make(order, count);
          const span = findSpan(knots, order, t);
          expect(span).toBeGreaterThanOrEqual(order - 1);
          expect(span).toBeLessThanOrEqual(count - 1);
          expect(knots[span]).toBeLessThanOrEqual(t);
          expect(knots[span + 1]).toBeGreaterThan(knots[span] as number);
          if (t < 1) expect(t).toBeLessThan(knots[span + 1] as number);
        }
      }),
    );
    expect(findSpan(clampedKnots(3, 5), 3, 1)).toBe(4);
    expect(findSpan(clampedKnots(3, 5), 3, 1 / 3)).toBe(3);
  });
});

describe('basis functions', () => {
  it('where the basis is summed anywhere in the domain, it is a partition of unity', () => {
    fc.assert(
      fc.property(dimensions, unit, ([order, count], t) => {
        for (const [, make] of knotKinds) {
          const knots = make(order, count);
          const row = basisRow(knots, order, t);
          expect(row.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 13);
          for (const value of row) expect(value).toBeGreaterThanOrEqual(0);
          const slopes = basisRow(knots, order, t, 1);
          expect(Math.abs(slopes.reduce((a, b) => a + b, 0))).toBeLessThan(1e-9 * count * order);
        }
      }),
    );
  });

  it('where t is outside [tᵢ, tᵢ₊ₖ), Nᵢ,ₖ(t) is zero (local support)', () => {
    fc.assert(
      fc.property(dimensions, unit, ([order, count], t) => {
        for (const [, make] of knotKinds) {
          const knots = make(order, count);
          for (let i = 0; i < count; i++) {
            const inside = (knots[i] as number) <= t && t <= (knots[i + order] as number);
            if (!inside) expect(basisFunction(knots, i, order, t)).toBe(0);
          }
          expect(basisRow(knots, order, t).filter((v) => v > 0).length).toBeLessThanOrEqual(order);
        }
      }),
    );
  });

  it('where Cox–de Boor and A2.3 evaluate the same basis, values and two derivatives agree', () => {
    fc.assert(
      fc.property(dimensions, unit, ([order, count], t) => {
        for (const [, make] of knotKinds) {
          const knots = make(order, count);
          const basis = nonZeroBasis(knots, order, t);
          for (let j = 0; j < order; j++) {
            const i = basis.firstIndex + j;
            const scale = count ** 2;
            expect(basis.values[j]).toBeCloseTo(basisFunction(knots, i, order, t), 13);
            expect(
              Math.abs(
                (basis.firstDerivatives[j] as number) -
                  basisFunctionDerivative(knots, i, order, t, 1),
              ),
            ).toBeLessThan(1e-11 * scale);
            expect(
              Math.abs(
                (basis.secondDerivatives[j] as number) -
                  basisFunctionDerivative(knots, i, order, t, 2),
              ),
            ).toBeLessThan(1e-10 * scale * count);
          }
        }
      }),
    );
  });

  it('where the knots are uniform and the order is 4, the basis is the classic cubic closed form', () => {
    // On a span with local s ∈ [0, 1): (1 − s)³/6, (3s³ − 6s² + 4)/6, (−3s³ + 3s² + 3s + 1)/6, s³/6.
    const count = 7;
    const knots = uniformKnots(4, count);
    const spans = count - 3;
    for (const t of interiorSamples(0, 1, 23)) {
      const basis = nonZeroBasis(knots, 4, t);
      const s = t * spans - Math.floor(t * spans);
      const expected = [
        (1 - s) ** 3 / 6,
        (3 * s ** 3 - 6 * s ** 2 + 4) / 6,
        (-3 * s ** 3 + 3 * s ** 2 + 3 * s + 1) / 6,
        s ** 3 / 6,
      ];
      // d/dt = spans · d/ds.
      const expectedSlope = [
        (-3 * (1 - s) ** 2) / 6,
        (9 * s ** 2 - 12 * s) / 6,
        (-9 * s ** 2 + 6 * s + 3) / 6,
        (3 * s ** 2) / 6,
      ].map((v) => v * spans);
      const expectedCurvature = [(6 * (1 - s)) / 6, (18 * s - 12) / 6, (-18 * s + 6) / 6, s].map(
        (v) => v * spans * spans,
      );
      expected.forEach((v, j) => expect(basis.values[j]).toBeCloseTo(v, 14));
      expectedSlope.forEach((v, j) => expect(basis.firstDerivatives[j]).toBeCloseTo(v, 12));
      expectedCurvature.forEach((v, j) => expect(basis.secondDerivatives[j]).toBeCloseTo(v, 11));
    }
  });

  it('where the knots are clamped with n = k, the basis is the Bernstein basis of degree k − 1', () => {
    for (let order = 1; order <= 7; order++) {
      const knots = clampedKnots(order, order);
      for (const t of [0, 0.13, 0.5, 0.77, 1]) {
        const row = basisRow(knots, order, t);
        row.forEach((v, i) => expect(v).toBeCloseTo(bernstein(order - 1, i, t), 14));
      }
    }
  });

  it('where the derivative order reaches the B-spline order, A2.3 returns zeros', () => {
    const knots = clampedKnots(3, 5);
    const derivatives = basisDerivatives(knots, findSpan(knots, 3, 0.4), 3, 0.4, 4);
    expect(derivatives[3]).toEqual([0, 0, 0]);
    expect(derivatives[4]).toEqual([0, 0, 0]);
    expect(basisFunctionDerivative(knots, 2, 3, 0.4, 3)).toBe(0);
  });

  it('where t is at the right end of a clamped domain, the last basis function is 1', () => {
    const knots = clampedKnots(4, 6);
    expect(basisRow(knots, 4, 1)).toEqual([0, 0, 0, 0, 0, 1]);
    expect(basisRow(knots, 4, 0)).toEqual([1, 0, 0, 0, 0, 0]);
    expect(basisFunction(knots, 5, 4, 1)).toBe(1);
  });

  it('where t is outside the domain it is clamped, and NaN raises a RangeError', () => {
    const knots = clampedKnots(3, 4);
    expect(basisRow(knots, 3, -2)).toEqual(basisRow(knots, 3, 0));
    expect(basisRow(knots, 3, 7)).toEqual(basisRow(knots, 3, 1));
    expect(() => nonZeroBasis(knots, 3, NaN)).toThrow(RangeError);
    expect(() => basisRow(knots, 3, 0.5, 3)).toThrow(RangeError);
  });
});
