/**
 * The lecture's "curve fitting to position–time pairs": given samples (Pⱼ, tⱼ), find the control
 * points Bᵢ of P(t) = Σᵢ Bᵢ Nᵢ,ₖ(t) (order k, n control points, 2 ≤ k ≤ n ≤ m samples) that
 * minimize Σⱼ |P(tⱼ) − Pⱼ|², i.e. solve P = N B in the least-squares sense, with Nⱼᵢ = Nᵢ,ₖ(uⱼ).
 *
 * Parametrization by time: uⱼ = (tⱼ − t_min)/(t_max − t_min) maps the sample times onto the knot
 * domain [0, 1] of `clampedKnots` / `uniformKnots` (bspline-basis.ts), so the fitted curve, built
 * with `createBSpline(controlPoints, k, { clamped })`, passes P(u) at u = that same map of t.
 *
 * Two solvers, for the lecture's point and for a fair comparison on the same N:
 * - 'normal-equations': the lecture's pseudoinverse route (NᵀN) B = NᵀP, by Cholesky. Relative
 *   coefficient error ≈ κ(N)²·ε; breaks down when κ(N) ≳ 1/√ε ≈ 7e7.
 * - 'qr': Householder QR of N (Golub & Van Loan Alg. 5.2.1), error ≈ κ(N)·ε (backward stable).
 * κ(N) is estimated from QR's R in O(n²) by the Hager–Higham 1-norm estimator
 * (condition-estimate.ts), for both: κ₁(R) within [κ₂(N)/(3n), n·κ₂(N)]. The full SVD (O(n³)
 * per sweep) took 65 s for 2,000 samples × 1,000 control points; the estimate is 2 triangular
 * solves per step.
 *
 * Failures are typed results, checked in this order:
 * 1. 'invalid-order': k must be an integer with 2 ≤ k ≤ n.
 * 2. 'too-few-samples': m < n samples cannot determine n control points.
 * 3. 'too-few-distinct-times': samples sharing a time count once for the rank (fewer than n
 *    distinct times, including all times equal, which leaves no time range to map).
 * 4. 'schoenberg-whitney': some control point has no sample of its own in its support; the
 *    result names it and its support in time units (the knot spans lacking samples).
 * 5. 'numerically-singular': κ(N) > LEAST_SQUARES_MAX_CONDITION, or (normal equations) the
 *    Cholesky factorization of NᵀN broke down.
 *
 * Duplicate times are allowed: samples at one time with different positions are averaged by the
 * least squares (each counts with weight 1); the groups are listed in `duplicateTimes` so the UI
 * can point at them. NaN or ±Infinity in a sample raises RangeError.
 */
import { clampedKnots, basisRow, uniformKnots, type KnotVector } from '../curves/bspline-basis';
import { createBSpline, type BSplineCurve } from '../curves/bspline';
import { requireFinite, requireFiniteVec3 } from '../errors';
import { LEAST_SQUARES_MAX_CONDITION } from '../tolerance';
import type { Vec3 } from '../vector';
import { choleskySolve } from './cholesky';
import { upperTriangularConditionEstimate } from './condition-estimate';
import { multiply, normalEquations } from './dense-matrix';
import { householderLeastSquares } from './householder-qr';
import { checkSchoenbergWhitney } from './schoenberg-whitney';

/** One position–time pair (the shape of the scene's fit samples). */
export interface TimedSample {
  readonly t: number;
  readonly p: Vec3;
}

export type FitSolver = 'normal-equations' | 'qr';

export interface BSplineFitOptions {
  /** Order k (degree k − 1), 2 ≤ k ≤ controlPoints. */
  readonly order: number;
  /** Number n of control points. */
  readonly controlPoints: number;
  readonly solver: FitSolver;
  /** Clamped knots (the curve starts at B₀ and ends at Bₙ₋₁); true by default. */
  readonly clamped?: boolean;
  /**
   * Called with the fraction done (0 < f ≤ 1) as the QR proceeds, column by column, for a
   * progress bar when the fit runs in a worker (src/sim/work). Not called for a fit refused
   * before the factorization.
   */
  readonly onProgress?: (fraction: number) => void;
}

export interface BSplineFitSuccess {
  readonly ok: true;
  readonly solver: FitSolver;
  readonly order: number;
  readonly clamped: boolean;
  readonly knots: KnotVector;
  readonly controlPoints: readonly Vec3[];
  /** [t_min, t_max], mapped onto the knot domain [0, 1]. */
  readonly timeRange: readonly [number, number];
  /** uⱼ of each sample, in input order. */
  readonly parameters: readonly number[];
  /** Pⱼ − P(tⱼ) per sample, in input order. */
  readonly residuals: readonly Vec3[];
  readonly residualLengths: readonly number[];
  /** Σⱼ |Pⱼ − P(tⱼ)|², the quantity minimized. */
  readonly sumOfSquares: number;
  /** √(sumOfSquares / m). */
  readonly rmsResidual: number;
  readonly maxResidual: number;
  /**
   * κ(N): the Hager–Higham estimate of κ₁(R), R from N = QR, within [κ₂(N)/(3n), n·κ₂(N)] of
   * σ_max/σ_min (condition-estimate.ts); the normal equations see about its square.
   */
  readonly conditionNumber: number;
  /** Groups (≥ 2 indices each) of samples that share a time. */
  readonly duplicateTimes: readonly (readonly number[])[];
}

export type BSplineFitFailure =
  | { readonly ok: false; readonly reason: 'invalid-order'; readonly message: string }
  | {
      readonly ok: false;
      readonly reason: 'too-few-samples';
      readonly required: number;
      readonly given: number;
      readonly message: string;
    }
  | {
      readonly ok: false;
      readonly reason: 'too-few-distinct-times';
      readonly required: number;
      readonly distinct: number;
      readonly message: string;
    }
  | {
      readonly ok: false;
      readonly reason: 'schoenberg-whitney';
      /** The first control point left without a sample of its own. */
      readonly controlPoint: number;
      /** Its support [τᵢ, τᵢ₊ₖ] converted to sample time. */
      readonly span: readonly [number, number];
      /** Distinct sample times inside that span. */
      readonly samplesInSpan: number;
      readonly message: string;
    }
  | {
      readonly ok: false;
      readonly reason: 'numerically-singular';
      readonly conditionNumber: number;
      readonly message: string;
    };

export type BSplineFit = BSplineFitSuccess | BSplineFitFailure;

/** The knot vector a fit uses (clamped or uniform, domain [0, 1]). */
export const fitKnots = (order: number, controlPoints: number, clamped: boolean): KnotVector =>
  clamped ? clampedKnots(order, controlPoints) : uniformKnots(order, controlPoints);

/** The lecture's matrix N: row j is [N₀,ₖ(uⱼ) … Nₙ₋₁,ₖ(uⱼ)]. */
export const designMatrix = (
  knots: KnotVector,
  order: number,
  parameters: readonly number[],
): number[][] => parameters.map((u) => basisRow(knots, order, u));

export function fitBSpline(
  samples: readonly TimedSample[],
  options: BSplineFitOptions,
): BSplineFit {
  samples.forEach((sample, j) => {
    requireFinite(sample.t, `samples[${j}].t`);
    requireFiniteVec3(sample.p, `samples[${j}].p`);
  });
  const { order, controlPoints: n, solver } = options;
  const clamped = options.clamped ?? true;
  const m = samples.length;
  if (!Number.isInteger(n) || n < 2 || !Number.isInteger(order) || order < 2 || order > n) {
    return {
      ok: false,
      reason: 'invalid-order',
      message: `order k and control points n must be integers with 2 ≤ k ≤ n, got k = ${order}, n = ${n}`,
    };
  }
  if (m < n) {
    return {
      ok: false,
      reason: 'too-few-samples',
      required: n,
      given: m,
      message: `${n} control points need at least ${n} samples, got ${m}`,
    };
  }
  const times = samples.map((s) => s.t);
  const distinctTimes = [...new Set(times)].sort((a, b) => a - b);
  if (distinctTimes.length < n) {
    return {
      ok: false,
      reason: 'too-few-distinct-times',
      required: n,
      distinct: distinctTimes.length,
      message: `${n} control points need ${n} different sample times, got ${distinctTimes.length}`,
    };
  }
  const start = distinctTimes[0]!;
  const end = distinctTimes[distinctTimes.length - 1]!;
  const duration = end - start;
  const toParameter = (t: number) => Math.min(1, Math.max(0, (t - start) / duration));
  const toTime = (u: number) => start + u * duration;
  const knots = fitKnots(order, n, clamped);

  const check = checkSchoenbergWhitney(knots, order, distinctTimes.map(toParameter));
  if (!check.ok) {
    const span = [toTime(check.support[0]), toTime(check.support[1])] as const;
    const samplesInSpan = distinctTimes.filter((t) => t >= span[0] && t <= span[1]).length;
    return {
      ok: false,
      reason: 'schoenberg-whitney',
      controlPoint: check.controlPoint,
      span,
      samplesInSpan,
      message:
        `control point ${check.controlPoint} acts only on times ${formatTime(span[0])}–${formatTime(span[1])}, ` +
        `where there are too few samples (${samplesInSpan}): add samples there or use fewer control points`,
    };
  }

  const parameters = times.map(toParameter);
  const matrix = designMatrix(knots, order, parameters);
  const positions = samples.map((s) => [s.p[0], s.p[1], s.p[2]]);
  const onProgress = options.onProgress;
  // Column j of the QR costs ∝ (n − j)²: report the share of the total done so far.
  const qr = householderLeastSquares(
    matrix,
    positions,
    onProgress && ((done, total) => onProgress(1 - ((total - done) / total) ** 2)),
  );
  const conditionNumber = upperTriangularConditionEstimate(qr.r);
  if (!(conditionNumber <= LEAST_SQUARES_MAX_CONDITION)) {
    return singular(
      conditionNumber,
      'the samples do not determine the control points (N is numerically rank deficient)',
    );
  }
  let coefficients = qr.solution;
  if (solver === 'normal-equations') {
    const { gram, right } = normalEquations(matrix, positions);
    const cholesky = choleskySolve(gram, right);
    if (!cholesky.ok) {
      return singular(
        conditionNumber,
        `the normal equations NᵀN (condition ≈ ${conditionNumber.toExponential(1)}²) broke down at column ${cholesky.column}: use the QR solver`,
      );
    }
    coefficients = cholesky.solution;
  }
  const controlPoints = coefficients.map((row) => [row[0]!, row[1]!, row[2]!] as const);
  const fitted = multiply(matrix, coefficients);
  const residuals = samples.map(
    (s, j) => [s.p[0] - fitted[j]![0]!, s.p[1] - fitted[j]![1]!, s.p[2] - fitted[j]![2]!] as const,
  );
  const residualLengths = residuals.map((r) => Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]));
  const sumOfSquares = residualLengths.reduce((sum, r) => sum + r * r, 0);
  return {
    ok: true,
    solver,
    order,
    clamped,
    knots,
    controlPoints,
    timeRange: [start, end],
    parameters,
    residuals,
    residualLengths,
    sumOfSquares,
    rmsResidual: Math.sqrt(sumOfSquares / m),
    maxResidual: Math.max(...residualLengths),
    conditionNumber,
    duplicateTimes: duplicateGroups(times),
  };
}

/** The knot parameter u ∈ [0, 1] of a time t for a successful fit (clamped outside the range). */
export function fitParameterAt(fit: BSplineFitSuccess, t: number): number {
  const [start, end] = fit.timeRange;
  return Math.min(1, Math.max(0, (t - start) / (end - start)));
}

/** The fitted curve as a B-spline on u ∈ [0, 1] (u = fitParameterAt(fit, t)). */
export const fittedCurve = (fit: BSplineFitSuccess): BSplineCurve =>
  createBSpline(fit.controlPoints, fit.order, { clamped: fit.clamped });

/** P(t) of a successful fit. */
export const fittedPosition = (fit: BSplineFitSuccess, t: number): Vec3 => {
  const row = basisRow(fit.knots, fit.order, fitParameterAt(fit, requireFinite(t, 't')));
  let x = 0;
  let y = 0;
  let z = 0;
  row.forEach((w, i) => {
    if (w === 0) return;
    const b = fit.controlPoints[i]!;
    x += w * b[0];
    y += w * b[1];
    z += w * b[2];
  });
  return [x, y, z];
};

const singular = (conditionNumber: number, message: string): BSplineFitFailure => ({
  ok: false,
  reason: 'numerically-singular',
  conditionNumber,
  message,
});

const formatTime = (t: number) => String(Number(t.toPrecision(4)));

function duplicateGroups(times: readonly number[]): number[][] {
  const byTime = new Map<number, number[]>();
  times.forEach((t, j) => {
    const group = byTime.get(t);
    if (group === undefined) byTime.set(t, [j]);
    else group.push(j);
  });
  return [...byTime.values()].filter((group) => group.length > 1);
}
