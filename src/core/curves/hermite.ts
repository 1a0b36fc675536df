/**
 * Cubic Hermite interpolation: the cubic through P₀ and P₁ with given tangents T₀ and T₁,
 *
 *   P(s) = h₀₀(s) P₀ + h₀₁(s) P₁ + h₁₀(s) T₀ + h₁₁(s) T₁,  s ∈ [0, 1],
 *   h₀₀ = 2s³ − 3s² + 1, h₀₁ = −2s³ + 3s², h₁₀ = s³ − 2s² + s, h₁₁ = s³ − s²
 *
 * (Foley, van Dam et al., "Computer Graphics: Principles and Practice", §11.2.1; in matrix form
 * P(s) = Sᵀ M_H B with B = [P₀, P₁, T₀, T₁], see matrix-form.ts). The tangents are derivatives with
 * respect to the local parameter s. A piecewise Hermite curve through n points joins n − 1
 * segments (n when closed) that share points and tangents, so it is C¹ in each segment's own
 * parameter; on the global u the derivative is m times the local one (m segments).
 */
import { requireFinitePoints } from '../errors';
import type { Vec3 } from '../vector';
import {
  createPiecewiseCubic,
  hermiteSegmentCoefficients,
  type PiecewiseCubicCurve,
} from './piecewise-cubic';

/** The Hermite basis [h₀₀, h₀₁, h₁₀, h₁₁](s), ordered like B = [P₀, P₁, T₀, T₁]. */
export function hermiteBasis(s: number): readonly [number, number, number, number] {
  const s2 = s * s;
  const s3 = s2 * s;
  return [2 * s3 - 3 * s2 + 1, -2 * s3 + 3 * s2, s3 - 2 * s2 + s, s3 - s2];
}

/** One Hermite segment from p0 to p1 with tangents t0, t1 (dP/du; u is the segment's own). */
export function createHermiteSegment(p0: Vec3, p1: Vec3, t0: Vec3, t1: Vec3): PiecewiseCubicCurve {
  requireFinitePoints([p0, p1], 'points');
  requireFinitePoints([t0, t1], 'tangents');
  return createPiecewiseCubic('Hermite segment', [hermiteSegmentCoefficients(p0, p1, t0, t1)]);
}

/**
 * The piecewise Hermite curve through `points` with one tangent per point (tangentᵢ is the
 * derivative at Pᵢ with respect to the local parameter of the segments that meet there).
 * Closed: a last segment returns from Pₙ₋₁ to P₀. One point gives the constant curve.
 * RangeError for an empty list, a tangent count ≠ point count, or non-finite numbers.
 */
export function createPiecewiseHermite(
  points: readonly Vec3[],
  tangents: readonly Vec3[],
  closed = false,
): PiecewiseCubicCurve {
  requireFinitePoints(points, 'points');
  requireFinitePoints(tangents, 'tangents');
  const count = points.length;
  if (count === 0) throw new RangeError('a Hermite curve needs at least one point');
  if (tangents.length !== count) {
    throw new RangeError(
      `a Hermite curve needs one tangent per point: ${count} points, ${tangents.length} tangents`,
    );
  }
  const segmentCount = count === 1 ? 1 : closed ? count : count - 1;
  const segments = Array.from({ length: segmentCount }, (_, i) => {
    if (count === 1) {
      // A single point: the constant segment (its tangent is meaningless and ignored).
      const p = points[0] as Vec3;
      return hermiteSegmentCoefficients(p, p, [0, 0, 0], [0, 0, 0]);
    }
    const j = (i + 1) % count;
    return hermiteSegmentCoefficients(
      points[i] as Vec3,
      points[j] as Vec3,
      tangents[i] as Vec3,
      tangents[j] as Vec3,
    );
  });
  return createPiecewiseCubic(closed ? 'closed Hermite spline' : 'Hermite spline', segments);
}
