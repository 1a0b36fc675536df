import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  blendingWeights,
  evaluateMatrixForm,
  matrixForm,
  powerCoefficients,
  segmentGeometry,
  type Geometry,
} from '../../../src/core/curves/matrix-form';
import { createSpline } from '../../../src/core/curves/spline';
import { createPiecewiseHermite } from '../../../src/core/curves/hermite';
import { createCubicBezier } from '../../../src/core/curves/bezier';
import { createHermiteSegment } from '../../../src/core/curves/hermite';
import { catmullRomTangents, createCatmullRom } from '../../../src/core/curves/catmull-rom';
import { createBSpline } from '../../../src/core/curves/bspline';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';
import { interiorSamples } from './numeric-reference';

// A fixed seed keeps the properties deterministic; change it to explore other cases.
fc.configureGlobal({ seed: 20261215 });

const coordinate = fc.double({ min: -20, max: 20, noNaN: true, noDefaultInfinity: true });
const point3 = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;
const geometry = fc.tuple(point3, point3, point3, point3) as fc.Arbitrary<Geometry>;
const unit = fc.double({ min: 0, max: 1, noNaN: true });

const path: readonly Vec3[] = [
  [0, 0, 0],
  [1, 2, 0],
  [2, 2, 1],
  [3, 0, 1],
  [4, -1, 0],
  [5, 1, 2],
];

describe('matrix form P(u) = Uᵀ M B equals the direct evaluation', () => {
  it('where the family is Bézier, it equals the cubic Bézier of B', () => {
    fc.assert(
      fc.property(geometry, unit, (b, u) => {
        const direct = createCubicBezier(...b).point(u);
        expect(
          maxAbsDifference(evaluateMatrixForm(matrixForm('bezier'), b, u), direct),
        ).toBeLessThan(1e-12);
      }),
    );
  });

  it('where the family is Hermite, it equals the Hermite segment of [P₀, P₁, T₀, T₁]', () => {
    fc.assert(
      fc.property(geometry, unit, (b, u) => {
        const direct = createHermiteSegment(b[0], b[1], b[2], b[3]).point(u);
        expect(
          maxAbsDifference(evaluateMatrixForm(matrixForm('hermite'), b, u), direct),
        ).toBeLessThan(1e-12);
      }),
    );
  });

  it('where the family is Catmull-Rom with tension τ, it equals the inner segments of the spline', () => {
    for (const tension of [0, 0.25, 0.5, 0.9]) {
      const curve = createCatmullRom(path, { parametrization: 'uniform', tension });
      const form = matrixForm('catmull-rom', tension);
      const m = path.length - 1;
      for (let i = 1; i + 2 < path.length; i++) {
        const b = path.slice(i - 1, i + 3) as unknown as Geometry;
        for (const s of interiorSamples(0, 1, 7)) {
          const direct = curve.point((i + s) / m);
          expect(maxAbsDifference(evaluateMatrixForm(form, b, s), direct)).toBeLessThan(1e-13);
        }
        const coefficients = powerCoefficients(form, b);
        const segment = curve.segments[i];
        for (const key of ['a', 'b', 'c', 'd'] as const) {
          expect(maxAbsDifference(coefficients[key], segment?.[key] as Vec3)).toBeLessThan(1e-14);
        }
      }
    }
  });

  it('where the family is the uniform B-spline, it equals each span of the order-4 B-spline', () => {
    const curve = createBSpline(path, 4);
    const form = matrixForm('uniform-bspline');
    const spans = path.length - 3;
    for (let i = 0; i < spans; i++) {
      const b = path.slice(i, i + 4) as unknown as Geometry;
      for (const s of interiorSamples(0, 1, 7)) {
        expect(
          maxAbsDifference(evaluateMatrixForm(form, b, s), curve.point((i + s) / spans)),
        ).toBeLessThan(1e-13);
      }
    }
  });
});

describe('segmentGeometry: B for a segment of a drawn curve', () => {
  const check = (
    family: 'bezier' | 'hermite' | 'catmull-rom' | 'uniform-bspline',
    curve: { point(u: number): Vec3; breakpoints: readonly number[] },
    points: readonly Vec3[],
    closed: boolean,
    tension = 0.5,
  ): void => {
    const m = curve.breakpoints.length - 1;
    const form = matrixForm(family, tension);
    for (let i = 0; i < m; i++) {
      const b = segmentGeometry(family, points, i, { closed, tension });
      expect(b).not.toBeNull();
      for (const s of interiorSamples(0, 1, 5)) {
        const direct = curve.point((i + s) / m);
        expect(maxAbsDifference(evaluateMatrixForm(form, b as Geometry, s), direct)).toBeLessThan(
          1e-12,
        );
      }
    }
    expect(segmentGeometry(family, points, m, { closed })).toBeNull();
  };

  it('where the curve is a piecewise cubic Bézier, B is its four control points', () => {
    const spec = { type: 'bezier', bezier: { mode: 'piecewise-cubic' } } as const;
    check('bezier', createSpline({ ...spec, points: path.slice(0, 4) }), path.slice(0, 4), false);
    const seven = [...path, [6, 0, 0] as Vec3];
    check('bezier', createSpline({ ...spec, points: seven }), seven, false);
    check('bezier', createSpline({ ...spec, points: path, closed: true }), path, true);
  });

  it('where the curve is Hermite or uniform Catmull-Rom, open or closed, every segment matches', () => {
    for (const closed of [false, true]) {
      for (const tension of [0.2, 0.5]) {
        const curve = createCatmullRom(path, { parametrization: 'uniform', tension, closed });
        check('catmull-rom', curve, path, closed, tension);
        const hermite = createPiecewiseHermite(
          path,
          catmullRomTangents(path, closed, tension),
          closed,
        );
        check('hermite', hermite, path, closed, tension);
      }
    }
  });

  it('where the curve is a uniform cubic B-spline, open or closed, every span matches', () => {
    for (const closed of [false, true]) {
      check('uniform-bspline', createBSpline(path, 4, { closed }), path, closed);
    }
  });

  it('where the segment does not exist, the geometry is null', () => {
    expect(segmentGeometry('uniform-bspline', path.slice(0, 3), 0)).toBeNull();
    expect(segmentGeometry('catmull-rom', path.slice(0, 1), 0)).toBeNull();
    expect(segmentGeometry('bezier', path, -1)).toBeNull();
    expect(segmentGeometry('hermite', path, 0.5)).toBeNull();
  });
});

describe('matrix form as data', () => {
  it('where the blending weights of the point families are summed, they are a partition of unity', () => {
    for (const form of [
      matrixForm('bezier'),
      matrixForm('catmull-rom', 0.7),
      matrixForm('uniform-bspline'),
    ]) {
      for (const u of interiorSamples(0, 1, 11)) {
        const [w0, w1, w2, w3] = blendingWeights(form, u);
        expect(w0 + w1 + w2 + w3).toBeCloseTo(1, 14);
      }
    }
    for (const u of interiorSamples(0, 1, 11)) {
      const [p0, p1] = blendingWeights(matrixForm('hermite'), u);
      expect(p0 + p1).toBeCloseTo(1, 14);
    }
  });

  it('where τ = ½, the Catmull-Rom matrix is the classic ½[−1 3 −3 1; 2 −5 4 −1; −1 0 1 0; 0 2 0 0]', () => {
    const form = matrixForm('catmull-rom', 0.5);
    const classic = [
      [-1, 3, -3, 1],
      [2, -5, 4, -1],
      [-1, 0, 1, 0],
      [0, 2, 0, 0],
    ].map((row) => row.map((v) => v / 2));
    expect(form.entries).toEqual(classic);
    expect(form.columnLabels).toEqual(['Pᵢ₋₁', 'Pᵢ', 'Pᵢ₊₁', 'Pᵢ₊₂']);
  });

  it('where the family is the uniform B-spline, the display factor is 1/6 and the rows are labelled by powers', () => {
    const form = matrixForm('uniform-bspline');
    expect(form.factor).toBe(1 / 6);
    expect(form.factorLabel).toBe('1/6');
    expect(form.rowLabels).toEqual(['u³', 'u²', 'u', '1']);
  });

  it('where the tension or u is not finite, a RangeError is raised', () => {
    expect(() => matrixForm('catmull-rom', NaN)).toThrow(RangeError);
    const b: Geometry = [
      [0, 0, 0],
      [1, 0, 0],
      [2, 0, 0],
      [3, 0, 0],
    ];
    expect(() => evaluateMatrixForm(matrixForm('bezier'), b, NaN)).toThrow(RangeError);
  });
});
