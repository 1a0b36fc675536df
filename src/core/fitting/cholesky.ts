/**
 * Cholesky factorization A = L Lᵀ of a symmetric positive definite matrix and the solve of
 * A X = B by forward and back substitution: the lecture's route through the normal equations
 * (NᵀN) B = NᵀP (Golub & Van Loan, Matrix Computations, 4th ed., Alg. 4.2.1).
 *
 * Backward stable for A itself, but A = NᵀN squares the condition number of N, so the fitted
 * coefficients carry a relative error ≈ κ(N)²·ε instead of QR's ≈ κ(N)·ε (ibid. §5.3.7).
 * A pivot ≤ CHOLESKY_PIVOT_RELATIVE · max diag(A) is a breakdown: `null` is returned with the
 * column where it happened. Cost n³/3 + n²c.
 */
import { CHOLESKY_PIVOT_RELATIVE } from '../tolerance';
import type { Matrix } from './dense-matrix';

export type CholeskySolve =
  | { readonly ok: true; readonly solution: number[][] }
  | { readonly ok: false; readonly column: number };

export function choleskySolve(a: Matrix, b: Matrix): CholeskySolve {
  const n = a.length;
  const c = b[0]?.length ?? 0;
  let largestDiagonal = 0;
  for (let i = 0; i < n; i++) largestDiagonal = Math.max(largestDiagonal, a[i]![i]!);
  const threshold = CHOLESKY_PIVOT_RELATIVE * largestDiagonal;
  const lower = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  for (let j = 0; j < n; j++) {
    let pivot = a[j]![j]!;
    for (let k = 0; k < j; k++) pivot -= lower[j]![k]! * lower[j]![k]!;
    if (!(pivot > threshold)) return { ok: false, column: j };
    const diagonal = Math.sqrt(pivot);
    lower[j]![j] = diagonal;
    for (let i = j + 1; i < n; i++) {
      let sum = a[i]![j]!;
      for (let k = 0; k < j; k++) sum -= lower[i]![k]! * lower[j]![k]!;
      lower[i]![j] = sum / diagonal;
    }
  }
  // L Y = B, then Lᵀ X = Y.
  const y = b.map((row) => row.slice());
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < i; k++) {
      for (let col = 0; col < c; col++) y[i]![col]! -= lower[i]![k]! * y[k]![col]!;
    }
    for (let col = 0; col < c; col++) y[i]![col]! /= lower[i]![i]!;
  }
  for (let i = n - 1; i >= 0; i--) {
    for (let k = i + 1; k < n; k++) {
      for (let col = 0; col < c; col++) y[i]![col]! -= lower[k]![i]! * y[k]![col]!;
    }
    for (let col = 0; col < c; col++) y[i]![col]! /= lower[i]![i]!;
  }
  return { ok: true, solution: y };
}
