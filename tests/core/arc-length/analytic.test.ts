import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { QuadraticBezierCurve3, Vector3 } from 'three';
import { adaptiveGaussArcLength } from '../../../src/core/arc-length/adaptive-gauss';
import {
  cubicBezierPowerBasis,
  cubicSpeedQuartic,
  evaluateSpeedQuartic,
  lineSegmentArcLength,
  quadraticBezierArcLength,
} from '../../../src/core/arc-length/analytic';
import { createCubicBezier, createQuadraticBezier } from '../../../src/core/curves/bezier';
import type { Parameter } from '../../../src/core/units';
import type { Vec3 } from '../../../src/core/vector';
import { CUSP_POINTS, GENTLE_POINTS, QUADRATIC_POINTS } from './fixtures';

const u = (x: number) => x as Parameter;
// Scene coordinates to a micrometre in a 10 m box (subnormal doubles are no scene's concern).
const coordinate = fc.integer({ min: -10_000_000, max: 10_000_000 }).map((k) => k / 1e6);
const point = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;

describe('lineSegmentArcLength', () => {
  it('is the distance between the end points', () => {
    expect(lineSegmentArcLength([1, 2, 3], [4, 6, 3]).value).toBe(5);
    expect(lineSegmentArcLength([1, 2, 3], [1, 2, 3]).value).toBe(0);
  });
});

describe('quadraticBezierArcLength', () => {
  it('agrees with adaptive Gauss on the fixture quadratic, over [0, 1] and sub-intervals', () => {
    const curve = createQuadraticBezier(...QUADRATIC_POINTS);
    for (const [a, b] of [
      [0, 1],
      [0.1, 0.45],
      [0.7, 0.2],
    ] as const) {
      const closed = quadraticBezierArcLength(...QUADRATIC_POINTS, u(a), u(b)).value;
      expect(closed).toBeCloseTo(adaptiveGaussArcLength(curve, u(a), u(b)).value, 13);
    }
  });

  it('agrees with three.js QuadraticBezierCurve3 at a very fine subdivision (the peer)', () => {
    const three = new QuadraticBezierCurve3(...QUADRATIC_POINTS.map((p) => new Vector3(...p)));
    three.arcLengthDivisions = 20000;
    // Chords fall short by O(N⁻²) ≈ 1e-9 of the length here.
    expect(quadraticBezierArcLength(...QUADRATIC_POINTS).value).toBeCloseTo(three.getLength(), 7);
  });

  it('agrees with adaptive Gauss for random control points (fast-check)', () => {
    fc.assert(
      fc.property(point, point, point, (p0, p1, p2) => {
        const curve = createQuadraticBezier(p0, p1, p2);
        const closed = quadraticBezierArcLength(p0, p1, p2).value;
        const numeric = adaptiveGaussArcLength(curve, u(0), u(1)).value;
        expect(Math.abs(closed - numeric)).toBeLessThanOrEqual(1e-11 * (1 + numeric));
      }),
      { numRuns: 200, seed: 20261215 },
    );
  });

  it('handles collinear control points (Δ = 0), also when P₁ lies beyond P₂ and the curve doubles back', () => {
    // P(u) runs 0 → 4/3 → 1 along x: it turns at u = 2/3, where P′ = 0.
    const p0: Vec3 = [0, 0, 0];
    const p1: Vec3 = [2, 0, 0];
    const p2: Vec3 = [1, 0, 0];
    const curve = createQuadraticBezier(p0, p1, p2);
    expect(quadraticBezierArcLength(p0, p1, p2).value).toBeCloseTo(4 / 3 + 1 / 3, 14);
    expect(quadraticBezierArcLength(p0, p1, p2).value).toBeCloseTo(
      adaptiveGaussArcLength(curve, u(0), u(1)).value,
      13,
    );
  });

  it('handles a uniform-speed quadratic (P₁ the midpoint) and nearly uniform ones', () => {
    expect(quadraticBezierArcLength([0, 0, 0], [1, 1, 0], [2, 2, 0]).value).toBeCloseTo(
      2 * Math.SQRT2,
      14,
    );
    const p1: Vec3 = [1, 1 + 1e-6, 0];
    const curve = createQuadraticBezier([0, 0, 0], p1, [2, 2, 0]);
    expect(quadraticBezierArcLength([0, 0, 0], p1, [2, 2, 0]).value).toBeCloseTo(
      adaptiveGaussArcLength(curve, u(0), u(1)).value,
      14,
    );
  });

  it('rejects non-finite points and parameters with a RangeError', () => {
    expect(() => quadraticBezierArcLength([0, 0, NaN], [1, 1, 0], [2, 0, 0])).toThrow(RangeError);
    expect(() => quadraticBezierArcLength([0, 0, 0], [1, 1, 0], [2, 0, 0], u(Infinity))).toThrow(
      RangeError,
    );
  });
});

describe('cubicSpeedQuartic', () => {
  it('is |P′(u)|² of the cubic Bézier at every u (fast-check)', () => {
    fc.assert(
      fc.property(
        point,
        point,
        point,
        point,
        fc.double({ min: 0, max: 1, noNaN: true }),
        (p0, p1, p2, p3, x) => {
          const [a, b, c] = cubicBezierPowerBasis(p0, p1, p2, p3);
          const q = cubicSpeedQuartic(a, b, c);
          const d = createCubicBezier(p0, p1, p2, p3).firstDerivative(x);
          const squared = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
          expect(Math.abs(evaluateSpeedQuartic(q, x) - squared)).toBeLessThanOrEqual(
            1e-9 * (1 + squared),
          );
        },
      ),
      { numRuns: 300, seed: 20261215 },
    );
  });

  it('has the power basis of P(u) = Uᵀ M B: P(u) = a u³ + b u² + c u + d', () => {
    const [a, b, c, d] = cubicBezierPowerBasis(...GENTLE_POINTS);
    const curve = createCubicBezier(...GENTLE_POINTS);
    for (const x of [0, 0.3, 1]) {
      const p = curve.point(x);
      for (let i = 0; i < 3; i++) {
        expect(((a[i]! * x + b[i]!) * x + c[i]!) * x + d[i]!).toBeCloseTo(p[i]!, 14);
      }
    }
  });

  it('vanishes with a double root at the cusp u = ½ of the cusp cubic', () => {
    const [a, b, c] = cubicBezierPowerBasis(...CUSP_POINTS);
    const q = cubicSpeedQuartic(a, b, c);
    expect(evaluateSpeedQuartic(q, 0.5)).toBeCloseTo(0, 14);
    // Derivative of the quartic at ½ is 0 too: 4A u³ + 3B u² + 2C u + D.
    expect(4 * q.A * 0.125 + 3 * q.B * 0.25 + 2 * q.C * 0.5 + q.D).toBeCloseTo(0, 13);
  });
});
