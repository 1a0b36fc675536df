import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CatmullRomCurve3, Vector3 } from 'three';
import {
  catmullRomTangents,
  createCatmullRom,
  type CatmullRomParametrization,
} from '../../../src/core/curves/catmull-rom';
import { createPiecewiseHermite } from '../../../src/core/curves/hermite';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';
import { interiorSamples, relativeDifference, richardsonDerivative } from './numeric-reference';

// A fixed seed keeps the properties deterministic; change it to explore other cases.
fc.configureGlobal({ seed: 20261215 });

const toThree = (p: Vec3): Vector3 => new Vector3(p[0], p[1], p[2]);
const fromThree = (v: Vector3): Vec3 => [v.x, v.y, v.z];
const parameters = Array.from({ length: 401 }, (_, i) => i / 400);

const threeType = (parametrization: CatmullRomParametrization): string =>
  parametrization === 'uniform' ? 'catmullrom' : parametrization;

const coordinate = fc.double({ min: -20, max: 20, noNaN: true, noDefaultInfinity: true });
const point3 = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;

const sharpTurn: readonly Vec3[] = [
  [0, 0, 0],
  [1, 0.2, 0],
  [2, 0, 0.5],
  [2.1, 0, 3],
  [1, 1, 2],
  [0.5, 3, 1],
  [3, 2, 0],
  [4, 0, 0],
];

function expectAgreement(
  points: readonly Vec3[],
  closed: boolean,
  parametrization: CatmullRomParametrization,
  tension: number,
): void {
  const curve = createCatmullRom(points, { closed, parametrization, tension });
  const peer = new CatmullRomCurve3(
    points.map(toThree),
    closed,
    threeType(parametrization) as 'catmullrom',
    tension,
  );
  for (const u of parameters) {
    const difference = maxAbsDifference(curve.point(u), fromThree(peer.getPoint(u)));
    expect(difference, `u = ${u}`).toBeLessThan(1e-12);
  }
}

describe('Catmull-Rom against three.js CatmullRomCurve3', () => {
  for (const closed of [false, true]) {
    for (const parametrization of ['centripetal', 'chordal'] as const) {
      it(`where the curve is ${parametrization} and ${closed ? 'closed' : 'open'}, getPoint agrees to 1e-12`, () => {
        expectAgreement(sharpTurn, closed, parametrization, 0.5);
      });
    }
    for (const tension of [0, 0.25, 0.5, 0.8, 1.3]) {
      it(`where the curve is uniform with tension ${tension} and ${closed ? 'closed' : 'open'}, getPoint agrees to 1e-12`, () => {
        expectAgreement(sharpTurn, closed, 'uniform', tension);
      });
    }
  }

  it('where the points are random (2 to 9 of them), every type agrees to 1e-12', () => {
    fc.assert(
      fc.property(
        fc.array(point3, { minLength: 2, maxLength: 9 }),
        fc.boolean(),
        fc.constantFrom<CatmullRomParametrization>('uniform', 'centripetal', 'chordal'),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, closed, parametrization, tension) => {
          expectAgreement(points, closed, parametrization, tension);
        },
      ),
      { numRuns: 60 },
    );
  });

  it('where two points repeat, the repeated-point guard matches three.js', () => {
    const repeated: Vec3[] = [
      [0, 0, 0],
      [1, 0, 0],
      [1, 0, 0],
      [2, 1, 0],
      [3, 1, 0],
    ];
    for (const parametrization of ['centripetal', 'chordal'] as const) {
      expectAgreement(repeated, false, parametrization, 0.5);
      expectAgreement(repeated, true, parametrization, 0.5);
    }
  });
});

describe('Catmull-Rom interpolation and derivatives', () => {
  it('where u = i/m, the curve passes through point i', () => {
    for (const parametrization of ['uniform', 'centripetal', 'chordal'] as const) {
      const open = createCatmullRom(sharpTurn, { parametrization });
      sharpTurn.forEach((p, i) => {
        expect(maxAbsDifference(open.point(i / 7), p)).toBeLessThan(1e-14);
      });
      const closed = createCatmullRom(sharpTurn, { parametrization, closed: true });
      expect(maxAbsDifference(closed.point(1), sharpTurn[0] as Vec3)).toBeLessThan(1e-14);
    }
  });

  it('where the uniform tension is ½, the tangent at an inner point is (Pᵢ₊₁ − Pᵢ₋₁)/2 per segment', () => {
    const curve = createCatmullRom(sharpTurn, { parametrization: 'uniform', tension: 0.5 });
    const m = 7;
    const [a, c] = [sharpTurn[2], sharpTurn[4]] as [Vec3, Vec3];
    const expected: Vec3 = [
      (m * (c[0] - a[0])) / 2,
      (m * (c[1] - a[1])) / 2,
      (m * (c[2] - a[2])) / 2,
    ];
    expect(maxAbsDifference(curve.firstDerivative(3 / m), expected)).toBeLessThan(1e-12);
  });

  it('where P′ and P″ are compared with Richardson differences inside segments, they agree', () => {
    for (const parametrization of ['uniform', 'centripetal', 'chordal'] as const) {
      for (const closed of [false, true]) {
        const curve = createCatmullRom(sharpTurn, { parametrization, closed, tension: 0.4 });
        const m = curve.segments.length;
        for (let i = 0; i < m; i++) {
          for (const u of interiorSamples((i + 0.05) / m, (i + 0.95) / m, 3)) {
            const h = 0.002;
            const first = richardsonDerivative((v) => curve.point(v), u, h);
            const second = richardsonDerivative((v) => curve.firstDerivative(v), u, h);
            expect(relativeDifference(curve.firstDerivative(u), first)).toBeLessThan(1e-8);
            expect(relativeDifference(curve.secondDerivative(u), second)).toBeLessThan(1e-8);
          }
        }
      }
    }
  });

  it('where a curve is closed, it is C¹ at the seam (same P and P′ at u = 0 and u = 1)', () => {
    for (const parametrization of ['uniform', 'centripetal', 'chordal'] as const) {
      const curve = createCatmullRom(sharpTurn, { parametrization, closed: true });
      expect(maxAbsDifference(curve.point(0), curve.point(1))).toBeLessThan(1e-13);
      if (parametrization === 'uniform') {
        expect(relativeDifference(curve.firstDerivative(0), curve.firstDerivative(1))).toBeLessThan(
          1e-12,
        );
      }
    }
  });

  it('where the Hermite curve is given Catmull-Rom tangents, it is the uniform Catmull-Rom curve', () => {
    for (const closed of [false, true]) {
      const tangents = catmullRomTangents(sharpTurn, closed, 0.3);
      const hermite = createPiecewiseHermite(sharpTurn, tangents, closed);
      const catmullRom = createCatmullRom(sharpTurn, {
        closed,
        parametrization: 'uniform',
        tension: 0.3,
      });
      for (const u of parameters) {
        expect(maxAbsDifference(hermite.point(u), catmullRom.point(u))).toBeLessThan(1e-13);
      }
    }
  });
});

describe('Catmull-Rom invariants', () => {
  it('where the points are rotated and translated, the curve moves with them', () => {
    const angle = 0.7;
    const [c, s] = [Math.cos(angle), Math.sin(angle)];
    const move = (p: Vec3): Vec3 => [c * p[0] - s * p[2] + 1, p[1] - 2, s * p[0] + c * p[2] + 3];
    fc.assert(
      fc.property(
        fc.array(point3, { minLength: 2, maxLength: 7 }),
        fc.constantFrom<CatmullRomParametrization>('uniform', 'centripetal', 'chordal'),
        fc.boolean(),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, parametrization, closed, u) => {
          // Rigid motions keep distances, so every parametrization is invariant (the repeated-point
          // guard included).
          const moved = createCatmullRom(points.map(move), { parametrization, closed }).point(u);
          const expected = move(createCatmullRom(points, { parametrization, closed }).point(u));
          expect(maxAbsDifference(moved, expected)).toBeLessThan(1e-9);
        },
      ),
    );
  });
});

describe('uniform Catmull-Rom affine invariance', () => {
  it('where the points go through any affine map, the uniform curve goes with them', () => {
    // Uniform tangents are linear in the points, so the curve commutes with every affine map;
    // centripetal and chordal depend on distances and only commute with rigid motions (above).
    const transform = (p: Vec3): Vec3 => [
      1.5 * p[0] - 0.4 * p[1] + 2,
      0.3 * p[0] + 2 * p[2] - 1,
      -p[1] + 0.7 * p[2] + 4,
    ];
    fc.assert(
      fc.property(
        fc.array(point3, { minLength: 2, maxLength: 7 }),
        fc.boolean(),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, closed, tension, u) => {
          const options = { parametrization: 'uniform', closed, tension } as const;
          const moved = createCatmullRom(points.map(transform), options).point(u);
          const expected = transform(createCatmullRom(points, options).point(u));
          expect(maxAbsDifference(moved, expected)).toBeLessThan(1e-9);
        },
      ),
    );
  });
});

describe('Catmull-Rom degenerate input', () => {
  it('where there are two points, every parametrization gives the straight segment', () => {
    for (const parametrization of ['uniform', 'centripetal', 'chordal'] as const) {
      const curve = createCatmullRom(
        [
          [0, 0, 0],
          [2, 0, 0],
        ],
        { parametrization },
      );
      for (const u of parameters) {
        const p = curve.point(u);
        expect(Math.abs(p[1]) + Math.abs(p[2])).toBe(0);
        expect(p[0]).toBeGreaterThanOrEqual(0);
        expect(p[0]).toBeLessThanOrEqual(2);
      }
    }
  });

  it('where all points are equal, the curve is that point with zero derivatives', () => {
    const p: Vec3 = [1, 1, 1];
    for (const parametrization of ['uniform', 'centripetal', 'chordal'] as const) {
      const curve = createCatmullRom([p, p, p, p], { parametrization });
      expect(curve.point(0.6)).toEqual(p);
      expect(curve.firstDerivative(0.6)).toEqual([0, 0, 0]);
    }
    const single = createCatmullRom([p]);
    expect(single.point(0.2)).toEqual(p);
    expect(single.firstDerivative(0.2)).toEqual([0, 0, 0]);
  });

  it('where input is empty or not finite, a RangeError is raised', () => {
    expect(() => createCatmullRom([])).toThrow(RangeError);
    expect(() => createCatmullRom([[0, 0, NaN]])).toThrow(RangeError);
    expect(() => createCatmullRom(sharpTurn, { tension: Infinity })).toThrow(RangeError);
  });
});
