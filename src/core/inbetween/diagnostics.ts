/**
 * Diagnostics of inbetweens: where an inbetween crosses itself (the vertex-crossing morphs users
 * complain of), and how far and how fast each point travels.
 *
 * Self-intersection: every pair of non-adjacent segments of the polyline is tested (bounding
 * boxes first) by the parametric line intersection p + λ d = q + μ e, λ, μ ∈ [0, 1], with
 * λ = ((q − p) × e)/(d × e); parallel segments (|d × e| ≤ `SEGMENT_PARALLEL_SINE`·|d||e|) are
 * tested for a collinear overlap, reported at the overlap's first point. O(n²) in the worst case:
 * a diagnostic for drawn shapes of up to a few thousand points. Zero-length segments (repeated
 * points) are skipped: a repeated vertex is no crossing.
 *
 * Point paths: the length of each point's path over a time span is ∫|Pᵢ′(t)| dt by 8-point
 * Gauss–Legendre on `cells` equal cells of every piece between the given breakpoints (exact
 * velocities in; error O(h¹⁶) where |P′| is smooth, O(h²) at a stop inside a cell), and the speed
 * at the requested times is |Pᵢ′(t)|.
 */
import { gaussLegendreRule } from '../arc-length/gauss-legendre';
import { SEGMENT_PARALLEL_SINE } from '../tolerance';
import type { Point2 } from './shape';

export interface SelfIntersection {
  /** Segment indices (segment i runs from point i to point i + 1, the last of a closed one back to 0). */
  readonly first: number;
  readonly second: number;
  /** Fractions along each segment. */
  readonly firstFraction: number;
  readonly secondFraction: number;
  /** Where, in scene units. */
  readonly point: Point2;
}

/** Every crossing or touching of non-adjacent segments, sorted by (first, second). */
export function selfIntersections(points: readonly Point2[], closed: boolean): SelfIntersection[] {
  const n = points.length;
  const segments = n < 2 ? 0 : closed ? n : n - 1;
  const out: SelfIntersection[] = [];
  for (let i = 0; i < segments; i++) {
    const p = points[i]!;
    const p2 = points[(i + 1) % n]!;
    const dx = p2[0] - p[0];
    const dy = p2[1] - p[1];
    if (dx === 0 && dy === 0) continue;
    const minX = Math.min(p[0], p2[0]);
    const maxX = Math.max(p[0], p2[0]);
    const minY = Math.min(p[1], p2[1]);
    const maxY = Math.max(p[1], p2[1]);
    for (let j = i + 2; j < segments; j++) {
      if (closed && i === 0 && j === segments - 1) continue; // adjacent through point 0
      const q = points[j]!;
      const q2 = points[(j + 1) % n]!;
      if (Math.max(q[0], q2[0]) < minX || Math.min(q[0], q2[0]) > maxX) continue;
      if (Math.max(q[1], q2[1]) < minY || Math.min(q[1], q2[1]) > maxY) continue;
      const ex = q2[0] - q[0];
      const ey = q2[1] - q[1];
      if (ex === 0 && ey === 0) continue;
      const denominator = dx * ey - dy * ex;
      const wx = q[0] - p[0];
      const wy = q[1] - p[1];
      const scale = Math.sqrt((dx * dx + dy * dy) * (ex * ex + ey * ey));
      if (Math.abs(denominator) <= SEGMENT_PARALLEL_SINE * scale) {
        const overlap = collinearOverlap(p, dx, dy, q, ex, ey, scale);
        if (overlap) out.push({ first: i, second: j, ...overlap });
        continue;
      }
      const lambda = (wx * ey - wy * ex) / denominator;
      const mu = (wx * dy - wy * dx) / denominator;
      if (lambda >= 0 && lambda <= 1 && mu >= 0 && mu <= 1) {
        out.push({
          first: i,
          second: j,
          firstFraction: lambda,
          secondFraction: mu,
          point: [p[0] + lambda * dx, p[1] + lambda * dy],
        });
      }
    }
  }
  return out;
}

function collinearOverlap(
  p: Point2,
  dx: number,
  dy: number,
  q: Point2,
  ex: number,
  ey: number,
  scale: number,
): Omit<SelfIntersection, 'first' | 'second'> | null {
  const wx = q[0] - p[0];
  const wy = q[1] - p[1];
  // Distance of q from p's line, relative: not on the line → no overlap.
  const lengthD = Math.sqrt(dx * dx + dy * dy);
  if (
    Math.abs(wx * dy - wy * dx) >
    SEGMENT_PARALLEL_SINE * scale + SEGMENT_PARALLEL_SINE * lengthD * lengthD
  ) {
    return null;
  }
  const d2 = dx * dx + dy * dy;
  const t0 = (wx * dx + wy * dy) / d2;
  const t1 = ((wx + ex) * dx + (wy + ey) * dy) / d2;
  const low = Math.max(0, Math.min(t0, t1));
  const high = Math.min(1, Math.max(t0, t1));
  if (low > high) return null;
  const point: Point2 = [p[0] + low * dx, p[1] + low * dy];
  const e2 = ex * ex + ey * ey;
  const mu = ((point[0] - q[0]) * ex + (point[1] - q[1]) * ey) / e2;
  return { firstFraction: low, secondFraction: Math.min(Math.max(mu, 0), 1), point };
}

export interface PointMotion {
  /** Path length of each point over the span, in scene units. */
  readonly lengths: readonly number[];
  /** The times asked for. */
  readonly times: readonly number[];
  /** speeds[k][i]: |Pᵢ′| at times[k], scene units per time unit. */
  readonly speeds: readonly (readonly number[])[];
}

const RULE = gaussLegendreRule(8);

/**
 * Path lengths and speeds of the points of an inbetween sequence, from its exact velocities
 * `velocitiesAt(t)` (all of one length). `breakpoints`: sorted times that bound the span and every
 * place the velocity may have a kink (key times, timing breakpoints), at least two.
 */
export function pointMotion(
  velocitiesAt: (t: number) => readonly Point2[],
  breakpoints: readonly number[],
  times: readonly number[],
  cells = 8,
): PointMotion {
  if (breakpoints.length < 2) throw new RangeError('pointMotion needs at least two breakpoints');
  breakpoints.forEach((t, i) => {
    if (!Number.isFinite(t)) throw new RangeError(`breakpoints[${i}] must be finite`);
    if (i > 0 && t < breakpoints[i - 1]!) throw new RangeError('breakpoints must be sorted');
  });
  if (!Number.isInteger(cells) || cells < 1)
    throw new RangeError(`cells must be a whole number ≥ 1`);
  let lengths: number[] = [];
  for (let piece = 0; piece + 1 < breakpoints.length; piece++) {
    const start = breakpoints[piece]!;
    const width = (breakpoints[piece + 1]! - start) / cells;
    if (!(width > 0)) continue;
    for (let c = 0; c < cells; c++) {
      const middle = start + (c + 0.5) * width;
      for (let k = 0; k < RULE.points; k++) {
        const t = middle + 0.5 * width * RULE.nodes[k]!;
        const w = 0.5 * width * RULE.weights[k]!;
        const v = velocitiesAt(t);
        if (lengths.length === 0) lengths = new Array<number>(v.length).fill(0);
        for (let i = 0; i < v.length; i++) {
          const p = v[i]!;
          lengths[i]! += w * Math.sqrt(p[0] * p[0] + p[1] * p[1]);
        }
      }
    }
  }
  const speeds = times.map((t) => {
    if (!Number.isFinite(t)) throw new RangeError('times must be finite');
    return velocitiesAt(t).map((p) => Math.sqrt(p[0] * p[0] + p[1] * p[1]));
  });
  if (lengths.length === 0)
    lengths = new Array<number>(velocitiesAt(breakpoints[0]!).length).fill(0);
  return { lengths, times, speeds };
}
