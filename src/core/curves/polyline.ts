/**
 * The polyline: straight segments between consecutive points, the curve the lecture's forward
 * differences draw implicitly between table entries.
 *
 * Segment i runs from Pᵢ to Pᵢ₊₁ over u ∈ [i/n, (i+1)/n] (n segments: points − 1 when open,
 * points when closed, the last one returning to P₀). On a segment P(u) = Pᵢ + (n·u − i)(Pᵢ₊₁ − Pᵢ),
 * so P′(u) = n(Pᵢ₊₁ − Pᵢ) exactly and P″(u) = 0. Every inner breakpoint is a kink (C⁰ only);
 * there the derivative of the segment that starts at it is returned.
 */
import type { Curve } from './curve';
import { requireFinitePoints } from '../errors';
import { ZERO, type Vec3 } from '../vector';
import { checkedParameter, segmentIndex, uniformBreakpoints } from './segments';

export interface PolylineCurve extends Curve {
  readonly points: readonly Vec3[];
  readonly closed: boolean;
}

/**
 * A polyline through `points`, closed back to the first point when `closed`.
 *
 * Degenerate input: one point (or a closed list of one) gives the constant curve at that point
 * with zero derivatives; repeated points give a segment of zero length (speed 0 there).
 * An empty list or a non-finite coordinate raises a RangeError.
 */
export function createPolyline(points: readonly Vec3[], closed = false): PolylineCurve {
  requireFinitePoints(points, 'points');
  if (points.length === 0) throw new RangeError('a polyline needs at least one point');
  const vertices = points.slice();
  const count = vertices.length;
  const segmentCount = count === 1 ? 0 : closed ? count : count - 1;
  const kind = closed ? 'closed polyline' : 'polyline';
  const breakpoints = uniformBreakpoints(segmentCount);
  const first = vertices[0] as Vec3;

  if (segmentCount === 0) {
    return {
      kind,
      points: vertices,
      closed,
      breakpoints,
      point: (u) => (checkedParameter(u), first),
      firstDerivative: (u) => (checkedParameter(u), ZERO),
      secondDerivative: (u) => (checkedParameter(u), ZERO),
    };
  }

  const start = (i: number): Vec3 => vertices[i] as Vec3;
  const end = (i: number): Vec3 => vertices[(i + 1) % count] as Vec3;

  return {
    kind,
    points: vertices,
    closed,
    breakpoints,
    point(u) {
      const v = checkedParameter(u);
      const i = segmentIndex(v, segmentCount);
      const t = v * segmentCount - i;
      const a = start(i);
      const b = end(i);
      return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
    },
    firstDerivative(u) {
      const i = segmentIndex(checkedParameter(u), segmentCount);
      const a = start(i);
      const b = end(i);
      return [
        (b[0] - a[0]) * segmentCount,
        (b[1] - a[1]) * segmentCount,
        (b[2] - a[2]) * segmentCount,
      ];
    },
    secondDerivative(u) {
      checkedParameter(u);
      return ZERO;
    },
  };
}
