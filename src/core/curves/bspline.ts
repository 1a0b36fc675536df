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
 * Evaluation: FindSpan (Piegl & Tiller A2.1) and de Boor's algorithm, O(k²) per call; P′ and P″
 * are the exact derivative B-splines of orders k − 1 and k − 2 (derivative control points), with
 * respect to u. The curve lies in the convex hull of the k control points of the span it is on
 * (local convex hull property).
 */
import type { Curve } from './curve';
import { requireFinitePoints } from '../errors';
import { ZERO, type Vec3 } from '../vector';
import { clampedKnots, findSpan, uniformKnots, type KnotVector } from './bspline-basis';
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

  // P′ and P″ are B-splines of orders k − 1 and k − 2 (derivative control points, below); each
  // of the three is evaluated by de Boor's algorithm on its own knots.
  const position = deBoorEvaluator(points, knots, order);
  const firstCurve = derivativeCurve(points, knots, order);
  const velocity = deBoorEvaluator(firstCurve.points, firstCurve.knots, order - 1);
  const secondCurve = derivativeCurve(firstCurve.points, firstCurve.knots, order - 1);
  const acceleration =
    order > 2 ? deBoorEvaluator(secondCurve.points, secondCurve.knots, order - 2) : null;

  const name = closed ? 'closed' : clamped ? 'clamped' : 'uniform';
  return {
    kind: `${name} B-spline (order ${order})`,
    controlPoints: controlPoints.slice(),
    order,
    knots,
    clamped,
    closed,
    breakpoints: uniformBreakpoints(segmentCount),
    point: (u) => position(checkedParameter(u)),
    firstDerivative: (u) => velocity(checkedParameter(u)),
    // Order 2 is piecewise linear: P″ = 0 inside every span.
    secondDerivative: (u) =>
      acceleration === null ? (checkedParameter(u), ZERO) : acceleration(checkedParameter(u)),
  };
}

/**
 * The derivative of a B-spline of order k as a B-spline of order k − 1 (Piegl & Tiller eq. 3.8):
 * control points Qᵢ = (k − 1)(Bᵢ₊₁ − Bᵢ)/(tᵢ₊ₖ − tᵢ₊₁), i = 0 … n − 2, over the knots without
 * the first and the last. A zero denominator (a knot of multiplicity k inside) gives Qᵢ = 0,
 * the 0/0 = 0 rule of the basis recursion.
 */
function derivativeCurve(
  points: readonly Vec3[],
  knots: KnotVector,
  order: number,
): { readonly points: readonly Vec3[]; readonly knots: KnotVector } {
  const degree = order - 1;
  const derivativePoints: Vec3[] = [];
  for (let i = 0; i + 1 < points.length; i++) {
    const width = (knots[i + order] as number) - (knots[i + 1] as number);
    const factor = width > 0 ? degree / width : 0;
    const a = points[i] as Vec3;
    const b = points[i + 1] as Vec3;
    derivativePoints.push([(b[0] - a[0]) * factor, (b[1] - a[1]) * factor, (b[2] - a[2]) * factor]);
  }
  return { points: derivativePoints, knots: knots.slice(1, knots.length - 1) };
}

/**
 * de Boor's algorithm (de Boor 1972; Piegl & Tiller §3.2): on the span of t, the k control points
 * that act there are blended by k − 1 rounds of convex combinations (O(k²), no allocation but
 * the result, since the scratch buffer is reused). Its value equals Σᵢ Bᵢ Nᵢ,ₖ(t) to round-off and
 * stays in the convex hull of those k points. t must already be clamped to [0, 1].
 */
function deBoorEvaluator(
  points: readonly Vec3[],
  knots: KnotVector,
  order: number,
): (t: number) => Vec3 {
  const degree = order - 1;
  const flat = new Float64Array(3 * points.length);
  points.forEach((p, i) => flat.set(p, 3 * i));
  const work = new Float64Array(3 * order);
  return (t) => {
    const span = findSpan(knots, order, t);
    const first = span - degree;
    work.set(flat.subarray(3 * first, 3 * (first + order)));
    for (let r = 1; r <= degree; r++) {
      for (let j = degree; j >= r; j--) {
        const low = knots[first + j] as number;
        const high = knots[first + j + order - r] as number;
        const alpha = high > low ? (t - low) / (high - low) : 0;
        const beta = 1 - alpha;
        const o = 3 * j;
        work[o] = beta * (work[o - 3] as number) + alpha * (work[o] as number);
        work[o + 1] = beta * (work[o - 2] as number) + alpha * (work[o + 1] as number);
        work[o + 2] = beta * (work[o - 1] as number) + alpha * (work[o + 2] as number);
      }
    }
    const o = 3 * degree;
    return [work[o] as number, work[o + 1] as number, work[o + 2] as number];
  };
}
