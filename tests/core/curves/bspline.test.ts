import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createBSpline } from '../../../src/core/curves/bspline';
import { createBezier } from '../../../src/core/curves/bezier';
import { basisRow } from '../../../src/core/curves/bspline-basis';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';
import { interiorSamples, relativeDifference, richardsonDerivative } from './numeric-reference';

// A fixed seed keeps the properties deterministic; change it to explore other cases.
fc.configureGlobal({ seed: 20261215 });

const coordinate = fc.double({ min: -50, max: 50, noNaN: true, noDefaultInfinity: true });
const point3 = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;
const controlPolygon = fc
  .integer({ min: 2, max: 6 })
  .chain((order) =>
    fc.tuple(fc.constant(order), fc.array(point3, { minLength: order, maxLength: order + 6 })),
  );
const unit = fc.double({ min: 0, max: 1, noNaN: true });

const zigzag: readonly Vec3[] = [
  [0, 0, 0],
  [1, 2, 0],
  [2, -1, 1],
  [3, 2, -1],
  [4, 0, 0],
  [5, 3, 2],
];

describe('clamped B-spline', () => {
  it('where the curve is clamped, it interpolates the first and last control points', () => {
    fc.assert(
      fc.property(controlPolygon, ([order, points]) => {
        const curve = createBSpline(points, order, { clamped: true });
        expect(maxAbsDifference(curve.point(0), points[0] as Vec3)).toBeLessThan(1e-12);
        expect(maxAbsDifference(curve.point(1), points[points.length - 1] as Vec3)).toBeLessThan(
          1e-12,
        );
      }),
    );
  });

  it('where the curve is clamped, its end tangents follow the end legs of the polygon', () => {
    // P′(0) = (k − 1)/(t_k − t_1) (B₁ − B₀) with t_k − t_1 = 1/(n − k + 1).
    const order = 4;
    const curve = createBSpline(zigzag, order, { clamped: true });
    const spans = zigzag.length - order + 1;
    const leg: Vec3 = [1, 2, 0];
    const expected: Vec3 = [
      (order - 1) * spans * leg[0],
      (order - 1) * spans * leg[1],
      (order - 1) * spans * leg[2],
    ];
    expect(maxAbsDifference(curve.firstDerivative(0), expected)).toBeLessThan(1e-12);
  });

  it('where n = k, the clamped B-spline is the Bézier curve of the same points', () => {
    fc.assert(
      fc.property(fc.array(point3, { minLength: 2, maxLength: 7 }), unit, (points, u) => {
        const spline = createBSpline(points, points.length, { clamped: true });
        const bezier = createBezier(points);
        expect(maxAbsDifference(spline.point(u), bezier.point(u))).toBeLessThan(1e-10);
        expect(
          relativeDifference(spline.firstDerivative(u), bezier.firstDerivative(u)),
        ).toBeLessThan(1e-10);
        expect(
          relativeDifference(spline.secondDerivative(u), bezier.secondDerivative(u)),
        ).toBeLessThan(1e-9);
      }),
    );
  });
});

describe('uniform B-spline', () => {
  it('where the order is 4, a span starts at (Bᵢ + 4Bᵢ₊₁ + Bᵢ₊₂)/6 (the closed form)', () => {
    const curve = createBSpline(zigzag, 4);
    const spans = zigzag.length - 3;
    for (let i = 0; i <= spans; i++) {
      const [a, b, c] = [zigzag[i], zigzag[i + 1], zigzag[i + 2]] as [Vec3, Vec3, Vec3];
      const expected: Vec3 = [
        (a[0] + 4 * b[0] + c[0]) / 6,
        (a[1] + 4 * b[1] + c[1]) / 6,
        (a[2] + 4 * b[2] + c[2]) / 6,
      ];
      expect(maxAbsDifference(curve.point(i / spans), expected)).toBeLessThan(1e-14);
    }
    expect(curve.breakpoints).toEqual([0, 1 / 3, 2 / 3, 1]);
  });

  it('where the order is 2, the uniform B-spline is the control polygon', () => {
    const curve = createBSpline(zigzag, 2);
    zigzag.forEach((p, i) => {
      expect(maxAbsDifference(curve.point(i / 5), p)).toBeLessThan(1e-14);
    });
  });

  it('where one control point moves, only the k spans it supports change (local control)', () => {
    const order = 3;
    const moved = zigzag.map((p, i) => (i === 1 ? ([p[0], p[1] + 10, p[2]] as Vec3) : p));
    const before = createBSpline(zigzag, order);
    const after = createBSpline(moved, order);
    const spans = zigzag.length - order + 1;
    // B₁ supports N₁,₃ on [t₁, t₄), i.e. spans 0 and 1 of the domain (span index = first − k + 1).
    for (const u of interiorSamples(0, 1, 40)) {
      const span = Math.floor(u * spans);
      const changed = maxAbsDifference(before.point(u), after.point(u)) > 0;
      expect(changed).toBe(span <= 1);
    }
  });
});

describe('closed B-spline', () => {
  it('where the curve is closed, it returns to its start with the same derivatives', () => {
    fc.assert(
      fc.property(controlPolygon, ([order, points]) => {
        const curve = createBSpline(points, order, { closed: true });
        expect(maxAbsDifference(curve.point(0), curve.point(1))).toBeLessThan(1e-9);
        if (order >= 3) {
          expect(
            relativeDifference(curve.firstDerivative(0), curve.firstDerivative(1)),
          ).toBeLessThan(1e-9);
        }
        if (order >= 4) {
          expect(
            relativeDifference(curve.secondDerivative(0), curve.secondDerivative(1)),
          ).toBeLessThan(1e-9);
        }
        expect(curve.breakpoints.length).toBe(points.length + 1);
      }),
    );
  });
});

describe('B-spline derivatives and invariants', () => {
  it('where de Boor evaluates the curve, it equals the definition Σ Bᵢ Nᵢ,ₖ(u) and its derivatives', () => {
    fc.assert(
      fc.property(controlPolygon, fc.boolean(), unit, ([order, points], clamped, u) => {
        const curve = createBSpline(points, order, { clamped });
        const sum = (derivative: number): Vec3 => {
          const row = basisRow(curve.knots, order, u, derivative);
          const total: [number, number, number] = [0, 0, 0];
          row.forEach((n, i) => {
            const p = points[i] as Vec3;
            total[0] += n * p[0];
            total[1] += n * p[1];
            total[2] += n * p[2];
          });
          return total;
        };
        expect(relativeDifference(curve.point(u), sum(0))).toBeLessThan(1e-12);
        expect(relativeDifference(curve.firstDerivative(u), sum(1))).toBeLessThan(1e-11);
        expect(relativeDifference(curve.secondDerivative(u), sum(2))).toBeLessThan(1e-10);
      }),
    );
  });

  it('where P′ and P″ are compared with Richardson differences inside the spans, they agree', () => {
    for (const clamped of [false, true]) {
      for (let order = 2; order <= 5; order++) {
        const curve = createBSpline(zigzag, order, { clamped });
        const spans = zigzag.length - order + 1;
        for (let span = 0; span < spans; span++) {
          for (const u of interiorSamples(span / spans + 0.02, (span + 1) / spans - 0.02, 3)) {
            const h = 0.004;
            const first = richardsonDerivative((v) => curve.point(v), u, h);
            const second = richardsonDerivative((v) => curve.firstDerivative(v), u, h);
            expect(relativeDifference(curve.firstDerivative(u), first)).toBeLessThan(1e-8);
            expect(relativeDifference(curve.secondDerivative(u), second)).toBeLessThan(1e-7);
          }
        }
      }
    }
  });

  it('where the control points are moved by an affine map, the curve moves with them', () => {
    const transform = (p: Vec3): Vec3 => [
      2 * p[0] - p[1] + 3,
      0.5 * p[1] + p[2] - 1,
      -p[0] + 0.25 * p[2] + 7,
    ];
    fc.assert(
      fc.property(controlPolygon, fc.boolean(), unit, ([order, points], clamped, u) => {
        const moved = createBSpline(points.map(transform), order, { clamped }).point(u);
        const expected = transform(createBSpline(points, order, { clamped }).point(u));
        expect(maxAbsDifference(moved, expected)).toBeLessThan(1e-9);
      }),
    );
  });

  it('where a point is evaluated, it lies in the convex hull of the span’s k control points', () => {
    // The hull is the intersection of the half-planes {x : x·d ≤ maxᵢ Bᵢ·d} over all directions d,
    // so a point outside it is caught by some direction; the property draws random ones.
    const direction = fc
      .tuple(coordinate, coordinate, coordinate)
      .filter(([x, y, z]) => x * x + y * y + z * z > 1e-6);
    fc.assert(
      fc.property(
        controlPolygon,
        fc.boolean(),
        unit,
        fc.array(direction, { minLength: 8, maxLength: 8 }),
        ([order, points], clamped, u, directions) => {
          const curve = createBSpline(points, order, { clamped });
          const spans = points.length - order + 1;
          const span = Math.min(Math.floor(u * spans), spans - 1);
          const local = points.slice(span, span + order);
          const p = curve.point(u);
          for (const d of directions) {
            const along = (q: Vec3): number => q[0] * d[0] + q[1] * d[1] + q[2] * d[2];
            const bound = Math.max(...local.map(along));
            expect(along(p)).toBeLessThanOrEqual(bound + 1e-9 * (1 + Math.abs(bound)));
          }
        },
      ),
    );
  });
});

describe('B-spline degenerate input', () => {
  it('where all control points are equal, the curve is that point with zero derivatives', () => {
    const p: Vec3 = [2, -1, 4];
    const curve = createBSpline([p, p, p, p, p], 4, { clamped: true });
    expect(maxAbsDifference(curve.point(0.3), p)).toBeLessThan(1e-14);
    expect(maxAbsDifference(curve.firstDerivative(0.3), [0, 0, 0])).toBeLessThan(1e-12);
    expect(maxAbsDifference(curve.secondDerivative(0.3), [0, 0, 0])).toBeLessThan(1e-11);
  });

  it('where the order is outside 2 … n or not finite input, a RangeError is raised', () => {
    expect(() => createBSpline(zigzag, 1)).toThrow(RangeError);
    expect(() => createBSpline(zigzag, 7)).toThrow(RangeError);
    expect(() => createBSpline(zigzag, 3.5)).toThrow(RangeError);
    expect(() =>
      createBSpline(
        [
          [0, 0, 0],
          [Infinity, 0, 0],
        ],
        2,
      ),
    ).toThrow(RangeError);
    expect(() => createBSpline(zigzag, 3).point(NaN)).toThrow(RangeError);
  });
});
