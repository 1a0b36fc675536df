/**
 * B-spline curves P(t) = Σᵢ Bᵢ Nᵢ,ₖ(t) of order k (degree k − 1) with 2 ≤ k ≤ n control points,
 * over the unit domain t = u ∈ [0, 1] (the knot vectors of bspline-basis.ts put the domain there).
 *
 * - uniform: equally spaced knots; the curve starts near, not at, B₀ (at the average of
 *   B₀ … Bₖ₋₂ weighted by the basis), C^(k−2) everywhere;
 * - clamped (open uniform): end knots repeated k times; the curve interpolates B₀ and Bₙ₋₁ and is
 *   tangent to the end legs of the control polygon;
 * - closed (periodic): the uniform curve over B₀ … Bₙ₋₁, B₀ … Bₖ₋₂ (the first k − 1 points
 *   repeated), so n segments join into a loop that is C^(k−2) at the seam as well.
 *
 * Evaluation: Piegl & Tiller A2.1 + A2.3 (bspline-basis.ts), O(k²) per call; derivatives are the
 * exact derivatives of the basis, with respect to u. The curve lies in the convex hull of the
 * k control points of the span it is on (local convex hull property).
 */
import type { Curve } from './curve';
import { requireFinitePoints } from '../errors';
import type { Vec3 } from '../vector';
import {
  basisDerivatives,
  clampedKnots,
  findSpan,
  uniformKnots,
  type KnotVector,
} from './bspline-basis';
import { checkedParameter, uniformBreakpoints } from './segments';

export interface BSplineOptions {
  /** Repeat the end knots so the curve starts at B₀ and ends at Bₙ₋₁ (ignored when closed). */
  readonly clamped?: boolean;
  /** Periodic curve: the control polygon is closed and the curve is a smooth loop. */
  readonly closed?: boolean;
}

export interface BSplineCurve extends Curve {
  /** The control points as given (before the periodic wrap of a closed curve). */
  readonly controlPoints: readonly Vec3[];
  readonly order: number;
  /** The knot vector actually used (for n + k − 1 wrapped points when closed). */
  readonly knots: KnotVector;
  readonly clamped: boolean;
  readonly closed: boolean;
}

/**
 * A B-spline of order k over these control points. Requires an integer order with
 * 2 ≤ k ≤ n (RangeError otherwise: `createSpline` is the forgiving entry that falls back for
 * short lists) and finite coordinates.
 */
export function createBSpline(
  controlPoints: readonly Vec3[],
  order: number,
  options: BSplineOptions = {},
): BSplineCurve {
  requireFinitePoints(controlPoints, 'controlPoints');
  const count = controlPoints.length;
  if (!Number.isInteger(order) || order < 2 || order > count) {
    throw new RangeError(
      `a B-spline needs an integer order k with 2 ≤ k ≤ n = ${count}, got k = ${order}`,
    );
  }
  const closed = options.closed ?? false;
  const clamped = !closed && (options.clamped ?? false);
  const points = closed
    ? [...controlPoints, ...controlPoints.slice(0, order - 1)]
    : controlPoints.slice();
  const knots = clamped ? clampedKnots(order, points.length) : uniformKnots(order, points.length);
  const segmentCount = points.length - order + 1;

  const combine = (u: number, derivative: number): Vec3 => {
    const t = checkedParameter(u);
    const span = findSpan(knots, order, t);
    const weights = basisDerivatives(knots, span, order, t, derivative)[derivative] as number[];
    const first = span - order + 1;
    let x = 0;
    let y = 0;
    let z = 0;
    for (let j = 0; j < order; j++) {
      const w = weights[j] as number;
      const p = points[first + j] as Vec3;
      x += w * p[0];
      y += w * p[1];
      z += w * p[2];
    }
    return [x, y, z];
  };

  const name = closed ? 'closed' : clamped ? 'clamped' : 'uniform';
  return {
    kind: `${name} B-spline (order ${order})`,
    controlPoints: controlPoints.slice(),
    order,
    knots,
    clamped,
    closed,
    breakpoints: uniformBreakpoints(segmentCount),
    point: (u) => combine(u, 0),
    firstDerivative: (u) => combine(u, 1),
    secondDerivative: (u) => combine(u, 2),
  };
}
