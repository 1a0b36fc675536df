/**
 * Catmull-Rom splines: piecewise cubics through the points P₀ … Pₙ₋₁ whose tangent at Pᵢ is
 * taken from its neighbours, in three parametrizations (Yuksel, Schaefer & Keyser, "On the
 * parameterization of Catmull-Rom curves", 2009, http://www.cemyuksel.com/research/catmullrom_param/):
 *
 * - uniform, with tension τ (three.js 'catmullrom'): Tᵢ = τ(Pᵢ₊₁ − Pᵢ₋₁); τ = ½ is the classic
 *   Catmull-Rom, τ = 0 gives zero tangents (a curve that stops at every point);
 * - centripetal (knot spacing |Pᵢ₊₁ − Pᵢ|^½) and chordal (|Pᵢ₊₁ − Pᵢ|): the non-uniform
 *   Barry–Goldman tangents
 *     Tᵢ = (Pᵢ − Pᵢ₋₁)/Δ₀ − (Pᵢ₊₁ − Pᵢ₋₁)/(Δ₀ + Δ₁) + (Pᵢ₊₁ − Pᵢ)/Δ₁, rescaled by Δ₁ to the
 *   segment's own parameter. Centripetal never forms a cusp or self-intersection within a
 *   segment. Tension does not apply to them (as in three.js).
 *
 * Reproduced from three.js `CatmullRomCurve3.getPoint` (r187) so that the same points, closed
 * flag, type and tension give the same curve (tested to 1e-12): segment i covers u ∈ [i/m,
 * (i+1)/m]; an open curve extrapolates the missing outer neighbours as P₋₁ = 2P₀ − P₁ and
 * Pₙ = 2Pₙ₋₁ − Pₙ₋₂; a closed one wraps around; a knot spacing below
 * CATMULL_ROM_REPEATED_POINT is replaced (Δ₁ by 1, Δ₀ and Δ₂ by Δ₁) so repeated points do not
 * divide by zero. Unlike three.js, the derivatives are exact (three differentiates numerically).
 */
import { requireFinite, requireFinitePoints } from '../errors';
import { CATMULL_ROM_REPEATED_POINT } from '../tolerance';
import type { Vec3 } from '../vector';
import {
  createPiecewiseCubic,
  hermiteSegmentCoefficients,
  type CubicSegment,
  type PiecewiseCubicCurve,
} from './piecewise-cubic';

export type CatmullRomParametrization = 'uniform' | 'centripetal' | 'chordal';

export interface CatmullRomOptions {
  readonly closed?: boolean;
  /** Default 'centripetal', three.js's default. */
  readonly parametrization?: CatmullRomParametrization;
  /** Uniform parametrization only; three.js convention, default ½ (the classic curve). */
  readonly tension?: number;
}

export interface CatmullRomCurve extends PiecewiseCubicCurve {
  readonly points: readonly Vec3[];
  readonly closed: boolean;
  readonly parametrization: CatmullRomParametrization;
  readonly tension: number;
}

/** The exponent of the knot spacing |Pᵢ₊₁ − Pᵢ|^α: α = 0 uniform, ½ centripetal, 1 chordal. */
export const parametrizationExponent = (parametrization: CatmullRomParametrization): number =>
  parametrization === 'uniform' ? 0 : parametrization === 'centripetal' ? 0.5 : 1;

const difference = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const reflect = (center: Vec3, other: Vec3): Vec3 => [
  2 * center[0] - other[0],
  2 * center[1] - other[1],
  2 * center[2] - other[2],
];

/**
 * The four points [Pᵢ₋₁, Pᵢ, Pᵢ₊₁, Pᵢ₊₂] that shape segment i (from Pᵢ to Pᵢ₊₁), with three.js's
 * end handling: an open curve extrapolates the missing neighbour as (P₀ − P₁) + P₀ and
 * (Pₙ₋₁ − Pₙ₋₂) + Pₙ₋₁, a closed one wraps around. Needs at least two points and
 * 0 ≤ i < number of segments (the caller checks).
 */
export function segmentNeighbourhood(
  points: readonly Vec3[],
  closed: boolean,
  i: number,
): readonly [Vec3, Vec3, Vec3, Vec3] {
  const n = points.length;
  const at = (j: number): Vec3 => points[((j % n) + n) % n] as Vec3;
  const p1 = at(i);
  const p2 = at(i + 1);
  const p0 = closed || i > 0 ? at(i - 1) : extrapolate(p1, at(1));
  const p3 = closed || i + 2 < n ? at(i + 2) : extrapolate(p2, at(n - 2));
  return [p0, p1, p2, p3];
}

/** three.js's form of the reflection, (a − b) + a, kept literally for bitwise agreement. */
function extrapolate(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0] + a[0], a[1] - b[1] + a[1], a[2] - b[2] + a[2]];
}

/** Knot spacing |b − a|^α computed as three.js does: Math.pow(|b − a|², α/2). */
function spacing(a: Vec3, b: Vec3, halfExponent: number): number {
  const dx = a[0] - b[0];
  const dy = a[1] - b[1];
  const dz = a[2] - b[2];
  return Math.pow(dx * dx + dy * dy + dz * dz, halfExponent);
}

function nonUniformSegment(
  [p0, p1, p2, p3]: readonly [Vec3, Vec3, Vec3, Vec3],
  halfExponent: number,
): CubicSegment {
  let dt0 = spacing(p0, p1, halfExponent);
  let dt1 = spacing(p1, p2, halfExponent);
  let dt2 = spacing(p2, p3, halfExponent);
  if (dt1 < CATMULL_ROM_REPEATED_POINT) dt1 = 1;
  if (dt0 < CATMULL_ROM_REPEATED_POINT) dt0 = dt1;
  if (dt2 < CATMULL_ROM_REPEATED_POINT) dt2 = dt1;
  const tangent = (x0: number, x1: number, x2: number, x3: number): [number, number] => {
    let t1 = (x1 - x0) / dt0 - (x2 - x0) / (dt0 + dt1) + (x2 - x1) / dt1;
    let t2 = (x2 - x1) / dt1 - (x3 - x1) / (dt1 + dt2) + (x3 - x2) / dt2;
    t1 *= dt1;
    t2 *= dt1;
    return [t1, t2];
  };
  const [ax, bx] = tangent(p0[0], p1[0], p2[0], p3[0]);
  const [ay, by] = tangent(p0[1], p1[1], p2[1], p3[1]);
  const [az, bz] = tangent(p0[2], p1[2], p2[2], p3[2]);
  return hermiteSegmentCoefficients(p1, p2, [ax, ay, az], [bx, by, bz]);
}

function uniformSegment(
  [p0, p1, p2, p3]: readonly [Vec3, Vec3, Vec3, Vec3],
  tension: number,
): CubicSegment {
  const t0 = difference(p2, p0);
  const t1 = difference(p3, p1);
  return hermiteSegmentCoefficients(
    p1,
    p2,
    [tension * t0[0], tension * t0[1], tension * t0[2]],
    [tension * t1[0], tension * t1[1], tension * t1[2]],
  );
}

/**
 * The Catmull-Rom spline through `points`. Two points give the straight segment (any
 * parametrization); one point gives the constant curve. An empty list, a non-finite coordinate
 * or a non-finite tension raises a RangeError.
 */
export function createCatmullRom(
  points: readonly Vec3[],
  options: CatmullRomOptions = {},
): CatmullRomCurve {
  requireFinitePoints(points, 'points');
  const closed = options.closed ?? false;
  const parametrization = options.parametrization ?? 'centripetal';
  const tension = requireFinite(options.tension ?? 0.5, 'tension');
  const n = points.length;
  if (n === 0) throw new RangeError('a Catmull-Rom spline needs at least one point');
  const vertices = points.slice();
  const halfExponent = parametrizationExponent(parametrization) / 2;
  const segmentCount = n === 1 ? 1 : closed ? n : n - 1;
  const segments = Array.from({ length: segmentCount }, (_, i) => {
    if (n === 1) {
      const p = vertices[0] as Vec3;
      return hermiteSegmentCoefficients(p, p, [0, 0, 0], [0, 0, 0]);
    }
    const neighbourhood = segmentNeighbourhood(vertices, closed, i);
    return parametrization === 'uniform'
      ? uniformSegment(neighbourhood, tension)
      : nonUniformSegment(neighbourhood, halfExponent);
  });
  const name = `${parametrization} Catmull-Rom`;
  return {
    ...createPiecewiseCubic(closed ? `closed ${name}` : name, segments),
    points: vertices,
    closed,
    parametrization,
    tension,
  };
}

/**
 * Tangents Tᵢ = τ(Pᵢ₊₁ − Pᵢ₋₁) of the uniform Catmull-Rom spline with tension τ (ends
 * extrapolated as above, or wrapped when closed), for a Hermite curve given no tangents: the
 * piecewise Hermite curve through the points with these tangents is that Catmull-Rom spline.
 */
export function catmullRomTangents(
  points: readonly Vec3[],
  closed = false,
  tension = 0.5,
): readonly Vec3[] {
  requireFinitePoints(points, 'points');
  requireFinite(tension, 'tension');
  const n = points.length;
  if (n < 2) return points.map((): Vec3 => [0, 0, 0]);
  return points.map((p, i): Vec3 => {
    const previous =
      closed || i > 0 ? (points[(i - 1 + n) % n] as Vec3) : reflect(p, points[1] as Vec3);
    const next =
      closed || i + 1 < n ? (points[(i + 1) % n] as Vec3) : reflect(p, points[n - 2] as Vec3);
    const chord = difference(next, previous);
    return [tension * chord[0], tension * chord[1], tension * chord[2]];
  });
}
