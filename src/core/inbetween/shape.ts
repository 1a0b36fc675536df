/**
 * Key shapes of a 2D keyframe system (the lecture's "Keyframe systems": early systems were 2D and
 * interpolated hand-drawn key curves). A key shape is a polyline or a piecewise cubic Bézier path,
 * open or closed, in the drawing plane, in scene units.
 *
 * - `polyline`: the points are the vertices; a closed polyline returns to its first point.
 * - `bezier`: the points are the control points of joined cubics, P₀ C C P₁ C C P₂ … (3m + 1
 *   points open; a closed path has 3m points and its last cubic returns to P₀).
 *
 * The shape as a `Curve` (u ∈ [0, 1], z = 0) is what arc-length resampling and the Reeves
 * network measure; it is built by the core's own families (`createPolyline`, `createSpline`).
 */
import type { Curve } from '../curves/curve';
import { createPolyline } from '../curves/polyline';
import { createSpline } from '../curves/spline';
import type { Vec3 } from '../vector';

/** A point of the drawing plane, in scene units. */
export type Point2 = readonly [number, number];

export type ShapeKind = 'polyline' | 'bezier';

export interface KeyShape {
  readonly kind: ShapeKind;
  readonly points: readonly Point2[];
  readonly closed: boolean;
}

/** A typed failure of an inbetweening routine ("no solution" is never a silent value). */
export interface InbetweenFailure {
  readonly ok: false;
  readonly reason:
    | 'empty-shape'
    | 'count-mismatch'
    | 'kind-mismatch'
    | 'closedness-mismatch'
    | 'bezier-count'
    | 'too-few-keys'
    | 'key-times'
    | 'moving-point-order'
    | 'unpaired-end';
  readonly message: string;
}

export const failure = (reason: InbetweenFailure['reason'], message: string): InbetweenFailure => ({
  ok: false,
  reason,
  message,
});

/**
 * Check a shape at the public boundary: every coordinate finite (RangeError naming the point
 * otherwise), at least one point, and a Bézier path with a whole number of cubics.
 */
export function checkShape(shape: KeyShape, name = 'shape'): InbetweenFailure | null {
  shape.points.forEach((p, i) => {
    if (p.length !== 2 || !Number.isFinite(p[0]) || !Number.isFinite(p[1])) {
      throw new RangeError(
        `${name}.points[${i}] must be two finite numbers, got [${p.join(', ')}]`,
      );
    }
  });
  if (shape.points.length === 0) return failure('empty-shape', `${name} has no points`);
  if (shape.kind === 'bezier' && shape.points.length > 1) {
    const count = shape.points.length;
    const whole = shape.closed ? count % 3 === 0 : (count - 1) % 3 === 0;
    if (!whole) {
      return failure(
        'bezier-count',
        `${name}: a ${shape.closed ? 'closed' : 'open'} cubic Bézier path needs ${
          shape.closed ? '3m' : '3m + 1'
        } control points, got ${count}`,
      );
    }
  }
  return null;
}

const lift = (p: Point2): Vec3 => [p[0], p[1], 0];

/**
 * The shape as a curve on u ∈ [0, 1] in the plane z = 0. Degenerate input follows the families:
 * one point is the constant curve at it; repeated points give pieces of zero length.
 */
export function shapeCurve(shape: KeyShape): Curve {
  const points = shape.points.map(lift);
  if (shape.kind === 'polyline' || points.length < 2) return createPolyline(points, shape.closed);
  return createSpline({
    type: 'bezier',
    points,
    closed: shape.closed,
    bezier: { mode: 'piecewise-cubic' },
  });
}

/** The vertices of a polyline inbetween, as a key shape. */
export const polylineShape = (points: readonly Point2[], closed: boolean): KeyShape => ({
  kind: 'polyline',
  points,
  closed,
});
