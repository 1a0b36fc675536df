import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  createHermiteSegment,
  createPiecewiseHermite,
  hermiteBasis,
} from '../../../src/core/curves/hermite';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';
import { interiorSamples, relativeDifference, richardsonDerivative } from './numeric-reference';

// A fixed seed keeps the properties deterministic; change it to explore other cases.
fc.configureGlobal({ seed: 20261215 });

const coordinate = fc.double({ min: -20, max: 20, noNaN: true, noDefaultInfinity: true });
const point3 = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;

describe('Hermite basis', () => {
  it('where s is 0 or 1, the basis selects the end point and the tangents vanish', () => {
    expect(hermiteBasis(0)).toEqual([1, 0, 0, 0]);
    expect(hermiteBasis(1)).toEqual([0, 1, 0, 0]);
  });

  it('where the position weights are summed, they are a partition of unity', () => {
    for (const s of interiorSamples(0, 1, 20)) {
      const [h00, h01] = hermiteBasis(s);
      expect(h00 + h01).toBeCloseTo(1, 15);
    }
  });
});

describe('Hermite segment', () => {
  it('where the segment is evaluated at its ends, it interpolates the points and the tangents', () => {
    fc.assert(
      fc.property(point3, point3, point3, point3, (p0, p1, t0, t1) => {
        const curve = createHermiteSegment(p0, p1, t0, t1);
        expect(maxAbsDifference(curve.point(0), p0)).toBeLessThan(1e-13);
        expect(maxAbsDifference(curve.point(1), p1)).toBeLessThan(1e-12);
        expect(maxAbsDifference(curve.firstDerivative(0), t0)).toBeLessThan(1e-13);
        expect(maxAbsDifference(curve.firstDerivative(1), t1)).toBeLessThan(1e-12);
      }),
    );
  });

  it('where the segment is the basis-weighted sum, both forms agree', () => {
    const [p0, p1, t0, t1]: Vec3[] = [
      [0, 0, 0],
      [3, 1, 0],
      [1, 4, 0],
      [2, -3, 1],
    ];
    const curve = createHermiteSegment(p0 as Vec3, p1 as Vec3, t0 as Vec3, t1 as Vec3);
    for (const s of interiorSamples(0, 1, 17)) {
      const [a, b, c, d] = hermiteBasis(s);
      const expected: Vec3 = [0, 1, 2].map(
        (k) =>
          a * (p0 as Vec3)[k]! + b * (p1 as Vec3)[k]! + c * (t0 as Vec3)[k]! + d * (t1 as Vec3)[k]!,
      ) as unknown as Vec3;
      expect(maxAbsDifference(curve.point(s), expected)).toBeLessThan(1e-14);
    }
  });

  it('where the tangents are one third of the chord, the segment is the straight line at constant speed', () => {
    const p0: Vec3 = [1, 2, 3];
    const p1: Vec3 = [4, 6, 3];
    const chord: Vec3 = [3, 4, 0];
    const curve = createHermiteSegment(p0, p1, chord, chord);
    for (const s of interiorSamples(0, 1, 9)) {
      expect(maxAbsDifference(curve.point(s), [1 + 3 * s, 2 + 4 * s, 3])).toBeLessThan(1e-14);
      expect(maxAbsDifference(curve.secondDerivative(s), [0, 0, 0])).toBeLessThan(1e-13);
    }
  });
});

describe('piecewise Hermite', () => {
  const points: Vec3[] = [
    [0, 0, 0],
    [1, 1, 0],
    [2, 0, 1],
    [3, 2, 1],
  ];
  const tangents: Vec3[] = [
    [1, 0, 0],
    [0, 1, 1],
    [1, -1, 0],
    [2, 0, 0],
  ];

  it('where u = i/m, the curve passes through Pᵢ with global tangent m·Tᵢ', () => {
    for (const closed of [false, true]) {
      const curve = createPiecewiseHermite(points, tangents, closed);
      const m = closed ? 4 : 3;
      points.forEach((p, i) => {
        expect(maxAbsDifference(curve.point(i / m), p)).toBeLessThan(1e-14);
        const t = tangents[i] as Vec3;
        expect(
          maxAbsDifference(curve.firstDerivative(i / m), [m * t[0], m * t[1], m * t[2]]),
        ).toBeLessThan(1e-13);
      });
      if (closed) expect(maxAbsDifference(curve.point(1), points[0] as Vec3)).toBeLessThan(1e-14);
    }
  });

  it('where the curve crosses a joint, P and P′ are continuous from both sides', () => {
    const curve = createPiecewiseHermite(points, tangents);
    for (const joint of [1 / 3, 2 / 3]) {
      const before = joint - 1e-12;
      expect(maxAbsDifference(curve.point(before), curve.point(joint))).toBeLessThan(1e-10);
      expect(
        maxAbsDifference(curve.firstDerivative(before), curve.firstDerivative(joint)),
      ).toBeLessThan(1e-9);
    }
  });

  it('where P′ and P″ are compared with Richardson differences inside segments, they agree', () => {
    const curve = createPiecewiseHermite(points, tangents, true);
    for (let i = 0; i < 4; i++) {
      for (const u of interiorSamples((i + 0.05) / 4, (i + 0.95) / 4, 4)) {
        const first = richardsonDerivative((v) => curve.point(v), u, 0.005);
        const second = richardsonDerivative((v) => curve.firstDerivative(v), u, 0.005);
        expect(relativeDifference(curve.firstDerivative(u), first)).toBeLessThan(1e-9);
        expect(relativeDifference(curve.secondDerivative(u), second)).toBeLessThan(1e-9);
      }
    }
  });

  it('where there is one point, the curve is constant', () => {
    const curve = createPiecewiseHermite([[5, 5, 5]], [[1, 0, 0]]);
    expect(curve.point(0.5)).toEqual([5, 5, 5]);
    expect(curve.firstDerivative(0.5)).toEqual([0, 0, 0]);
  });

  it('where the tangent count differs from the point count or a value is not finite, a RangeError is raised', () => {
    expect(() => createPiecewiseHermite(points, tangents.slice(1))).toThrow(RangeError);
    expect(() => createPiecewiseHermite([], [])).toThrow(RangeError);
    expect(() => createHermiteSegment([0, 0, 0], [1, 1, 1], [NaN, 0, 0], [0, 0, 0])).toThrow(
      RangeError,
    );
  });
});
