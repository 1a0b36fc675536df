import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CatmullRomCurve3, CubicBezierCurve3, Vector3 } from 'three';
import {
  createSpline,
  hermiteTangentsOf,
  type SplineDescription,
} from '../../../src/core/curves/spline';
import { createCatmullRom } from '../../../src/core/curves/catmull-rom';
import { createBSpline } from '../../../src/core/curves/bspline';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';
import type { CurveSpec } from '../../../src/sim/scene';
import { interiorSamples, relativeDifference, richardsonDerivative } from './numeric-reference';

// A fixed seed keeps the properties deterministic; change it to explore other cases.
fc.configureGlobal({ seed: 20261215 });

const toThree = (p: Vec3): Vector3 => new Vector3(p[0], p[1], p[2]);
const fromThree = (v: Vector3): Vec3 => [v.x, v.y, v.z];
const parameters = Array.from({ length: 101 }, (_, i) => i / 100);

const seven: readonly Vec3[] = [
  [0, 0, 0],
  [1, 2, 0],
  [2, 2, 1],
  [3, 0, 1],
  [4, -1, 0],
  [5, 1, 2],
  [6, 0, 0],
];

const base = {
  points: seven,
  tangents: [],
  closed: false,
  catmullRom: { parametrization: 'centripetal', tension: 0.5 },
  bspline: { order: 4, clamped: true },
  bezier: { mode: 'single' },
} as const;

describe('createSpline: each type', () => {
  it('where the scene model’s CurveSpec is passed, it is accepted as a description', () => {
    const spec: CurveSpec = { id: 'c1', name: 'path', type: 'catmull-rom', ...base };
    const description: SplineDescription = spec;
    const curve = createSpline(description);
    const peer = new CatmullRomCurve3(seven.map(toThree), false, 'centripetal');
    for (const u of parameters) {
      expect(maxAbsDifference(curve.point(u), fromThree(peer.getPoint(u)))).toBeLessThan(1e-12);
    }
    expect(curve.fallback).toBeNull();
  });

  it('where the type is a piecewise cubic Bézier over 3m + 1 points, each piece is a three.js cubic', () => {
    const curve = createSpline({ ...base, type: 'bezier', bezier: { mode: 'piecewise-cubic' } });
    const pieces = [0, 3].map(
      (start) => new CubicBezierCurve3(...seven.slice(start, start + 4).map(toThree)),
    );
    expect(curve.breakpoints).toEqual([0, 0.5, 1]);
    for (const u of parameters) {
      const piece = u < 0.5 ? 0 : 1;
      const local = u < 0.5 ? 2 * u : 2 * u - 1;
      const expected = fromThree((pieces[piece] as CubicBezierCurve3).getPoint(local));
      expect(maxAbsDifference(curve.point(u), expected)).toBeLessThan(1e-12);
    }
    expect(curve.fallback).toBeNull();
  });

  it('where the piecewise Bézier is differentiated, P′ carries the factor of two pieces', () => {
    const curve = createSpline({ ...base, type: 'bezier', bezier: { mode: 'piecewise-cubic' } });
    for (const u of [...interiorSamples(0.02, 0.48, 4), ...interiorSamples(0.52, 0.98, 4)]) {
      const first = richardsonDerivative((v) => curve.point(v), u, 0.005);
      const second = richardsonDerivative((v) => curve.firstDerivative(v), u, 0.005);
      expect(relativeDifference(curve.firstDerivative(u), first)).toBeLessThan(1e-9);
      expect(relativeDifference(curve.secondDerivative(u), second)).toBeLessThan(1e-9);
    }
  });

  it('where the type is a closed single Bézier, it ends at its first point', () => {
    const curve = createSpline({ ...base, type: 'bezier', closed: true });
    expect(maxAbsDifference(curve.point(1), seven[0] as Vec3)).toBeLessThan(1e-14);
    expect(curve.kind).toContain('closed');
  });

  it('where the type is bspline, the curve is the B-spline of that order and clamping', () => {
    for (const clamped of [false, true]) {
      for (const closed of [false, true]) {
        const curve = createSpline({
          ...base,
          type: 'bspline',
          closed,
          bspline: { order: 3, clamped },
        });
        const direct = createBSpline(seven, 3, { clamped, closed });
        for (const u of parameters) expect(curve.point(u)).toEqual(direct.point(u));
      }
    }
  });

  it('where the type is hermite without tangents, it is the uniform Catmull-Rom with the tension', () => {
    const curve = createSpline({
      ...base,
      type: 'hermite',
      catmullRom: { parametrization: 'uniform', tension: 0.35 },
    });
    const catmullRom = createCatmullRom(seven, { parametrization: 'uniform', tension: 0.35 });
    for (const u of parameters) {
      expect(maxAbsDifference(curve.point(u), catmullRom.point(u))).toBeLessThan(1e-13);
    }
    expect(curve.fallback).toMatch(/no tangents/);
  });

  it('where the type is hermite with some tangents missing, the given ones are kept', () => {
    const curve = createSpline({ ...base, type: 'hermite', tangents: [[5, 0, 0]] });
    expect(maxAbsDifference(curve.firstDerivative(0), [30, 0, 0])).toBeLessThan(1e-12);
    expect(curve.fallback).toMatch(/1 tangents for 7 points/);
  });

  it('hermiteTangentsOf gives the tangents the curve is drawn with: written back, the curve is the same', () => {
    const description: SplineDescription = {
      ...base,
      type: 'hermite',
      tangents: [[5, 0, 0]],
      catmullRom: { parametrization: 'uniform', tension: 0.35 },
    };
    const tangents = hermiteTangentsOf(description);
    expect(tangents).toHaveLength(seven.length);
    expect(tangents[0]).toEqual([5, 0, 0]);
    // Interior: τ(Pᵢ₊₁ − Pᵢ₋₁), and P′ at the i-th knot of the 6 segments is 6 Tᵢ.
    const curve = createSpline(description);
    for (let i = 1; i < seven.length - 1; i++) {
      const next = seven[i + 1] as Vec3;
      const previous = seven[i - 1] as Vec3;
      const expected: Vec3 = [0, 1, 2].map((k) => 0.35 * (next[k]! - previous[k]!)) as never;
      expect(maxAbsDifference(tangents[i] as Vec3, expected)).toBeLessThan(1e-15);
      const derivative = curve.firstDerivative(i / 6 + 1e-12);
      expect(maxAbsDifference(derivative, expected.map((x) => 6 * x) as never)).toBeLessThan(1e-9);
    }
    const written = createSpline({ ...description, tangents });
    for (const u of parameters) {
      expect(maxAbsDifference(written.point(u), curve.point(u))).toBeLessThan(1e-15);
    }
    // Extra tangents are dropped.
    const extra = hermiteTangentsOf({ ...description, tangents: [...tangents, [9, 9, 9]] });
    expect(extra).toEqual(tangents);
  });

  it('where the type is polyline, it is the polygon through the points', () => {
    const curve = createSpline({ ...base, type: 'polyline', closed: true });
    seven.forEach((p, i) => expect(maxAbsDifference(curve.point(i / 7), p)).toBeLessThan(1e-15));
  });
});

describe('createSpline: degenerate input', () => {
  const types = ['polyline', 'bezier', 'hermite', 'catmull-rom', 'bspline'] as const;

  it('where there are no points, every type gives the constant curve at the origin', () => {
    for (const type of types) {
      const curve = createSpline({ ...base, type, points: [] });
      expect(curve.point(0.5)).toEqual([0, 0, 0]);
      expect(curve.firstDerivative(0.5)).toEqual([0, 0, 0]);
      expect(curve.fallback).not.toBeNull();
    }
  });

  it('where there is one point, every type gives the constant curve at it', () => {
    for (const type of types) {
      for (const closed of [false, true]) {
        const curve = createSpline({ ...base, type, closed, points: [[1, 2, 3]] });
        expect(curve.point(0.3)).toEqual([1, 2, 3]);
        expect(curve.secondDerivative(0.3)).toEqual([0, 0, 0]);
      }
    }
  });

  it('where there are two points, every type (cubic families included) gives the straight segment', () => {
    const ends: Vec3[] = [
      [0, 0, 0],
      [3, 0, 0],
    ];
    for (const type of types) {
      for (const mode of ['single', 'piecewise-cubic'] as const) {
        const curve = createSpline({ ...base, type, points: ends, bezier: { mode } });
        expect(maxAbsDifference(curve.point(0), ends[0] as Vec3)).toBeLessThan(1e-15);
        expect(maxAbsDifference(curve.point(1), ends[1] as Vec3)).toBeLessThan(1e-15);
        for (const u of parameters) {
          const p = curve.point(u);
          expect(Math.abs(p[1]) + Math.abs(p[2])).toBe(0);
        }
      }
    }
  });

  it('where all points are equal, every type gives that point with zero speed', () => {
    const p: Vec3 = [4, 4, 4];
    for (const type of types) {
      const curve = createSpline({ ...base, type, points: [p, p, p, p, p] });
      for (const u of [0, 0.3, 1]) {
        expect(maxAbsDifference(curve.point(u), p)).toBeLessThan(1e-14);
        expect(maxAbsDifference(curve.firstDerivative(u), [0, 0, 0])).toBeLessThan(1e-12);
      }
    }
  });

  it('where the B-spline order exceeds the point count, it is lowered to n and reported', () => {
    const three: Vec3[] = seven.slice(0, 3);
    const curve = createSpline({
      ...base,
      type: 'bspline',
      points: three,
      bspline: { order: 5, clamped: true },
    });
    const direct = createBSpline(three, 3, { clamped: true });
    for (const u of parameters) expect(curve.point(u)).toEqual(direct.point(u));
    expect(curve.fallback).toMatch(/order 3 is used/);
    const low = createSpline({ ...base, type: 'bspline', bspline: { order: 1, clamped: false } });
    expect(low.fallback).toMatch(/order 2 is used/);
  });

  it('where the piecewise Bézier has 3m + 2 or 3m + 3 points, the last piece is linear or quadratic', () => {
    const five = createSpline({
      ...base,
      type: 'bezier',
      points: seven.slice(0, 5),
      bezier: { mode: 'piecewise-cubic' },
    });
    expect(five.fallback).toMatch(/linear/);
    expect(maxAbsDifference(five.point(0.75), [3.5, -0.5, 0.5])).toBeLessThan(1e-15);
    const six = createSpline({
      ...base,
      type: 'bezier',
      points: seven.slice(0, 6),
      bezier: { mode: 'piecewise-cubic' },
    });
    expect(six.fallback).toMatch(/quadratic/);
    expect(maxAbsDifference(six.point(1), seven[5] as Vec3)).toBeLessThan(1e-15);
  });

  it('where any number is NaN or infinite, a RangeError names it', () => {
    expect(() => createSpline({ ...base, type: 'polyline', points: [[0, NaN, 0]] })).toThrow(
      /points\[0\]/,
    );
    expect(() => createSpline({ ...base, type: 'hermite', tangents: [[Infinity, 0, 0]] })).toThrow(
      /tangents\[0\]/,
    );
    expect(() =>
      createSpline({
        ...base,
        type: 'catmull-rom',
        catmullRom: { parametrization: 'uniform', tension: NaN },
      }),
    ).toThrow(RangeError);
    expect(() =>
      createSpline({ ...base, type: 'bspline', bspline: { order: Infinity, clamped: true } }),
    ).toThrow(RangeError);
  });

  it('where random short lists are given to random types, no drawable description throws', () => {
    const coordinate = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });
    const point3 = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;
    fc.assert(
      fc.property(
        fc.constantFrom(...types),
        fc.array(point3, { maxLength: 6 }),
        fc.boolean(),
        fc.integer({ min: -3, max: 9 }),
        fc.constantFrom('single', 'piecewise-cubic' as const),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (type, points, closed, order, mode, u) => {
          const curve = createSpline({
            ...base,
            type,
            points,
            closed,
            bspline: { order, clamped: closed },
            bezier: { mode },
          });
          const values = [
            ...curve.point(u),
            ...curve.firstDerivative(u),
            ...curve.secondDerivative(u),
          ];
          for (const v of values) expect(Number.isFinite(v)).toBe(true);
        },
      ),
    );
  });
});
