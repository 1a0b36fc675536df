/**
 * Banded Cholesky factorization A = LLᵀ of a symmetric positive definite matrix whose entries
 * vanish beyond a half-bandwidth b (Golub & Van Loan, Matrix Computations, 4th ed., Alg. 4.3.5),
 * stored by rows of the lower band: band[i·w + k] = A[i][i − (w − 1) + k], k = 0 … w − 1 (the
 * diagonal at k = w − 1), w = b + 1; the factor L overwrites it in the same layout. Fill-in
 * stays inside the band, so the cost is O(n w²) to factor and O(n w) to solve; for the grid
 * meshes here (w = nx + 2) that is n·nx² operations — 2.9e8 for 129 × 129.
 *
 * Why not conjugate gradients for the heat method: the heat step's solution u decays like
 * e^(−d/√t) with the distance d from the source, to 1e-20 and below a few dozen edges away, and
 * an iterative solver stopped at a residual relative to ‖δ‖ = 1 leaves those values (and so the
 * direction of ∇u there) to round-off. The matrices here are M-matrices (positive diagonal,
 * non-positive off-diagonals wherever the cotangent weights are ≥ 0), whose Cholesky factors and
 * triangular solves with a non-negative right side involve no cancellation, so tiny components
 * keep their relative accuracy.
 * @internal
 */

/** Factors in place; false on a non-positive pivot (A not positive definite). */
export function bandCholeskyFactor(band: Float64Array, n: number, w: number): boolean {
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
        if (!(sum > 0)) return false;
        band[rowI + last] = Math.sqrt(sum);
      }
    }
  }
  return true;
}

/** Solves LLᵀx = b with a factored band; b is overwritten with x and returned. */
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
