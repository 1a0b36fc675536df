/**
 * Bézier curves of any degree n (n + 1 control points B₀ … Bₙ):
 *
 *   P(u) = Σᵢ Bᵢ · C(n, i) uⁱ (1 − u)ⁿ⁻ⁱ,  u ∈ [0, 1].
 *
 * The point is evaluated by de Casteljau's algorithm (repeated linear interpolation; Farin,
 * "Curves and Surfaces for CAGD", 5th ed., §4.2): O(n²), numerically stable, and it only forms
 * convex combinations, so a rounding error never leaves the control polygon's hull. Derivatives
 * come from the hodograph: P′ is the Bézier curve of degree n − 1 with control points
 * n(Bᵢ₊₁ − Bᵢ), P″ the one of degree n − 2 with n(n − 1)(Bᵢ₊₂ − 2Bᵢ₊₁ + Bᵢ) (Farin §4.3). They are
 * exact polynomials, evaluated with the same algorithm.
 *
 * Quadratic and cubic curves have fast paths in Bernstein form, the same expressions three.js
 * uses (QuadraticBezierCurve3, CubicBezierCurve3), so both agree to a few ulps.
 */
import type { Curve } from './curve';
import { requireFinitePoints } from '../errors';
import { ZERO, type Vec3 } from '../vector';
import { checkedParameter } from './segments';

export interface BezierCurve extends Curve {
  /** The control points B₀ … Bₙ. */
  readonly controlPoints: readonly Vec3[];
  /** n = number of control points − 1. */
  readonly degree: number;
}

/** The Bernstein polynomial bᵢ,ₙ(u) = C(n, i) uⁱ (1 − u)ⁿ⁻ⁱ; 0 for i outside 0…n. */
export function bernstein(degree: number, index: number, u: number): number {
  if (index < 0 || index > degree) return 0;
  let binomial = 1;
  for (let j = 1; j <= index; j++) binomial = (binomial * (degree - index + j)) / j;
  return binomial * Math.pow(u, index) * Math.pow(1 - u, degree - index);
}

/**
 * de Casteljau's algorithm: the point at u of the Bézier curve with these control points.
 * Any u is accepted (u outside [0, 1] extrapolates, as the polynomial does); at least one point.
 * Error: each level is a convex combination for u ∈ [0, 1], so the result is within a few ulps
 * of the coordinates' magnitude times the degree.
 */
export function deCasteljau(controlPoints: readonly Vec3[], u: number): Vec3 {
  const count = controlPoints.length;
  if (count === 0) throw new RangeError('a Bézier curve needs at least one control point');
  const work = new Float64Array(3 * count);
  controlPoints.forEach((p, i) => work.set(p, 3 * i));
  return deCasteljauInPlace(work, count, u);
}

/** de Casteljau on a flat buffer [x₀ y₀ z₀ x₁ …] of `count` points, overwriting it. */
function deCasteljauInPlace(work: Float64Array, count: number, u: number): Vec3 {
  const w = 1 - u;
  for (let level = count - 1; level > 0; level--) {
    for (let i = 0; i < 3 * level; i++) {
      work[i] = w * (work[i] as number) + u * (work[i + 3] as number);
    }
  }
  return [work[0] as number, work[1] as number, work[2] as number];
}

/**
 * Split a Bézier curve at u into two of the same degree covering [0, u] and [u, 1] (the
 * de Casteljau triangle's two edges, Farin §4.6). Used by subdivision-based length estimates.
 */
export function splitBezier(
  controlPoints: readonly Vec3[],
  u: number,
): readonly [readonly Vec3[], readonly Vec3[]] {
  const count = controlPoints.length;
  if (count === 0) throw new RangeError('a Bézier curve needs at least one control point');
  let level: Vec3[] = controlPoints.slice();
  const left: Vec3[] = [level[0] as Vec3];
  const right: Vec3[] = [level[count - 1] as Vec3];
  while (level.length > 1) {
    const next: Vec3[] = [];
    for (let i = 0; i + 1 < level.length; i++) {
      const a = level[i] as Vec3;
      const b = level[i + 1] as Vec3;
      next.push([a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u]);
    }
    left.push(next[0] as Vec3);
    right.push(next[next.length - 1] as Vec3);
    level = next;
  }
  return [left, right.reverse()];
}

/** Control points of the hodograph: degree · (Bᵢ₊₁ − Bᵢ), one point fewer. */
export function hodograph(controlPoints: readonly Vec3[]): readonly Vec3[] {
  const degree = controlPoints.length - 1;
  const result: Vec3[] = [];
  for (let i = 0; i < degree; i++) {
    const a = controlPoints[i] as Vec3;
    const b = controlPoints[i + 1] as Vec3;
    result.push([(b[0] - a[0]) * degree, (b[1] - a[1]) * degree, (b[2] - a[2]) * degree]);
  }
  return result;
}

/**
 * The Bézier curve with these control points; picks the linear, quadratic or cubic fast path
 * for 2, 3 or 4 points and de Casteljau for any other count. One point gives the constant curve
 * (zero derivatives). An empty list or a non-finite coordinate raises a RangeError.
 */
export function createBezier(controlPoints: readonly Vec3[]): BezierCurve {
  requireFinitePoints(controlPoints, 'controlPoints');
  switch (controlPoints.length) {
    case 0:
      throw new RangeError('a Bézier curve needs at least one control point');
    case 1:
      return createConstantBezier(controlPoints[0] as Vec3);
    case 2:
      return createLinearBezier(controlPoints[0] as Vec3, controlPoints[1] as Vec3);
    case 3:
      return quadratic(
        controlPoints[0] as Vec3,
        controlPoints[1] as Vec3,
        controlPoints[2] as Vec3,
      );
    case 4:
      return cubic(
        controlPoints[0] as Vec3,
        controlPoints[1] as Vec3,
        controlPoints[2] as Vec3,
        controlPoints[3] as Vec3,
      );
    default:
      return createGeneralBezier(controlPoints.slice());
  }
}

/** The cubic Bézier B₀B₁B₂B₃ in Bernstein form (three.js CubicBezierCurve3's expression). */
export function createCubicBezier(p0: Vec3, p1: Vec3, p2: Vec3, p3: Vec3): BezierCurve {
  requireFinitePoints([p0, p1, p2, p3], 'controlPoints');
  return cubic(p0, p1, p2, p3);
}

/** The quadratic Bézier B₀B₁B₂ in Bernstein form (three.js QuadraticBezierCurve3's expression). */
export function createQuadraticBezier(p0: Vec3, p1: Vec3, p2: Vec3): BezierCurve {
  requireFinitePoints([p0, p1, p2], 'controlPoints');
  return quadratic(p0, p1, p2);
}

function createConstantBezier(p: Vec3): BezierCurve {
  return {
    kind: 'Bézier (degree 0)',
    controlPoints: [p],
    degree: 0,
    breakpoints: [0, 1],
    point: (u) => (checkedParameter(u), p),
    firstDerivative: (u) => (checkedParameter(u), ZERO),
    secondDerivative: (u) => (checkedParameter(u), ZERO),
  };
}

function createLinearBezier(p0: Vec3, p1: Vec3): BezierCurve {
  const d: Vec3 = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
  return {
    kind: 'linear Bézier',
    controlPoints: [p0, p1],
    degree: 1,
    breakpoints: [0, 1],
    point(u) {
      const t = checkedParameter(u);
      const k = 1 - t;
      return [k * p0[0] + t * p1[0], k * p0[1] + t * p1[1], k * p0[2] + t * p1[2]];
    },
    firstDerivative: (u) => (checkedParameter(u), d),
    secondDerivative: (u) => (checkedParameter(u), ZERO),
  };
}

function quadratic(p0: Vec3, p1: Vec3, p2: Vec3): BezierCurve {
  // P′(u) = 2(1 − u)(B₁ − B₀) + 2u(B₂ − B₁), P″ = 2(B₂ − 2B₁ + B₀), constant.
  const a: Vec3 = [2 * (p1[0] - p0[0]), 2 * (p1[1] - p0[1]), 2 * (p1[2] - p0[2])];
  const b: Vec3 = [2 * (p2[0] - p1[0]), 2 * (p2[1] - p1[1]), 2 * (p2[2] - p1[2])];
  const second: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  return {
    kind: 'quadratic Bézier',
    controlPoints: [p0, p1, p2],
    degree: 2,
    breakpoints: [0, 1],
    point(u) {
      const t = checkedParameter(u);
      const k = 1 - t;
      const w0 = k * k;
      const w1 = 2 * k * t;
      const w2 = t * t;
      return [
        w0 * p0[0] + w1 * p1[0] + w2 * p2[0],
        w0 * p0[1] + w1 * p1[1] + w2 * p2[1],
        w0 * p0[2] + w1 * p1[2] + w2 * p2[2],
      ];
    },
    firstDerivative(u) {
      const t = checkedParameter(u);
      const k = 1 - t;
      return [k * a[0] + t * b[0], k * a[1] + t * b[1], k * a[2] + t * b[2]];
    },
    secondDerivative: (u) => (checkedParameter(u), second),
  };
}

function cubic(p0: Vec3, p1: Vec3, p2: Vec3, p3: Vec3): BezierCurve {
  // Hodograph control points 3(Bᵢ₊₁ − Bᵢ) and second differences 6(Bᵢ₊₂ − 2Bᵢ₊₁ + Bᵢ).
  const d0: Vec3 = [3 * (p1[0] - p0[0]), 3 * (p1[1] - p0[1]), 3 * (p1[2] - p0[2])];
  const d1: Vec3 = [3 * (p2[0] - p1[0]), 3 * (p2[1] - p1[1]), 3 * (p2[2] - p1[2])];
  const d2: Vec3 = [3 * (p3[0] - p2[0]), 3 * (p3[1] - p2[1]), 3 * (p3[2] - p2[2])];
  const e0: Vec3 = [2 * (d1[0] - d0[0]), 2 * (d1[1] - d0[1]), 2 * (d1[2] - d0[2])];
  const e1: Vec3 = [2 * (d2[0] - d1[0]), 2 * (d2[1] - d1[1]), 2 * (d2[2] - d1[2])];
  return {
    kind: 'cubic Bézier',
    controlPoints: [p0, p1, p2, p3],
    degree: 3,
    breakpoints: [0, 1],
    point(u) {
      const t = checkedParameter(u);
      const k = 1 - t;
      const w0 = k * k * k;
      const w1 = 3 * k * k * t;
      const w2 = 3 * k * t * t;
      const w3 = t * t * t;
      return [
        w0 * p0[0] + w1 * p1[0] + w2 * p2[0] + w3 * p3[0],
        w0 * p0[1] + w1 * p1[1] + w2 * p2[1] + w3 * p3[1],
        w0 * p0[2] + w1 * p1[2] + w2 * p2[2] + w3 * p3[2],
      ];
    },
    firstDerivative(u) {
      const t = checkedParameter(u);
      const k = 1 - t;
      const w0 = k * k;
      const w1 = 2 * k * t;
      const w2 = t * t;
      return [
        w0 * d0[0] + w1 * d1[0] + w2 * d2[0],
        w0 * d0[1] + w1 * d1[1] + w2 * d2[1],
        w0 * d0[2] + w1 * d1[2] + w2 * d2[2],
      ];
    },
    secondDerivative(u) {
      const t = checkedParameter(u);
      const k = 1 - t;
      return [k * e0[0] + t * e1[0], k * e0[1] + t * e1[1], k * e0[2] + t * e1[2]];
    },
  };
}

function createGeneralBezier(controlPoints: readonly Vec3[]): BezierCurve {
  const degree = controlPoints.length - 1;
  const flatten = (points: readonly Vec3[]): Float64Array => {
    const flat = new Float64Array(3 * points.length);
    points.forEach((p, i) => flat.set(p, 3 * i));
    return flat;
  };
  const first = hodograph(controlPoints);
  const second = hodograph(first);
  const pointData = flatten(controlPoints);
  const firstData = flatten(first);
  const secondData = flatten(second);
  // One scratch buffer per curve: evaluation copies the data in and runs de Casteljau on it.
  // JavaScript runs one call at a time and de Casteljau does not re-enter, so sharing is safe.
  const work = new Float64Array(pointData.length);
  const evaluate = (data: Float64Array, u: number): Vec3 => {
    if (data.length === 0) return ZERO;
    work.set(data);
    return deCasteljauInPlace(work, data.length / 3, u);
  };
  return {
    kind: `Bézier (degree ${degree})`,
    controlPoints,
    degree,
    breakpoints: [0, 1],
    point: (u) => evaluate(pointData, checkedParameter(u)),
    firstDerivative: (u) => evaluate(firstData, checkedParameter(u)),
    secondDerivative: (u) => evaluate(secondData, checkedParameter(u)),
  };
}
