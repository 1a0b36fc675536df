import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CubicBezierCurve3, QuadraticBezierCurve3, Vector3 } from 'three';
import {
  bernstein,
  createBezier,
  createCubicBezier,
  createQuadraticBezier,
  deCasteljau,
  hodograph,
  splitBezier,
} from '../../../src/core/curves/bezier';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';
import { interiorSamples, relativeDifference, richardsonDerivative } from './numeric-reference';

// A fixed seed keeps the properties deterministic; change it to explore other cases.
fc.configureGlobal({ seed: 20261215 });

const toThree = (p: Vec3): Vector3 => new Vector3(p[0], p[1], p[2]);
const fromThree = (v: Vector3): Vec3 => [v.x, v.y, v.z];
const parameters = Array.from({ length: 101 }, (_, i) => i / 100);

const coordinate = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const point3 = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;

const cuspCubic: readonly Vec3[] = [
  [0, 0, 0],
  [1, 1, 0],
  [0, 1, 0],
  [1, 0, 0],
];

describe('cubic Bézier against three.js CubicBezierCurve3', () => {
  it('where the points are the cusp cubic, getPoint agrees to 1e-12 at 101 parameters', () => {
    const curve = createCubicBezier(...(cuspCubic as [Vec3, Vec3, Vec3, Vec3]));
    const peer = new CubicBezierCurve3(...cuspCubic.map(toThree));
    for (const u of parameters) {
      expect(maxAbsDifference(curve.point(u), fromThree(peer.getPoint(u)))).toBeLessThan(1e-12);
    }
  });

  it('where the control points are random, getPoint agrees to 1e-12', () => {
    fc.assert(
      fc.property(fc.array(point3, { minLength: 4, maxLength: 4 }), (points) => {
        const curve = createBezier(points);
        const peer = new CubicBezierCurve3(...points.map(toThree));
        for (const u of parameters) {
          expect(maxAbsDifference(curve.point(u), fromThree(peer.getPoint(u)))).toBeLessThan(1e-12);
        }
      }),
      { numRuns: 50 },
    );
  });
});

describe('quadratic Bézier against three.js QuadraticBezierCurve3', () => {
  it('where the control points are random, getPoint agrees to 1e-12', () => {
    fc.assert(
      fc.property(fc.array(point3, { minLength: 3, maxLength: 3 }), (points) => {
        const curve = createQuadraticBezier(...(points as [Vec3, Vec3, Vec3]));
        const peer = new QuadraticBezierCurve3(...points.map(toThree));
        for (const u of parameters) {
          expect(maxAbsDifference(curve.point(u), fromThree(peer.getPoint(u)))).toBeLessThan(1e-12);
        }
      }),
      { numRuns: 50 },
    );
  });
});

describe('de Casteljau and Bernstein', () => {
  it('where the degree is 0 to 9, de Casteljau equals the Bernstein sum', () => {
    fc.assert(
      fc.property(
        fc.array(point3, { minLength: 1, maxLength: 10 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, u) => {
          const degree = points.length - 1;
          const sum: [number, number, number] = [0, 0, 0];
          points.forEach((p, i) => {
            const b = bernstein(degree, i, u);
            sum[0] += b * p[0];
            sum[1] += b * p[1];
            sum[2] += b * p[2];
          });
          expect(maxAbsDifference(deCasteljau(points, u), sum)).toBeLessThan(1e-11);
          expect(maxAbsDifference(createBezier(points).point(u), sum)).toBeLessThan(1e-11);
        },
      ),
    );
  });

  it('where the fast paths and the general algorithm evaluate one cubic, they agree', () => {
    const general = (u: number) => deCasteljau(cuspCubic, u);
    const fast = createBezier(cuspCubic);
    for (const u of parameters) {
      expect(maxAbsDifference(fast.point(u), general(u))).toBeLessThan(1e-15);
    }
  });

  it('where the Bernstein polynomials of degree 5 are summed, they are a partition of unity', () => {
    for (const u of parameters) {
      let sum = 0;
      for (let i = 0; i <= 5; i++) sum += bernstein(5, i, u);
      expect(sum).toBeCloseTo(1, 14);
    }
    expect(bernstein(5, -1, 0.3)).toBe(0);
    expect(bernstein(5, 6, 0.3)).toBe(0);
  });
});

describe('Bézier derivatives', () => {
  it('where the cusp cubic is differentiated, P′(½) = 0 and P′ matches the closed form', () => {
    const curve = createBezier(cuspCubic);
    expect(maxAbsDifference(curve.firstDerivative(0.5), [0, 0, 0])).toBeLessThan(1e-15);
    // P′(0) = 3(B₁ − B₀), P′(1) = 3(B₃ − B₂), P″(0) = 6(B₂ − 2B₁ + B₀).
    expect(curve.firstDerivative(0)).toEqual([3, 3, 0]);
    expect(curve.firstDerivative(1)).toEqual([3, -3, 0]);
    expect(curve.secondDerivative(0)).toEqual([-12, -6, 0]);
  });

  it('where the degree is 1 to 7, P′ and P″ match Richardson-extrapolated differences', () => {
    fc.assert(
      fc.property(fc.array(point3, { minLength: 2, maxLength: 8 }), (points) => {
        const curve = createBezier(points);
        for (const u of interiorSamples(0.05, 0.95, 9)) {
          const first = richardsonDerivative((v) => curve.point(v), u);
          const second = richardsonDerivative((v) => curve.firstDerivative(v), u);
          expect(relativeDifference(curve.firstDerivative(u), first)).toBeLessThan(1e-8);
          expect(relativeDifference(curve.secondDerivative(u), second)).toBeLessThan(1e-8);
        }
      }),
      { numRuns: 40 },
    );
  });

  it('where the hodograph of a degree-n curve is taken, it has n points n(Bᵢ₊₁ − Bᵢ)', () => {
    expect(hodograph(cuspCubic)).toEqual([
      [3, 3, 0],
      [-3, 0, 0],
      [3, -3, 0],
    ]);
  });
});

describe('Bézier invariants', () => {
  it('where the control points are moved by an affine map, the curve moves with them', () => {
    const matrix = [
      [0.3, -1.2, 2],
      [1.1, 0.4, -0.5],
      [-0.7, 0.9, 1.3],
    ];
    const offset: Vec3 = [5, -3, 2];
    const transform = (p: Vec3): Vec3 => {
      const [r0, r1, r2] = matrix as [number[], number[], number[]];
      return [
        (r0[0] as number) * p[0] + (r0[1] as number) * p[1] + (r0[2] as number) * p[2] + offset[0],
        (r1[0] as number) * p[0] + (r1[1] as number) * p[1] + (r1[2] as number) * p[2] + offset[1],
        (r2[0] as number) * p[0] + (r2[1] as number) * p[1] + (r2[2] as number) * p[2] + offset[2],
      ];
    };
    fc.assert(
      fc.property(
        fc.array(point3, { minLength: 1, maxLength: 8 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, u) => {
          const moved = createBezier(points.map(transform)).point(u);
          const expected = transform(createBezier(points).point(u));
          expect(maxAbsDifference(moved, expected)).toBeLessThan(1e-9);
        },
      ),
    );
  });

  it('where a curve is evaluated, every point lies in the convex hull of its control points', () => {
    // The hull is the intersection of the half-spaces {x : x·d ≤ maxᵢ Bᵢ·d} over all directions
    // d, so a point outside it is caught by some direction; the property draws random ones.
    const direction = point3.filter(([x, y, z]) => x * x + y * y + z * z > 1e-6);
    fc.assert(
      fc.property(
        fc.array(point3, { minLength: 1, maxLength: 9 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.array(direction, { minLength: 8, maxLength: 8 }),
        (points, u, directions) => {
          const p = createBezier(points).point(u);
          for (const d of directions) {
            const along = (q: Vec3): number => q[0] * d[0] + q[1] * d[1] + q[2] * d[2];
            const bound = Math.max(...points.map(along));
            expect(along(p)).toBeLessThanOrEqual(bound + 1e-9 * (1 + Math.abs(bound)));
          }
        },
      ),
    );
  });

  it('where a curve is split at u, the halves reproduce it on [0, u] and [u, 1]', () => {
    const [left, right] = splitBezier(cuspCubic, 0.3);
    const whole = createBezier(cuspCubic);
    for (const v of parameters) {
      expect(maxAbsDifference(createBezier(left).point(v), whole.point(0.3 * v))).toBeLessThan(
        1e-15,
      );
      expect(
        maxAbsDifference(createBezier(right).point(v), whole.point(0.3 + 0.7 * v)),
      ).toBeLessThan(1e-15);
    }
  });
});

describe('Bézier degenerate input', () => {
  it('where all control points are equal, the curve is that point with zero derivatives', () => {
    const p: Vec3 = [1, 2, 3];
    for (const count of [1, 2, 3, 4, 6]) {
      const curve = createBezier(Array.from({ length: count }, () => p));
      // Bernstein weights sum to 1 only to round-off, hence a few ulps rather than equality.
      expect(maxAbsDifference(curve.point(0.37), p)).toBeLessThan(1e-15 * 4);
      expect(maxAbsDifference(curve.firstDerivative(0.37), [0, 0, 0])).toBe(0);
      expect(maxAbsDifference(curve.secondDerivative(0.37), [0, 0, 0])).toBe(0);
    }
  });

  it('where two control points are given, the curve is the segment between them', () => {
    const curve = createBezier([
      [0, 0, 0],
      [2, 4, 6],
    ]);
    expect(curve.kind).toBe('linear Bézier');
    expect(curve.point(0.25)).toEqual([0.5, 1, 1.5]);
    expect(curve.firstDerivative(0.9)).toEqual([2, 4, 6]);
  });

  it('where u is outside [0, 1] it is clamped, and NaN raises a RangeError', () => {
    const curve = createBezier(cuspCubic);
    expect(curve.point(-1)).toEqual([0, 0, 0]);
    expect(curve.point(Infinity)).toEqual([1, 0, 0]);
    expect(() => curve.point(NaN)).toThrow(RangeError);
    expect(() => curve.firstDerivative(NaN)).toThrow(RangeError);
  });

  it('where a control point is NaN or Infinity, or there are none, a RangeError is raised', () => {
    expect(() => createBezier([])).toThrow(RangeError);
    expect(() =>
      createBezier([
        [0, 0, 0],
        [NaN, 0, 0],
      ]),
    ).toThrow(RangeError);
    expect(() => createCubicBezier([0, 0, 0], [1, 1, 1], [Infinity, 0, 0], [1, 0, 0])).toThrow(
      RangeError,
    );
  });
});
