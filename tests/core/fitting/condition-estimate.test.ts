import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  inverseOneNormEstimate,
  upperTriangularConditionEstimate,
  upperTriangularOneNorm,
} from '../../../src/core/fitting/condition-estimate';
import { householderLeastSquares } from '../../../src/core/fitting/householder-qr';
import { conditionNumber } from '../../../src/core/fitting/singular-values';
import { designMatrix, fitKnots } from '../../../src/core/fitting/bspline-fit';

/** ‖R⁻¹‖₁ exactly: R⁻¹ column by column (back substitution on eⱼ), the largest column sum. */
function exactInverseOneNorm(r: readonly (readonly number[])[]): number {
  const n = r.length;
  let largest = 0;
  for (let j = 0; j < n; j++) {
    const x = new Array<number>(n).fill(0);
    x[j] = 1;
    for (let i = n - 1; i >= 0; i--) {
      let sum = x[i]!;
      for (let k = i + 1; k < n; k++) sum -= r[i]![k]! * x[k]!;
      x[i] = sum / r[i]![i]!;
    }
    largest = Math.max(
      largest,
      x.reduce((s, v) => s + Math.abs(v), 0),
    );
  }
  return largest;
}

/** Random upper triangular n × n: entries in [−1, 1], diagonal scaled by 10^[−3, 0]. */
const upperTriangular = fc.integer({ min: 1, max: 30 }).chain((n) =>
  fc
    .array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: n * n, maxLength: n * n })
    .chain((entries) =>
      fc
        .array(fc.double({ min: -3, max: 0, noNaN: true }), { minLength: n, maxLength: n })
        .map((exponents) =>
          Array.from({ length: n }, (_, i) =>
            Array.from({ length: n }, (_, j) => {
              if (j < i) return 0;
              const value = entries[i * n + j]!;
              if (j > i) return value;
              return (value >= 0 ? 1 : -1) * (0.1 + Math.abs(value)) * 10 ** exponents[i]!;
            }),
          ),
        ),
    ),
);

describe('upperTriangularConditionEstimate (Hager–Higham 1-norm estimator)', () => {
  it('a diagonal matrix: exactly max|dᵢ| / min|dᵢ|', () => {
    const r = [
      [4, 0, 0],
      [0, -0.5, 0],
      [0, 0, 2],
    ];
    expect(upperTriangularConditionEstimate(r)).toBe(8);
  });

  it('[[1, −a], [0, 1]], a ≥ 0 (R⁻¹ ≥ 0, where the ascent is exact): (1 + a)²', () => {
    for (const a of [0, 0.5, 3, 1e6]) {
      const r = [
        [1, -a],
        [0, 1],
      ];
      expect(upperTriangularConditionEstimate(r)).toBeCloseTo((1 + a) ** 2, 6);
    }
  });

  it('[[1, 0.5], [0, 1]]: a lower bound, 4/3 of the true ‖R⁻¹‖₁ = 1.5 (Higham’s extra vector)', () => {
    const r = [
      [1, 0.5],
      [0, 1],
    ];
    expect(inverseOneNormEstimate(r)).toBeCloseTo(4 / 3, 12);
    expect(exactInverseOneNorm(r)).toBe(1.5);
  });

  it('‖R‖₁ is the largest absolute column sum', () => {
    expect(
      upperTriangularOneNorm([
        [1, -2, 3],
        [0, 4, -5],
        [0, 0, 6],
      ]),
    ).toBe(14);
  });

  it('random matrices: a lower bound of ‖R⁻¹‖₁ within the factor 3 of Higham (1988)', () => {
    let exactCount = 0;
    let runs = 0;
    fc.assert(
      fc.property(upperTriangular, (r) => {
        const exact = exactInverseOneNorm(r);
        const estimate = inverseOneNormEstimate(r);
        expect(estimate).toBeLessThanOrEqual(exact * (1 + 1e-12));
        expect(estimate).toBeGreaterThanOrEqual(exact / 3);
        runs++;
        if (estimate >= exact * (1 - 1e-12)) exactCount++;
      }),
      { seed: 1988, numRuns: 300 },
    );
    // "Usually exact": most estimates equal the true norm.
    expect(exactCount / runs).toBeGreaterThan(0.8);
  });

  it('random matrices: within [κ₂/(3n), n·κ₂] of the SVD condition number', () => {
    fc.assert(
      fc.property(upperTriangular, (r) => {
        const n = r.length;
        const kappa2 = conditionNumber(r);
        const estimate = upperTriangularConditionEstimate(r);
        expect(estimate).toBeGreaterThanOrEqual((kappa2 / (3 * n)) * (1 - 1e-9));
        expect(estimate).toBeLessThanOrEqual(n * kappa2 * (1 + 1e-9));
      }),
      { seed: 1984, numRuns: 200 },
    );
  });

  it('R of a B-spline design matrix (200 samples, 40 control points, order 4): within [κ₂/(3n), n·κ₂]', () => {
    const n = 40;
    const knots = fitKnots(4, n, true);
    const parameters = Array.from({ length: 200 }, (_, j) => (j / 199) ** 1.5);
    const { r } = householderLeastSquares(
      designMatrix(knots, 4, parameters),
      parameters.map(() => [0]),
    );
    const kappa2 = conditionNumber(r);
    const estimate = upperTriangularConditionEstimate(r);
    expect(estimate).toBeGreaterThanOrEqual(kappa2 / (3 * n));
    expect(estimate).toBeLessThanOrEqual(n * kappa2);
  });

  it('an exact zero on the diagonal: Infinity; the empty matrix: 1', () => {
    expect(
      upperTriangularConditionEstimate([
        [1, 2],
        [0, 0],
      ]),
    ).toBe(Infinity);
    expect(upperTriangularConditionEstimate([])).toBe(1);
  });
});
