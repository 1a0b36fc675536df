import { describe, expect, it } from 'vitest';
import { choleskySolve } from '../../../src/core/fitting/cholesky';
import { multiply, normalEquations } from '../../../src/core/fitting/dense-matrix';
import { householderLeastSquares } from '../../../src/core/fitting/householder-qr';
import { conditionNumber, singularValues } from '../../../src/core/fitting/singular-values';

/** The n × n Hilbert matrix 1/(i + j + 1), the classic ill-conditioned example. */
const hilbert = (n: number) =>
  Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => 1 / (i + j + 1)));

describe('normalEquations', () => {
  it('forms AᵀA and AᵀB', () => {
    const a = [
      [1, 2],
      [3, 4],
      [5, 6],
    ];
    const b = [[1], [0], [2]];
    const { gram, right } = normalEquations(a, b);
    expect(gram).toEqual([
      [35, 44],
      [44, 56],
    ]);
    expect(right).toEqual([[11], [14]]);
  });
});

describe('choleskySolve', () => {
  it('solves a symmetric positive definite system exactly (3 × 3 with integer solution)', () => {
    const a = [
      [4, 12, -16],
      [12, 37, -43],
      [-16, -43, 98],
    ];
    const x = [[1], [-2], [3]];
    const b = multiply(a, x);
    const result = choleskySolve(a, b);
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    result.solution.forEach((row, i) => expect(row[0]!).toBeCloseTo(x[i]![0]!, 12));
  });

  it('reports the column where a singular matrix breaks down', () => {
    const a = [
      [1, 2],
      [2, 4],
    ];
    expect(choleskySolve(a, [[1], [2]])).toEqual({ ok: false, column: 1 });
  });
});

describe('householderLeastSquares', () => {
  it('solves a consistent overdetermined system exactly', () => {
    const a = [
      [1, 0],
      [1, 1],
      [1, 2],
      [1, 3],
    ];
    const b = a.map((row) => [2 + 3 * row[1]!]);
    const { solution } = householderLeastSquares(a, b);
    expect(solution[0]![0]!).toBeCloseTo(2, 14);
    expect(solution[1]![0]!).toBeCloseTo(3, 14);
  });

  it('gives the least-squares line of a classic data set (closed form by the normal equations)', () => {
    // Points (0, 1), (1, 3), (2, 2): slope ½, intercept 1.5.
    const a = [
      [1, 0],
      [1, 1],
      [1, 2],
    ];
    const { solution } = householderLeastSquares(a, [[1], [3], [2]]);
    expect(solution[0]![0]!).toBeCloseTo(1.5, 14);
    expect(solution[1]![0]!).toBeCloseTo(0.5, 14);
  });

  it('keeps |R| equal to the singular values of A (QR preserves them)', () => {
    const a = [
      [2, -1, 0],
      [-1, 2, -1],
      [0, -1, 2],
      [1, 1, 1],
    ];
    const { r } = householderLeastSquares(a, [[0], [0], [0], [0]]);
    const fromR = singularValues(r);
    const fromA = singularValues(a);
    fromR.forEach((s, i) => expect(s).toBeCloseTo(fromA[i]!, 13));
  });

  it('is more accurate than the normal equations on the 8 × 8 Hilbert matrix (κ ≈ 1.5e10)', () => {
    const a = hilbert(8);
    const x = Array.from({ length: 8 }, () => [1]);
    const b = multiply(a, x);
    const qr = householderLeastSquares(a, b);
    const qrError = Math.max(...qr.solution.map((row) => Math.abs(row[0]! - 1)));
    const { gram, right } = normalEquations(a, b);
    const normal = choleskySolve(gram, right);
    // κ(AᵀA) ≈ 2e20 > 1/ε: the normal equations have no correct digit, or break down.
    if (normal.ok) {
      const normalError = Math.max(...normal.solution.map((row) => Math.abs(row[0]! - 1)));
      expect(normalError).toBeGreaterThan(1000 * qrError);
    }
    expect(qrError).toBeLessThan(1e-4);
  });
});

describe('singularValues', () => {
  it('finds √45 and √5 for [[3, 0], [4, 5]]', () => {
    const [large, small] = singularValues([
      [3, 0],
      [4, 5],
    ]);
    expect(large!).toBeCloseTo(Math.sqrt(45), 14);
    expect(small!).toBeCloseTo(Math.sqrt(5), 14);
  });

  it('returns |diagonal| of a diagonal matrix, sorted', () => {
    expect(
      singularValues([
        [1, 0, 0],
        [0, -7, 0],
        [0, 0, 1e-9],
      ]),
    ).toEqual([7, 1, 1e-9]);
  });

  it('gives the known condition number of the 5 × 5 Hilbert matrix, 4.766e5', () => {
    expect(conditionNumber(hilbert(5)) / 476607.25).toBeCloseTo(1, 6);
  });

  it('gives Infinity for a singular matrix', () => {
    expect(
      conditionNumber([
        [1, 2],
        [2, 4],
      ]),
    ).toBe(Infinity);
  });
});
