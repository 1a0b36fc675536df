/**
 * Banded Cholesky factorization A = LLᵀ of a symmetric positive definite matrix whose entries
 * vanish beyond a half-bandwidth b (Golub & Van Loan, Matrix Computations, 4th ed., Alg. 4.3.5),
 * stored by rows of the lower band: band[i·w + k] = A[i][i − (w − 1) + k], k = 0 … w − 1 (the
 * diagonal at k = w − 1), w = b + 1; the factor L overwrites it in the same layout. Fill-in
 * stays inside the band, so the cost is O(n w²) to factor and O(n w) per right side to solve.
 * Backward stable like dense Cholesky (no pivoting needed for a positive definite A): the
 * solution carries a relative error ≈ κ(A)·ε. Shared by the B-spline approximation of
 * core/smoothing (the normal equations NᵀN, w = k) and the heat method of core/surface (the grid
 * Laplacian, w = nx + 2).
 * @internal Unchecked: callers validate.
 */

/**
 * Factors in place; false on a pivot d = A[i][i] − Σ L[i][p]² with !(d > pivotFloor) (A not
 * positive definite, or singular to the caller's tolerance; the default 0 refuses only d ≤ 0).
 */
export function bandCholeskyFactor(
  band: Float64Array,
  n: number,
  w: number,
  pivotFloor = 0,
): boolean {
  const last = w - 1;
  for (let i = 0; i < n; i++) {
    const rowI = i * w;
    const firstColumn = Math.max(0, i - last);
    // L[i][p] for p = firstColumn … i, left to right: each is a dot product of two contiguous
    // stretches of rows i and p (Crout order), which keeps the loops cache-friendly.
    for (let p = firstColumn; p <= i; p++) {
      const rowP = p * w;
      const q0 = Math.max(firstColumn, p - last);
      let sum = band[rowI + p - i + last]!;
      let ki = rowI + q0 - i + last;
      let kp = rowP + q0 - p + last;
      for (let q = q0; q < p; q++) sum -= band[ki++]! * band[kp++]!;
      if (p < i) band[rowI + p - i + last] = sum / band[rowP + last]!;
      else {
        if (!(sum > pivotFloor)) return false;
        band[rowI + last] = Math.sqrt(sum);
      }
    }
  }
  return true;
}

/**
 * Solves LLᵀx = b with a factored band; b is overwritten with x and returned. The back
 * substitution goes by columns of L (each x[i], once known, is subtracted from the rows above),
 * which reads the band row by row.
 */
export function bandCholeskySolve(
  band: Float64Array,
  n: number,
  w: number,
  b: Float64Array,
): Float64Array {
  const last = w - 1;
  for (let i = 0; i < n; i++) {
    let sum = b[i]!;
    const row = i * w;
    for (let p = Math.max(0, i - last); p < i; p++) sum -= band[row + p - i + last]! * b[p]!;
    b[i] = sum / band[row + last]!;
  }
  for (let i = n - 1; i >= 0; i--) {
    const value = b[i]! / band[i * w + last]!;
    b[i] = value;
    // Lᵀ column i is row i of L: subtract its contribution from the rows above.
    const row = i * w;
    for (let p = Math.max(0, i - last); p < i; p++) b[p]! -= band[row + p - i + last]! * value;
  }
  return b;
}

/**
 * Solves LLᵀX = B for `columns` right sides stored interleaved (B[i][c] at b[i·columns + c]),
 * overwritten with X and returned. The back substitution goes by rows of Lᵀ (x[i] = (y[i] −
 * Σⱼ₌ᵢ₊₁ L[j][i]·x[j])/L[i][i], j ascending): a different summation order from
 * `bandCholeskySolve`, kept because the B-spline approximation's results were computed so.
 */
export function bandCholeskySolveColumns(
  band: Float64Array,
  n: number,
  w: number,
  b: Float64Array,
  columns: number,
): Float64Array {
  const last = w - 1;
  for (let c = 0; c < columns; c++) {
    for (let i = 0; i < n; i++) {
      let sum = b[i * columns + c]!;
      const row = i * w;
      for (let p = Math.max(0, i - last); p < i; p++)
        sum -= band[row + p - i + last]! * b[p * columns + c]!;
      b[i * columns + c] = sum / band[row + last]!;
    }
    for (let i = n - 1; i >= 0; i--) {
      let sum = b[i * columns + c]!;
      for (let j = i + 1; j < Math.min(n, i + w); j++)
        sum -= band[j * w + i - j + last]! * b[j * columns + c]!;
      b[i * columns + c] = sum / band[i * w + last]!;
    }
  }
  return b;
}
