/**
 * The seed's matrix form of a cubic segment, P(u) = Uᵀ M B: U = [u³, u², u, 1]ᵀ, M the 4 × 4 basis
 * matrix of the family, B the four geometry entries (points or tangents) of the segment. The
 * product M B is the power form a u³ + b u² + c u + d of the same segment (rows a, b, c, d), the
 * starting point of the analytic arc length; Uᵀ M are the four blending functions.
 *
 * As data, so a lesson can display the matrix with its labels. Sources: Foley, van Dam, Feiner &
 * Hughes, "Computer Graphics: Principles and Practice", 2nd ed., §11.2 (Hermite eq. 11.19, Bézier
 * eq. 11.29, uniform B-spline eq. 11.34); the cardinal (Catmull-Rom with tension τ) matrix from
 * the tangents Tᵢ = τ(Pᵢ₊₁ − Pᵢ₋₁), which is three.js's tension convention (τ = ½ classic).
 */
import type { Vec3 } from '../vector';
import { catmullRomTangents, segmentNeighbourhood } from './catmull-rom';
import type { CubicSegment } from './piecewise-cubic';

export type CubicFamily = 'bezier' | 'hermite' | 'catmull-rom' | 'uniform-bspline';

export type MatrixRow = readonly [number, number, number, number];

export interface MatrixForm {
  readonly family: CubicFamily;
  readonly title: string;
  /** One or two sentences for the lesson: what B is and what the matrix does. */
  readonly description: string;
  /**
   * M = factor · entries. `entries` are the numbers to display (integers for every family but
   * Catmull-Rom with a non-integer τ), `factor` the common scalar in front (1/6 for the B-spline).
   */
  readonly factor: number;
  /** The factor as a lesson shows it: '' for 1, '1/6' for the B-spline. */
  readonly factorLabel: string;
  readonly entries: readonly [MatrixRow, MatrixRow, MatrixRow, MatrixRow];
  /** The rows multiply u³, u², u, 1. */
  readonly rowLabels: readonly [string, string, string, string];
  /** What each column of M multiplies: the entries of B. */
  readonly columnLabels: readonly [string, string, string, string];
  /** τ for Catmull-Rom, null for the other families. */
  readonly tension: number | null;
}

export type Geometry = readonly [Vec3, Vec3, Vec3, Vec3];

const POWERS = ['u³', 'u²', 'u', '1'] as const;

/** The matrix form of a cubic family; `tension` τ applies to Catmull-Rom only (default ½). */
export function matrixForm(family: CubicFamily, tension = 0.5): MatrixForm {
  switch (family) {
    case 'bezier':
      return {
        family,
        title: 'Cubic Bézier',
        description:
          'B holds the four control points; the curve starts at B₀, ends at B₃ and is pulled towards B₁ and B₂. The columns of M are the Bernstein polynomials (1 − u)³, 3u(1 − u)², 3u²(1 − u), u³.',
        factor: 1,
        factorLabel: '',
        entries: [
          [-1, 3, -3, 1],
          [3, -6, 3, 0],
          [-3, 3, 0, 0],
          [1, 0, 0, 0],
        ],
        rowLabels: POWERS,
        columnLabels: ['B₀', 'B₁', 'B₂', 'B₃'],
        tension: null,
      };
    case 'hermite':
      return {
        family,
        title: 'Cubic Hermite',
        description:
          'B holds the two end points and the tangents there (derivatives with respect to u); the curve runs from P₀ to P₁ leaving along T₀ and arriving along T₁.',
        factor: 1,
        factorLabel: '',
        entries: [
          [2, -2, 1, 1],
          [-3, 3, -2, -1],
          [0, 0, 1, 0],
          [1, 0, 0, 0],
        ],
        rowLabels: POWERS,
        columnLabels: ['P₀', 'P₁', 'T₀', 'T₁'],
        tension: null,
      };
    case 'catmull-rom': {
      if (!Number.isFinite(tension)) {
        throw new RangeError(`tension must be a finite number, got ${String(tension)}`);
      }
      const t = tension;
      return {
        family,
        title: `Catmull-Rom (tension τ = ${t})`,
        description:
          'B holds four consecutive points; the segment runs from Pᵢ to Pᵢ₊₁ with tangents τ(Pᵢ₊₁ − Pᵢ₋₁) and τ(Pᵢ₊₂ − Pᵢ), so it interpolates the points. τ = ½ is the classic Catmull-Rom spline.',
        factor: 1,
        factorLabel: '',
        entries: [
          [-t, 2 - t, t - 2, t],
          [2 * t, t - 3, 3 - 2 * t, -t],
          [-t, 0, t, 0],
          [0, 1, 0, 0],
        ],
        rowLabels: POWERS,
        columnLabels: ['Pᵢ₋₁', 'Pᵢ', 'Pᵢ₊₁', 'Pᵢ₊₂'],
        tension: t,
      };
    }
    case 'uniform-bspline':
      return {
        family,
        title: 'Uniform cubic B-spline',
        description:
          'B holds four consecutive control points; the segment only approaches them (it starts at (Bᵢ + 4Bᵢ₊₁ + Bᵢ₊₂)/6) but joins its neighbours with continuous first and second derivatives.',
        factor: 1 / 6,
        factorLabel: '1/6',
        entries: [
          [-1, 3, -3, 1],
          [3, -6, 3, 0],
          [-3, 0, 3, 0],
          [1, 4, 1, 0],
        ],
        rowLabels: POWERS,
        columnLabels: ['Bᵢ', 'Bᵢ₊₁', 'Bᵢ₊₂', 'Bᵢ₊₃'],
        tension: null,
      };
    default:
      throw new RangeError(`unknown cubic family '${String(family)}'`);
  }
}

/** The blending functions Uᵀ M at u: the weights of B₀ … B₃ in P(u). */
export function blendingWeights(form: MatrixForm, u: number): MatrixRow {
  const powers = [u * u * u, u * u, u, 1];
  const weight = (column: number): number =>
    form.factor *
    form.entries.reduce((sum, row, r) => sum + (powers[r] as number) * (row[column] as number), 0);
  return [weight(0), weight(1), weight(2), weight(3)];
}

/** M B: the power-form coefficients a, b, c, d (of u³, u², u, 1) of the segment. */
export function powerCoefficients(form: MatrixForm, geometry: Geometry): CubicSegment {
  const row = (r: number): Vec3 => {
    const m = form.entries[r] as MatrixRow;
    const combine = (axis: number): number =>
      form.factor *
      geometry.reduce((sum, b, column) => sum + (m[column] as number) * (b[axis] as number), 0);
    return [combine(0), combine(1), combine(2)];
  };
  return { a: row(0), b: row(1), c: row(2), d: row(3) };
}

/** P(u) = Uᵀ M B evaluated as written: Σ over columns of (Uᵀ M)ⱼ Bⱼ. */
export function evaluateMatrixForm(form: MatrixForm, geometry: Geometry, u: number): Vec3 {
  if (!Number.isFinite(u)) throw new RangeError(`u must be a finite number, got ${String(u)}`);
  const weights = blendingWeights(form, u);
  const sum = (axis: number): number =>
    geometry.reduce((total, b, j) => total + (weights[j] as number) * (b[axis] as number), 0);
  return [sum(0), sum(1), sum(2)];
}

export interface SegmentGeometryOptions {
  readonly closed?: boolean;
  /** Hermite: one tangent per point; when absent, Catmull-Rom tangents with `tension`. */
  readonly tangents?: readonly Vec3[];
  /** Hermite's derived tangents, default ½. (The Catmull-Rom B does not depend on τ; M does.) */
  readonly tension?: number;
}

/**
 * The geometry B of segment `segment` of a curve through or controlled by `points`, laid out as
 * the columns of `matrixForm(family)` expect, so that Uᵀ M B is that segment of the curve the
 * other modules build (the piecewise cubic Bézier of spline.ts, the piecewise Hermite, the
 * uniform Catmull-Rom with three.js's end extrapolation, the uniform cubic B-spline, closed ones
 * wrapped). Segment counts: Bézier ⌊(n − 1)/3⌋ (closed: ⌊n/3⌋), Hermite and Catmull-Rom n − 1
 * (closed: n), B-spline n − 3 (closed: n). Null when the segment does not exist (an index out of
 * range or too few points: a cubic segment needs the points it is made of).
 */
export function segmentGeometry(
  family: CubicFamily,
  points: readonly Vec3[],
  segment: number,
  options: SegmentGeometryOptions = {},
): Geometry | null {
  const closed = options.closed ?? false;
  const n = points.length;
  const at = (i: number): Vec3 => points[((i % n) + n) % n] as Vec3;
  if (!Number.isInteger(segment) || segment < 0 || n < 2) return null;
  switch (family) {
    case 'bezier': {
      const controlPoints = closed ? [...points, points[0] as Vec3] : points;
      const start = 3 * segment;
      if (start + 3 >= controlPoints.length) return null;
      return controlPoints.slice(start, start + 4) as unknown as Geometry;
    }
    case 'hermite': {
      if (segment >= (closed ? n : n - 1)) return null;
      const tangents =
        options.tangents !== undefined && options.tangents.length === n
          ? options.tangents
          : catmullRomTangents(points, closed, options.tension ?? 0.5);
      const next = (segment + 1) % n;
      return [at(segment), at(next), tangents[segment] as Vec3, tangents[next] as Vec3];
    }
    case 'catmull-rom':
      if (segment >= (closed ? n : n - 1)) return null;
      return segmentNeighbourhood(points, closed, segment);
    case 'uniform-bspline':
      if (closed ? n < 4 || segment >= n : segment >= n - 3) return null;
      return [at(segment), at(segment + 1), at(segment + 2), at(segment + 3)];
    default:
      return null;
  }
}
