/**
 * The banded Cholesky solver of the heat method, shared from core/fitting/band-cholesky.ts (the
 * layout and the algorithm are described there); for the grid meshes here (w = nx + 2) the
 * factorization costs n·nx² operations — 2.9e8 for 129 × 129.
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
export { bandCholeskyFactor, bandCholeskySolve } from '../fitting/band-cholesky';
