/**
 * The 1-norm condition number κ₁(R) = ‖R‖₁ ‖R⁻¹‖₁ of an n × n upper triangular matrix in O(n²),
 * for a fit that needs κ only (is N numerically rank deficient?), not the singular values.
 *
 * ‖R‖₁ (the largest column sum of |rᵢⱼ|) is exact. ‖R⁻¹‖₁ is Hager's estimator as refined by
 * Higham (W. W. Hager, "Condition estimates", SIAM J. Sci. Stat. Comput. 5(2), 1984; N. J.
 * Higham, "FORTRAN codes for estimating the one-norm of a real or complex matrix", ACM TOMS
 * 14(4), 1988, Alg. 4.1 — LAPACK's xLACON): a gradient ascent of ‖R⁻¹x‖₁ over the unit 1-ball,
 * each step one solve with R and one with Rᵀ (back and forward substitution, n² flops each), at
 * most five steps, then Higham's extra test vector xᵢ = (−1)ⁱ(1 + i/(n − 1)) guarding against
 * the estimator's known bad cases. The result is a lower bound of ‖R⁻¹‖₁ (it is ‖R⁻¹x‖₁ for some
 * ‖x‖₁ = 1), in practice within a factor 3 of it and usually exact (Higham 1988, §4; Higham,
 * Accuracy and Stability of Numerical Algorithms, 2nd ed., §15.3).
 *
 * For the fit: κ₂(N) = κ₂(R) (R = QᵀN, Q orthogonal), and for any n × n matrix
 * κ₂/n ≤ κ₁ ≤ n·κ₂, so the estimate lies in [κ₂(N)/(3n), n·κ₂(N)] — tested against the SVD
 * (singular-values.ts) on random matrices. A zero on R's diagonal (exactly singular) gives
 * Infinity, as the SVD's κ does.
 */
import type { Matrix } from './dense-matrix';

/** Iterations of the ascent; LAPACK's ITMAX. Convergence is typically in 2–3. */
const MAXIMUM_STEPS = 5;

/** x ← R⁻¹x for upper triangular R (back substitution), in place. */
function solveUpper(r: Matrix, x: number[]): void {
  const n = x.length;
  for (let i = n - 1; i >= 0; i--) {
    const row = r[i]!;
    let sum = x[i]!;
    for (let k = i + 1; k < n; k++) sum -= row[k]! * x[k]!;
    x[i] = sum / row[i]!;
  }
}

/** x ← R⁻ᵀx for upper triangular R (forward substitution with Rᵀ), in place. */
function solveUpperTransposed(r: Matrix, x: number[]): void {
  const n = x.length;
  for (let i = 0; i < n; i++) {
    let sum = x[i]!;
    for (let k = 0; k < i; k++) sum -= r[k]![i]! * x[k]!;
    x[i] = sum / r[i]![i]!;
  }
}

const oneNorm = (x: readonly number[]): number =>
  x.reduce((sum, value) => sum + Math.abs(value), 0);

/** ‖R‖₁: the largest column sum of absolute values (exact, n²/2 additions). */
export function upperTriangularOneNorm(r: Matrix): number {
  const n = r.length;
  let largest = 0;
  for (let j = 0; j < n; j++) {
    let sum = 0;
    for (let i = 0; i <= j; i++) sum += Math.abs(r[i]![j]!);
    largest = Math.max(largest, sum);
  }
  return largest;
}

/**
 * Hager–Higham estimate of ‖R⁻¹‖₁ for upper triangular R with a non-zero diagonal (a lower
 * bound, see above). `r` is n × n; entries below the diagonal are not read.
 */
export function inverseOneNormEstimate(r: Matrix): number {
  const n = r.length;
  if (n === 0) return 0;
  let x = new Array<number>(n).fill(1 / n);
  let estimate = 0;
  let previousSigns: number[] | null = null;
  for (let step = 0; step < MAXIMUM_STEPS; step++) {
    const y = x.slice();
    solveUpper(r, y);
    const norm = oneNorm(y);
    if (step > 0 && norm <= estimate) break;
    estimate = norm;
    const signs = y.map((value) => (value >= 0 ? 1 : -1));
    // The same sign pattern again: the ascent has reached a vertex it already visited.
    if (previousSigns !== null && signs.every((s, i) => s === previousSigns![i])) break;
    previousSigns = signs;
    const z = signs.slice();
    solveUpperTransposed(r, z);
    let largest = 0;
    let at = 0;
    for (let i = 0; i < n; i++) {
      if (Math.abs(z[i]!) > largest) {
        largest = Math.abs(z[i]!);
        at = i;
      }
    }
    const zx = z.reduce((sum, value, i) => sum + value * x[i]!, 0);
    // No coordinate direction improves on x (a local maximum of the convex function).
    if (step > 0 && largest <= zx) break;
    x = new Array<number>(n).fill(0);
    x[at] = 1;
  }
  // Higham's alternative vector: catches matrices where the ascent stalls at a poor vertex.
  const alternative = Array.from(
    { length: n },
    (_, i) => (i % 2 === 0 ? 1 : -1) * (1 + (n === 1 ? 0 : i / (n - 1))),
  );
  solveUpper(r, alternative);
  return Math.max(estimate, (2 * oneNorm(alternative)) / (3 * n));
}

/**
 * κ₁(R) ≈ ‖R‖₁ · est‖R⁻¹‖₁ of an n × n upper triangular R, in O(n²); Infinity when a diagonal
 * entry is 0 or the estimate overflows, 1 for an empty matrix. Within [κ₁/3, κ₁] in practice,
 * and within [κ₂/(3n), n·κ₂] of the 2-norm condition number.
 */
export function upperTriangularConditionEstimate(r: Matrix): number {
  const n = r.length;
  if (n === 0) return 1;
  for (let i = 0; i < n; i++) if (r[i]![i] === 0) return Infinity;
  const estimate = upperTriangularOneNorm(r) * inverseOneNormEstimate(r);
  return Number.isFinite(estimate) ? estimate : Infinity;
}
