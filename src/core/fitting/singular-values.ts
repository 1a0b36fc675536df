/**
 * Singular values of a small square matrix by one-sided Jacobi rotations (Hestenes 1958; Demmel &
 * Veselić, "Jacobi's method is more accurate than QR", SIAM J. Matrix Anal. Appl. 13(4), 1992):
 * rotate pairs of columns until all are mutually orthogonal; the singular values are then the
 * column norms. Each value has high relative accuracy (≈ n·ε·κ of a column scaling, far better
 * than ε·σ_max for the small ones), which is what a condition number estimate needs. Sweeps until
 * every pair satisfies |cᵢᵀcⱼ| ≤ ε‖cᵢ‖‖cⱼ‖ (quadratic convergence, typically 5–10 sweeps; at most
 * 60). Cost O(n³) per sweep; meant for the n ≤ ~60 columns of a fit, applied to QR's R.
 */

export function singularValues(matrix: readonly (readonly number[])[]): number[] {
  const n = matrix[0]?.length ?? 0;
  const rows = matrix.length;
  // Columns as arrays, so rotations touch contiguous memory.
  const columns = Array.from({ length: n }, (_, j) => matrix.map((row) => row[j]!));
  for (let sweep = 0; sweep < 60; sweep++) {
    let rotated = false;
    for (let p = 0; p < n - 1; p++) {
      for (let q = p + 1; q < n; q++) {
        const cp = columns[p]!;
        const cq = columns[q]!;
        let alpha = 0;
        let beta = 0;
        let gamma = 0;
        for (let i = 0; i < rows; i++) {
          alpha += cp[i]! * cp[i]!;
          beta += cq[i]! * cq[i]!;
          gamma += cp[i]! * cq[i]!;
        }
        if (gamma === 0 || Math.abs(gamma) <= Number.EPSILON * Math.sqrt(alpha * beta)) continue;
        rotated = true;
        const zeta = (beta - alpha) / (2 * gamma);
        const t = Math.sign(zeta || 1) / (Math.abs(zeta) + Math.sqrt(1 + zeta * zeta));
        const cosine = 1 / Math.sqrt(1 + t * t);
        const sine = cosine * t;
        for (let i = 0; i < rows; i++) {
          const x = cp[i]!;
          const y = cq[i]!;
          cp[i] = cosine * x - sine * y;
          cq[i] = sine * x + cosine * y;
        }
      }
    }
    if (!rotated) break;
  }
  return columns
    .map((column) => Math.sqrt(column.reduce((sum, value) => sum + value * value, 0)))
    .sort((a, b) => b - a);
}

/** κ₂ = σ_max/σ_min (Infinity for a singular matrix, 1 for an empty one). */
export function conditionNumber(matrix: readonly (readonly number[])[]): number {
  const values = singularValues(matrix);
  if (values.length === 0) return 1;
  const smallest = values[values.length - 1]!;
  return smallest > 0 ? values[0]! / smallest : Infinity;
}
