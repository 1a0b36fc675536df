/**
 * Least squares min ‖A X − B‖ by Householder QR (Golub & Van Loan, Matrix Computations, 4th ed.,
 * Alg. 5.2.1 and §5.3.3): reflections Hₙ…H₁ A = [R; 0] applied to B as well, then R X = (QᵀB)₁:ₙ
 * by back substitution. Backward stable: the coefficients carry a relative error ≈ κ(A)·ε (plus
 * κ(A)²·ε·‖residual‖/‖A‖‖X‖ when the fit does not pass through the data, ibid. Thm 5.3.1), the
 * accuracy the normal equations lose. A = m × n with m ≥ n; cost 2mn² − 2n³/3 + 4mnc.
 *
 * Returns R too (for the condition number). A zero column of the reduced matrix gets no
 * reflection (Hⱼ = I), leaving Rⱼⱼ = 0; back substitution then yields ±Infinity/NaN, so callers
 * check the condition number of R before trusting X.
 */
import type { Matrix } from './dense-matrix';

export interface QrSolve {
  readonly solution: number[][];
  /** The n × n upper triangular factor. */
  readonly r: number[][];
}

/**
 * `onColumn(j + 1, n)` is called after each of the n reflections (the QR's cost is spread evenly
 * enough over them for a progress bar: column j costs ∝ (m − j)(n − j)).
 */
export function householderLeastSquares(
  a: Matrix,
  b: Matrix,
  onColumn?: (done: number, total: number) => void,
): QrSolve {
  const m = a.length;
  const n = a[0]?.length ?? 0;
  const c = b[0]?.length ?? 0;
  const work = a.map((row) => row.slice());
  const right = b.map((row) => row.slice());
  const v = new Array<number>(m).fill(0);
  for (let j = 0; j < n; j++) {
    // Scaled norm of the column below the diagonal, immune to overflow and underflow.
    let scale = 0;
    for (let i = j; i < m; i++) scale = Math.max(scale, Math.abs(work[i]![j]!));
    if (scale === 0) continue;
    let norm = 0;
    for (let i = j; i < m; i++) norm += (work[i]![j]! / scale) ** 2;
    norm = scale * Math.sqrt(norm);
    // α = −sign(x₀)‖x‖ avoids cancellation in v₀ = x₀ − α.
    const alpha = work[j]![j]! > 0 ? -norm : norm;
    for (let i = j; i < m; i++) v[i] = work[i]![j]!;
    v[j] = v[j]! - alpha;
    let vv = 0;
    for (let i = j; i < m; i++) vv += v[i]! * v[i]!;
    if (vv === 0) continue;
    const reflect = (target: number[][], columns: number, from: number) => {
      for (let col = from; col < columns; col++) {
        let dotProduct = 0;
        for (let i = j; i < m; i++) dotProduct += v[i]! * target[i]![col]!;
        const factor = (2 * dotProduct) / vv;
        if (factor === 0) continue;
        for (let i = j; i < m; i++) target[i]![col]! -= factor * v[i]!;
      }
    };
    reflect(work, n, j + 1);
    reflect(right, c, 0);
    work[j]![j] = alpha;
    for (let i = j + 1; i < m; i++) work[i]![j] = 0;
    onColumn?.(j + 1, n);
  }
  const r = work.slice(0, n).map((row) => row.slice());
  const solution = right.slice(0, n).map((row) => row.slice());
  for (let i = n - 1; i >= 0; i--) {
    for (let k = i + 1; k < n; k++) {
      for (let col = 0; col < c; col++) solution[i]![col]! -= r[i]![k]! * solution[k]![col]!;
    }
    for (let col = 0; col < c; col++) solution[i]![col]! /= r[i]![i]!;
  }
  return { solution, r };
}
