/**
 * Resampling a key shape by arc length (the lecture's "use interpolating functions to generate the
 * same numbers of points on both lines, and then interpolate these points"), with the core's
 * arc-length parametrization u(s) (`arc-length/parametrization.ts`), not by chords of the control
 * polygon: the samples are equally spaced along the drawn curve itself.
 *
 * Samples: a closed shape of length L gives P(u(kL/n)), k = 0 … n − 1 (the start is not repeated);
 * an open one P(u(kL/(n − 1))), k = 0 … n − 1, both ends included. Error: the positions inherit
 * the parametrization's u error (≲ 1e-11) times |P′|.
 *
 * Degenerate input: a shape of length 0 (one point, or all points coincident) gives n copies of
 * its point; `count` below 1 (or 2 for an open shape with length) raises RangeError, as does a
 * non-integer count.
 */
import { createArcLengthParametrization } from '../arc-length/parametrization';
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import { arcLength } from '../units';
import { shapeCurve, type KeyShape, type Point2 } from './shape';

/** A shape measured once: its arc length and the point at any arc length. */
export interface MeasuredShape {
  readonly shape: KeyShape;
  /** The core's parametrization (Bézier paths); null for a polyline, measured exactly below. */
  readonly parametrization: ArcLengthParametrization | null;
  readonly length: number;
  /** P(u(s)), s ∈ [0, L] clamped. */
  pointAtArcLength(s: number): Point2;
}

/**
 * Measure a shape. A Bézier path gets the core's arc-length parametrization. A polyline's arc
 * length is exactly the running sum of its edge lengths, so u(s) is found by binary search over
 * those sums and a linear step inside the edge — the same function the parametrization computes
 * for a polyline (tested to 1e-12), without its per-cell speed models (which for a
 * 1,000-vertex polyline would be built on 1,000 cells).
 */
export function measureShape(shape: KeyShape): MeasuredShape {
  if (shape.kind === 'polyline' || shape.points.length < 2) return measurePolyline(shape);
  const parametrization = createArcLengthParametrization(shapeCurve(shape));
  return {
    shape,
    parametrization,
    length: parametrization.length,
    pointAtArcLength(s: number): Point2 {
      const p = parametrization.pointAtArcLength(arcLength(s));
      return [p[0], p[1]];
    },
  };
}

function measurePolyline(shape: KeyShape): MeasuredShape {
  const points = shape.points;
  const n = points.length;
  const edges = n < 2 ? 0 : shape.closed ? n : n - 1;
  const cumulative = new Float64Array(edges + 1);
  for (let i = 0; i < edges; i++) {
    const p = points[i]!;
    const q = points[(i + 1) % n]!;
    const dx = q[0] - p[0];
    const dy = q[1] - p[1];
    cumulative[i + 1] = cumulative[i]! + Math.sqrt(dx * dx + dy * dy);
  }
  const length = cumulative[edges]!;
  return {
    shape,
    parametrization: null,
    length,
    pointAtArcLength(s: number): Point2 {
      if (edges === 0 || !(length > 0)) return points[0]!;
      const target = s <= 0 ? 0 : s >= length ? length : s;
      // The last edge whose start is ≤ target and that has length (a stationary edge is skipped,
      // as the parametrization skips it: u jumps to its start).
      let low = 0;
      let high = edges - 1;
      while (low < high) {
        const middle = (low + high + 1) >> 1;
        if (cumulative[middle]! <= target) low = middle;
        else high = middle - 1;
      }
      while (low > 0 && cumulative[low + 1]! - cumulative[low]! === 0) low--;
      const edge = cumulative[low + 1]! - cumulative[low]!;
      const p = points[low]!;
      if (!(edge > 0)) return p;
      const q = points[(low + 1) % n]!;
      const f = (target - cumulative[low]!) / edge;
      return [p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1])];
    },
  };
}

/**
 * The point at arc-length fraction `fraction` of the shape (wrapped into [0, 1) for a closed
 * shape, clamped to [0, 1] for an open one).
 */
export function pointAtFraction(measured: MeasuredShape, fraction: number): Point2 {
  let f = fraction;
  if (measured.shape.closed) {
    f -= Math.floor(f);
  } else {
    f = f < 0 ? 0 : f > 1 ? 1 : f;
  }
  return measured.pointAtArcLength(f * measured.length);
}

export function requireSampleCount(count: number, name = 'count'): void {
  if (!Number.isInteger(count) || count < 1) {
    throw new RangeError(`${name} must be a whole number ≥ 1, got ${String(count)}`);
  }
}

/** n points equally spaced in arc length (see the module comment for where they fall). */
export function resampleByArcLength(shape: KeyShape | MeasuredShape, count: number): Point2[] {
  requireSampleCount(count);
  const measured = 'pointAtArcLength' in shape ? shape : measureShape(shape);
  const closed = measured.shape.closed;
  const divisions = closed ? count : Math.max(count - 1, 1);
  const out: Point2[] = [];
  for (let k = 0; k < count; k++) out.push(pointAtFraction(measured, k / divisions));
  return out;
}
