/**
 * Piecewise cubic curves in power form, the seed's P(u) = a u³ + b u² + c u + d per segment:
 * the common evaluator of the Hermite and Catmull-Rom families. Segment i covers the global
 * u ∈ [i/m, (i+1)/m] with local parameter s = m·u − i, so P′(u) = m(3a s² + 2b s + c) and
 * P″(u) = m²(6a s + 2b), exact. The coefficients are exposed because the analytic arc-length
 * method starts from them (|P′|² is the quartic A s⁴ + B s³ + C s² + D s + E).
 */
import type { Curve } from './curve';
import type { Vec3 } from '../vector';
import { checkedParameter, segmentIndex, uniformBreakpoints } from './segments';

/** One cubic segment S(s) = a s³ + b s² + c s + d, s ∈ [0, 1] (local parameter). */
export interface CubicSegment {
  readonly a: Vec3;
  readonly b: Vec3;
  readonly c: Vec3;
  readonly d: Vec3;
}

export interface PiecewiseCubicCurve extends Curve {
  /** The segments in order, each in its own local parameter s ∈ [0, 1]. */
  readonly segments: readonly CubicSegment[];
}

/**
 * Power-form coefficients of the cubic with S(0) = p0, S(1) = p1, S′(0) = t0, S′(1) = t1:
 * d = p0, c = t0, b = −3p0 + 3p1 − 2t0 − t1, a = 2p0 − 2p1 + t0 + t1 (the Hermite matrix applied
 * to [p0, p1, t0, t1]; the same expressions as three.js CubicPoly.init, so results match it).
 */
export function hermiteSegmentCoefficients(p0: Vec3, p1: Vec3, t0: Vec3, t1: Vec3): CubicSegment {
  const d: Vec3 = [p0[0], p0[1], p0[2]];
  const c: Vec3 = [t0[0], t0[1], t0[2]];
  const b: Vec3 = [
    -3 * p0[0] + 3 * p1[0] - 2 * t0[0] - t1[0],
    -3 * p0[1] + 3 * p1[1] - 2 * t0[1] - t1[1],
    -3 * p0[2] + 3 * p1[2] - 2 * t0[2] - t1[2],
  ];
  const a: Vec3 = [
    2 * p0[0] - 2 * p1[0] + t0[0] + t1[0],
    2 * p0[1] - 2 * p1[1] + t0[1] + t1[1],
    2 * p0[2] - 2 * p1[2] + t0[2] + t1[2],
  ];
  return { a, b, c, d };
}

/**
 * @internal The curve made of these segments (at least one), uniformly mapped onto [0, 1].
 * The point is evaluated as d + c·s + b·s² + a·s³ with s² = s·s and s³ = s²·s, the order of
 * operations of three.js CubicPoly.calc, so that both agree to the last bit where they can.
 */
export function createPiecewiseCubic(
  kind: string,
  segments: readonly CubicSegment[],
): PiecewiseCubicCurve {
  const count = segments.length;
  if (count === 0) throw new RangeError('a piecewise cubic needs at least one segment');
  // Flat layout per segment: d, c, b, a (x y z each), for cache-friendly evaluation.
  const data = new Float64Array(12 * count);
  segments.forEach((segment, i) => {
    data.set(segment.d, 12 * i);
    data.set(segment.c, 12 * i + 3);
    data.set(segment.b, 12 * i + 6);
    data.set(segment.a, 12 * i + 9);
  });
  const at = (i: number): number => data[i] as number;
  return {
    kind,
    segments,
    breakpoints: uniformBreakpoints(count),
    point(u) {
      const v = checkedParameter(u);
      const i = segmentIndex(v, count);
      const s = v * count - i;
      const s2 = s * s;
      const s3 = s2 * s;
      const o = 12 * i;
      return [
        at(o) + at(o + 3) * s + at(o + 6) * s2 + at(o + 9) * s3,
        at(o + 1) + at(o + 4) * s + at(o + 7) * s2 + at(o + 10) * s3,
        at(o + 2) + at(o + 5) * s + at(o + 8) * s2 + at(o + 11) * s3,
      ];
    },
    firstDerivative(u) {
      const v = checkedParameter(u);
      const i = segmentIndex(v, count);
      const s = v * count - i;
      const o = 12 * i;
      return [
        count * (at(o + 3) + s * (2 * at(o + 6) + 3 * s * at(o + 9))),
        count * (at(o + 4) + s * (2 * at(o + 7) + 3 * s * at(o + 10))),
        count * (at(o + 5) + s * (2 * at(o + 8) + 3 * s * at(o + 11))),
      ];
    },
    secondDerivative(u) {
      const v = checkedParameter(u);
      const i = segmentIndex(v, count);
      const s = v * count - i;
      const o = 12 * i;
      const m2 = count * count;
      return [
        m2 * (2 * at(o + 6) + 6 * s * at(o + 9)),
        m2 * (2 * at(o + 7) + 6 * s * at(o + 10)),
        m2 * (2 * at(o + 8) + 6 * s * at(o + 11)),
      ];
    },
  };
}
