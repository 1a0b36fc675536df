/**
 * One factory for every curve the user can draw: `createSpline(description)` turns the editor's
 * description of a curve (the CurveSpec of the scene model, declared here on its own so the core
 * does not import the scene model) into a `Curve`.
 *
 * It is the forgiving entry point. The editor can hold any list of points while the user adds
 * and deletes them, so a list that can be drawn never throws; instead the nearest meaningful curve
 * is built and `fallback` says what was changed (for the UI to show):
 *
 * - 0 points: the constant curve at the origin (nothing to draw; derivatives 0).
 * - 1 point: the constant curve at that point, for every type.
 * - polyline: any count (closed with 2 points runs there and back).
 * - bezier 'single': one Bézier of degree n − 1 (2 points: the segment). Closed: the first point
 *   is appended, so the curve ends where it starts.
 * - bezier 'piecewise-cubic': cubics on B₀…B₃, B₃…B₆, …; a remainder of 1 or 2 points after the
 *   last full cubic becomes a linear or quadratic last piece (so 2 points: the segment).
 *   Closed: the first point is appended before splitting.
 * - hermite: one tangent per point; missing tangents (an empty list, or fewer than points) are
 *   the uniform Catmull-Rom tangents τ(Pᵢ₊₁ − Pᵢ₋₁) with the description's tension (½ if none),
 *   extra ones are ignored.
 * - catmull-rom: any count ≥ 2 as in three.js (2 points: the segment).
 * - bspline: the order k is rounded to an integer and clamped to 2 ≤ k ≤ n, so 2 points give the
 *   segment and k > n is lowered to n (a clamped curve with k = n is the Bézier curve).
 *
 * Defaults for absent fields: open, centripetal Catmull-Rom with tension ½, clamped B-spline of
 * order 4, a single Bézier.
 *
 * NaN or ±Infinity anywhere (a coordinate, a tangent, the tension, the order) raises a RangeError
 * naming the field: such a value is a bug or a corrupt link, not a short list.
 */
import type { Curve } from './curve';
import { requireFinite, requireFinitePoints } from '../errors';
import { ZERO, type Vec3 } from '../vector';
import { createBezier } from './bezier';
import { createBSpline } from './bspline';
import {
  catmullRomTangents,
  createCatmullRom,
  type CatmullRomParametrization,
} from './catmull-rom';
import { createPiecewiseHermite } from './hermite';
import { createPolyline } from './polyline';
import { checkedParameter, joinCurves } from './segments';

export type SplineType = 'polyline' | 'bezier' | 'hermite' | 'catmull-rom' | 'bspline';
/** 'single': one Bézier of degree n − 1 through all n points; 'piecewise-cubic': joined cubics. */
export type BezierMode = 'single' | 'piecewise-cubic';

/** What the editor knows about a curve; the scene model's CurveSpec is one (structurally). */
export interface SplineDescription {
  readonly type: SplineType;
  /** Control points (Bézier, B-spline) or interpolated points (polyline, Hermite, Catmull-Rom). */
  readonly points: readonly Vec3[];
  /** Hermite only: one tangent per point, with respect to each segment's own parameter. */
  readonly tangents?: readonly Vec3[];
  readonly closed?: boolean;
  readonly catmullRom?: {
    readonly parametrization: CatmullRomParametrization;
    /** three.js convention: ½ is the classic Catmull-Rom; used by 'uniform' (and Hermite's defaults). */
    readonly tension: number;
  };
  readonly bspline?: { readonly order: number; readonly clamped: boolean };
  readonly bezier?: { readonly mode: BezierMode };
}

export interface SplineCurve extends Curve {
  /** What `createSpline` changed to make the description drawable, or null if nothing. */
  readonly fallback: string | null;
}

const DEFAULT_TENSION = 0.5;
const DEFAULT_ORDER = 4;

/** The curve a description stands for; see the module comment for every fallback. */
export function createSpline(description: SplineDescription): SplineCurve {
  const points = requireFinitePoints(description.points, 'points');
  const tangents = requireFinitePoints(description.tangents ?? [], 'tangents');
  const closed = description.closed ?? false;
  const tension = requireFinite(
    description.catmullRom?.tension ?? DEFAULT_TENSION,
    'catmullRom.tension',
  );
  const order = requireFinite(description.bspline?.order ?? DEFAULT_ORDER, 'bspline.order');

  if (points.length === 0)
    return constant('empty curve', ZERO, 'no points: the constant curve at the origin');
  if (points.length === 1) {
    return constant(
      `${description.type} (one point)`,
      points[0] as Vec3,
      'one point: the constant curve at it',
    );
  }

  switch (description.type) {
    case 'polyline':
      return withFallback(createPolyline(points, closed), null);
    case 'bezier':
      return bezierSpline(points, closed, description.bezier?.mode ?? 'single');
    case 'hermite':
      return hermiteSpline(points, tangents, closed, tension);
    case 'catmull-rom':
      return withFallback(
        createCatmullRom(points, {
          closed,
          parametrization: description.catmullRom?.parametrization ?? 'centripetal',
          tension,
        }),
        null,
      );
    case 'bspline': {
      const wanted = Math.round(order);
      const effective = Math.min(Math.max(wanted, 2), points.length);
      const clamped = description.bspline?.clamped ?? true;
      const fallback =
        effective === order
          ? null
          : `order ${order} is not an integer in 2 … ${points.length}: order ${effective} is used`;
      return withFallback(createBSpline(points, effective, { clamped, closed }), fallback);
    }
    default:
      throw new RangeError(
        `unknown curve type '${String((description as { type: unknown }).type)}'`,
      );
  }
}

function bezierSpline(points: readonly Vec3[], closed: boolean, mode: BezierMode): SplineCurve {
  const controlPoints = closed ? [...points, points[0] as Vec3] : points;
  if (mode === 'single') {
    const curve = createBezier(controlPoints);
    return withFallback({ ...curve, kind: closed ? `closed ${curve.kind}` : curve.kind }, null);
  }
  const pieces: Curve[] = [];
  for (let start = 0; start < controlPoints.length - 1; start += 3) {
    pieces.push(
      createBezier(controlPoints.slice(start, Math.min(start + 4, controlPoints.length))),
    );
  }
  const remainder = (controlPoints.length - 1) % 3;
  const fallback =
    remainder === 0
      ? null
      : `${controlPoints.length} control points are not 3m + 1: the last piece is ${remainder === 1 ? 'linear' : 'quadratic'}`;
  return withFallback(
    joinCurves(closed ? 'closed piecewise cubic Bézier' : 'piecewise cubic Bézier', pieces),
    fallback,
  );
}

/**
 * The tangents a 'hermite' description is drawn with, one per point, exactly as `createSpline`
 * uses them: the given tangents where present, the uniform Catmull-Rom tangents
 * τ(Pᵢ₊₁ − Pᵢ₋₁) (`catmullRomTangents`, tension τ from the description, ½ if none; open ends
 * reflected) for the missing ones; extra tangents are dropped. Exported so an editor can show
 * the derived tangents and write them into the description without re-deriving them.
 * Exact (one subtraction and one product per coordinate). RangeError for non-finite numbers.
 */
export function hermiteTangentsOf(description: SplineDescription): readonly Vec3[] {
  const points = requireFinitePoints(description.points, 'points');
  const tangents = requireFinitePoints(description.tangents ?? [], 'tangents');
  if (tangents.length >= points.length) return tangents.slice(0, points.length);
  const tension = requireFinite(
    description.catmullRom?.tension ?? DEFAULT_TENSION,
    'catmullRom.tension',
  );
  const derived = catmullRomTangents(points, description.closed ?? false, tension);
  return points.map((_, i) => tangents[i] ?? (derived[i] as Vec3));
}

function hermiteSpline(
  points: readonly Vec3[],
  tangents: readonly Vec3[],
  closed: boolean,
  tension: number,
): SplineCurve {
  const completed = hermiteTangentsOf({
    type: 'hermite',
    points,
    tangents,
    closed,
    catmullRom: { parametrization: 'uniform', tension },
  });
  if (tangents.length >= points.length) {
    return withFallback(createPiecewiseHermite(points, completed, closed), null);
  }
  const fallback =
    tangents.length === 0
      ? 'no tangents: Catmull-Rom tangents are used'
      : `${tangents.length} tangents for ${points.length} points: Catmull-Rom tangents complete them`;
  return withFallback(createPiecewiseHermite(points, completed, closed), fallback);
}

function constant(kind: string, p: Vec3, fallback: string): SplineCurve {
  return {
    kind,
    fallback,
    breakpoints: [0, 1],
    point: (u) => (checkedParameter(u), p),
    firstDerivative: (u) => (checkedParameter(u), ZERO),
    secondDerivative: (u) => (checkedParameter(u), ZERO),
  };
}

/** The curve with its fallback note; keeps the family's own fields (controlPoints, segments…). */
function withFallback<C extends Curve>(curve: C, fallback: string | null): C & SplineCurve {
  return { ...curve, fallback };
}
