import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CubicBezierCurve3, Vector3 } from 'three';
import { adaptiveGaussArcLength } from '../../../src/core/arc-length/adaptive-gauss';
import { quadraticBezierArcLength } from '../../../src/core/arc-length/analytic';
import { bisectionParameter } from '../../../src/core/arc-length/bisection';
import { createArcLengthParametrization } from '../../../src/core/arc-length/parametrization';
import { createCubicBezier, splitBezier } from '../../../src/core/curves/bezier';
import { createCatmullRom } from '../../../src/core/curves/catmull-rom';
import type { Curve } from '../../../src/core/curves/curve';
import { createHelix } from '../../../src/core/curves/helix';
import { createPolyline } from '../../../src/core/curves/polyline';
import { createSpline } from '../../../src/core/curves/spline';
import type { ArcLength, Parameter } from '../../../src/core/units';
import type { Vec3 } from '../../../src/core/vector';
import {
  CUSP_LENGTH,
  CUSP_POINTS,
  GENTLE_POINTS,
  QUADRATIC_POINTS,
  SHARP_TURN_POINTS,
  cubicPolynomial,
  cuspCubic,
  cuspThirdCubic,
  gentleCubic,
  quadratic,
  transformed,
} from './fixtures';

const s = (x: number) => x as ArcLength;
const u = (x: number) => x as Parameter;

/** Max |u(s) − reference u(s)| over equally spaced s, the reference by bisection on adaptive Gauss. */
function maxParameterError(curve: Curve, samples = 24): number {
  const p = createArcLengthParametrization(curve);
  let worst = 0;
  for (let k = 0; k <= samples; k++) {
    const target = ((k + 0.37) / (samples + 1)) * p.length;
    const reference = bisectionParameter(curve, s(target));
    if (!reference.ok) throw new Error('reference failed');
    worst = Math.max(worst, Math.abs(p.parameterAtArcLength(s(target)) - reference.value));
  }
  return worst;
}

describe('createArcLengthParametrization: closed forms', () => {
  it('measures the quadratic Bézier to its closed form', () => {
    const p = createArcLengthParametrization(quadratic());
    const exact = quadraticBezierArcLength(...QUADRATIC_POINTS).value;
    expect(Math.abs(p.length - exact) / exact).toBeLessThan(1e-13);
    for (const x of [0.1, 0.5, 0.9]) {
      const partial = quadraticBezierArcLength(...QUADRATIC_POINTS, u(0), u(x)).value;
      // s(u) inside a cell is the model's: within |P′| × the u bound of the exact value.
      expect(p.arcLengthAt(u(x))).toBeCloseTo(partial, 10);
    }
  });

  it('measures a helix to t·√(r² + c²) and maps s to u linearly (constant speed)', () => {
    const helix = createHelix(2, 0.4, 1.25);
    const p = createArcLengthParametrization(helix);
    const exact = 2 * Math.PI * 1.25 * Math.hypot(2, 0.4);
    expect(Math.abs(p.length - exact) / exact).toBeLessThan(1e-13);
    for (const x of [0, 0.2, 0.77, 1]) {
      expect(p.parameterAtArcLength(s(x * exact))).toBeCloseTo(x, 12);
    }
  });

  it('measures the cusp cubic to 2√2 − 1 and puts s(½) at √2 − ½', () => {
    const p = createArcLengthParametrization(cuspCubic());
    expect(Math.abs(p.length - CUSP_LENGTH) / CUSP_LENGTH).toBeLessThan(1e-13);
    expect(p.arcLengthAt(u(0.5))).toBeCloseTo(Math.SQRT2 - 0.5, 13);
    expect(p.cuspCells).toBeGreaterThan(0);
    // At the cusp s − s_c ≈ ½|P″|(u − ½)²: an s that rounds by δ moves u by √(2δ/|P″|) ≈ 1e-8.
    expect(Math.abs(p.parameterAtArcLength(s(Math.SQRT2 - 0.5)) - 0.5)).toBeLessThan(1e-7);
  });
});

describe('createArcLengthParametrization: u(s) within the stated bound', () => {
  const curves: [string, () => Curve][] = [
    ['gentle cubic', gentleCubic],
    ['cusp cubic at ½', cuspCubic],
    ['cusp cubic at ⅓', cuspThirdCubic],
    ['quadratic', quadratic],
    [
      'centripetal Catmull-Rom with a sharp turn',
      () => createCatmullRom(SHARP_TURN_POINTS.slice(0, 7)),
    ],
  ];
  for (const [name, make] of curves) {
    it(`${name}: |u(s) − reference| ≤ 1e-10`, () => {
      expect(maxParameterError(make())).toBeLessThan(1e-10);
    });
  }

  it('agrees with three.js getUtoTmapping to three’s own error (the peer)', () => {
    const three = new CubicBezierCurve3(...GENTLE_POINTS.map((p) => new Vector3(...p)));
    three.arcLengthDivisions = 2000;
    const p = createArcLengthParametrization(gentleCubic());
    for (const f of [0.1, 0.35, 0.6, 0.95]) {
      expect(
        Math.abs(p.parameterAtArcLength(s(f * p.length)) - three.getUtoTmapping(f, 0)),
      ).toBeLessThan(1e-6);
    }
  });

  it('agrees with a cubic polynomial written out by hand (an independent curve)', () => {
    const polynomial = cubicPolynomial([1, -2, 0.5], [0, 3, -1], [2, 0, 1], [0, 0, 0]);
    const p = createArcLengthParametrization(polynomial);
    expect(p.length).toBeCloseTo(adaptiveGaussArcLength(polynomial, u(0), u(1)).value, 12);
    expect(maxParameterError(polynomial)).toBeLessThan(1e-10);
  });
});

describe('createArcLengthParametrization: invariants (fast-check)', () => {
  const coordinate = fc.integer({ min: -4000, max: 4000 }).map((k) => k / 1000);
  const point = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;
  const cubicPoints = fc.tuple(point, point, point, point);
  const fraction = fc.double({ min: 0, max: 1, noNaN: true });

  it('s(u) is monotone (to rounding)', () => {
    fc.assert(
      fc.property(cubicPoints, fraction, fraction, (points, x, y) => {
        const p = createArcLengthParametrization(createCubicBezier(...points));
        const [lo, hi] = x <= y ? [x, y] : [y, x];
        expect(p.arcLengthAt(u(hi))).toBeGreaterThanOrEqual(
          p.arcLengthAt(u(lo)) - 1e-15 * p.length,
        );
      }),
      { numRuns: 60, seed: 1397707847 },
    );
  });

  it('u(s(u)) = u within the bound wherever the curve moves (|P′| not ~0)', () => {
    fc.assert(
      fc.property(cubicPoints, fraction, (points, x) => {
        const curve = createCubicBezier(...points);
        const p = createArcLengthParametrization(curve);
        const d = curve.firstDerivative(x);
        const speed = Math.hypot(...d);
        // Near a stationary point u is ill-conditioned in s (δu = δs/|P′|): skip those.
        fc.pre(speed > 1e-3 * Math.max(p.length, 1e-9));
        expect(Math.abs(p.parameterAtArcLength(p.arcLengthAt(u(x))) - x)).toBeLessThan(1e-10);
      }),
      { numRuns: 60, seed: 20261215 },
    );
  });

  it('length is additive over a split (de Casteljau halves)', () => {
    fc.assert(
      fc.property(cubicPoints, fc.double({ min: 0.05, max: 0.95, noNaN: true }), (points, x) => {
        const [left, right] = splitBezier(points, x);
        const whole = createArcLengthParametrization(createCubicBezier(...points)).length;
        const parts =
          createArcLengthParametrization(createCubicBezier(...(left as [Vec3, Vec3, Vec3, Vec3])))
            .length +
          createArcLengthParametrization(createCubicBezier(...(right as [Vec3, Vec3, Vec3, Vec3])))
            .length;
        expect(Math.abs(parts - whole)).toBeLessThanOrEqual(1e-12 * (1 + whole));
      }),
      { numRuns: 40, seed: 20261215 },
    );
  });

  it('is invariant under rotation and translation, and scales linearly', () => {
    const vector = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;
    fc.assert(
      fc.property(
        vector,
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        vector,
        fraction,
        (axis, angle, k, shift, x) => {
          const base = createArcLengthParametrization(gentleCubic());
          const moved = createArcLengthParametrization(
            transformed(gentleCubic(), axis, angle, 1, shift),
          );
          const scaled = createArcLengthParametrization(
            transformed(gentleCubic(), axis, angle, k, shift),
          );
          expect(moved.length).toBeCloseTo(base.length, 12);
          expect(scaled.length / base.length).toBeCloseTo(k, 11);
          const target = x * base.length;
          expect(moved.parameterAtArcLength(s(target))).toBeCloseTo(
            base.parameterAtArcLength(s(target)),
            10,
          );
          expect(scaled.parameterAtArcLength(s(k * target))).toBeCloseTo(
            base.parameterAtArcLength(s(target)),
            10,
          );
        },
      ),
      { numRuns: 30, seed: 20261215 },
    );
  });
});

describe('createArcLengthParametrization: degenerate input', () => {
  it('all control points equal: length 0, u(s) = 0 for every s, the point is that point', () => {
    const point: Vec3 = [1, 2, 3];
    const p = createArcLengthParametrization(createCubicBezier(point, point, point, point));
    expect(p.length).toBe(0);
    expect(p.cells).toBe(0);
    for (const x of [0, 1, -5]) expect(p.parameterAtArcLength(s(x))).toBe(0);
    expect(p.arcLengthAt(u(0.7))).toBe(0);
    expect(p.pointAtArcLength(s(0.3))).toEqual(point);
  });

  it('a curve of no point, one point or all points equal: length 0, built at once', () => {
    for (const points of [
      [],
      [[1, 2, 3]],
      [
        [2, 2, 2],
        [2, 2, 2],
        [2, 2, 2],
      ],
    ] as const) {
      const p = createArcLengthParametrization(createSpline({ type: 'catmull-rom', points }));
      expect(p.length).toBe(0);
      expect(p.parameterAtArcLength(s(5))).toBe(0);
      expect(p.arcLengthAt(u(0.7))).toBe(0);
      expect(p.pointAtArcLength(s(0))).toEqual(points[0] ?? [0, 0, 0]);
      // Only the first pass: no cell of zero speed is refined (the budget is 20,000).
      expect(p.evaluations.firstDerivatives).toBeLessThan(100);
    }
  });

  it('a piecewise Bézier whose first cubic is four equal points: that piece is skipped exactly', () => {
    // Second piece: the gentle cubic on u ∈ [½, 1], so u(s) = ½ + ½ u_gentle(s).
    const curve = createSpline({
      type: 'bezier',
      bezier: { mode: 'piecewise-cubic' },
      points: [[0, 0, 0], [0, 0, 0], [0, 0, 0], ...GENTLE_POINTS],
    });
    const gentle = gentleCubic();
    const p = createArcLengthParametrization(curve);
    const exact = adaptiveGaussArcLength(gentle, u(0), u(1), { tolerance: 1e-15 }).value;
    expect(Math.abs(p.length - exact)).toBeLessThanOrEqual(1e-14 * exact);
    expect(p.evaluations.firstDerivatives).toBeLessThan(400);
    for (const fraction of [0, 0.1, 0.37, 0.5, 0.83, 1]) {
      const reference = bisectionParameter(gentle, s(fraction * exact));
      if (!reference.ok) throw new Error('reference failed');
      const got = p.parameterAtArcLength(s(fraction * exact));
      expect(Math.abs(got - (0.5 + 0.5 * reference.value))).toBeLessThanOrEqual(1e-11);
    }
    // On the stationary piece s(u) = 0.
    expect(p.arcLengthAt(u(0.25))).toBe(0);
  });

  it('a piecewise Bézier of a standing piece and a straight one: length 3, u(s) linear', () => {
    const p = createArcLengthParametrization(
      createSpline({
        type: 'bezier',
        bezier: { mode: 'piecewise-cubic' },
        points: [
          [0, 0, 0],
          [0, 0, 0],
          [0, 0, 0],
          [0, 0, 0],
          [1, 0, 0],
          [2, 0, 0],
          [3, 0, 0],
        ],
      }),
    );
    expect(Math.abs(p.length - 3)).toBeLessThanOrEqual(3e-15);
    for (const x of [0, 0.4, 1.5, 2.9, 3]) {
      expect(Math.abs(p.parameterAtArcLength(s(x)) - (0.5 + x / 6))).toBeLessThanOrEqual(1e-14);
    }
    expect(p.pointAtArcLength(s(1.5))[0]).toBeCloseTo(1.5, 13);
  });

  it('a straight run: s is proportional to u (to rounding)', () => {
    const line = createPolyline([
      [0, 0, 0],
      [3, 4, 0],
    ]);
    const p = createArcLengthParametrization(line);
    expect(p.curve).toBe(line);
    expect(p.length).toBeCloseTo(5, 12);
    for (const x of [0, 0.25, 0.9, 1]) expect(p.parameterAtArcLength(s(5 * x))).toBeCloseTo(x, 13);
  });

  it('a polyline with a repeated point: the stationary piece is skipped', () => {
    const line = createPolyline([
      [0, 0, 0],
      [1, 0, 0],
      [1, 0, 0],
      [2, 0, 0],
    ]);
    const p = createArcLengthParametrization(line);
    expect(p.length).toBeCloseTo(2, 13);
    expect(p.parameterAtArcLength(s(0.5))).toBeCloseTo(1 / 6, 14);
    expect(p.parameterAtArcLength(s(1.5))).toBeCloseTo(5 / 6, 14);
    expect(p.pointAtArcLength(s(1.5))[0]).toBeCloseTo(1.5, 14);
  });

  it('a polyline through repeated points, first and inside: s(u) stands still on them', () => {
    const line = createPolyline([
      [0, 0, 0],
      [0, 0, 0],
      [1, 0, 0],
      [1, 0, 0],
      [1, 1, 0],
    ]);
    const p = createArcLengthParametrization(line);
    expect(Math.abs(p.length - 2)).toBeLessThanOrEqual(4e-15);
    // Segment 1 (u ∈ [¼, ½]) runs along x, segment 3 (u ∈ [¾, 1]) along y.
    expect(p.parameterAtArcLength(s(0.5))).toBeCloseTo(0.375, 14);
    expect(p.parameterAtArcLength(s(1.5))).toBeCloseTo(0.875, 14);
    expect(p.pointAtArcLength(s(1.5))[1]).toBeCloseTo(0.5, 14);
    expect(p.arcLengthAt(u(0.375))).toBeCloseTo(0.5, 14);
    // On the stationary pieces s(u) is constant: 0 before the first move, 1 at the corner.
    expect(p.arcLengthAt(u(0.1))).toBe(0);
    expect(p.arcLengthAt(u(0.6))).toBeCloseTo(1, 14);
    // u(0) before a standing first piece is where the first moving piece starts.
    expect(p.parameterAtArcLength(s(0))).toBe(0.25);
    expect(p.evaluations.firstDerivatives).toBeLessThan(200);
  });

  it('a cusp inside (⅓): cells split there and u(s) stays monotone across it', () => {
    const p = createArcLengthParametrization(cuspThirdCubic());
    expect(p.cuspCells).toBeGreaterThan(0);
    let previous = -1;
    for (let k = 0; k <= 400; k++) {
      const x = p.parameterAtArcLength(s((k / 400) * p.length));
      expect(x).toBeGreaterThanOrEqual(previous);
      previous = x;
    }
  });

  it('at the cusp itself (a cell boundary, where S′ → 0 too) u(s) is the cusp, whatever the rounding', () => {
    // Scaled and turned copies of the cusp cubic change the rounding of every coefficient; a
    // Newton step taken on a residual and a slope that are both rounding would land anywhere.
    fc.assert(
      fc.property(
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
        fc.tuple(
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: 0.1, max: 1, noNaN: true }),
        ),
        (scale, angle, axis) => {
          const p = createArcLengthParametrization(
            transformed(cuspCubic(), axis, angle, scale, [1, -2, 3]),
          );
          for (const at of [0.25, 0.5, 0.75]) {
            // s of a cell boundary exactly as the table holds it, and half the length.
            expect(Math.abs(p.parameterAtArcLength(p.arcLengthAt(u(at))) - at)).toBeLessThan(1e-6);
          }
          expect(Math.abs(p.parameterAtArcLength(s(0.5 * p.length)) - 0.5)).toBeLessThan(1e-6);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('a cusp inside a first-pass cell is cut before that cell is sampled whole', () => {
    // 4 first-pass cells of 7 Gauss nodes, 5 boundary nodes, the cusp search and the two halves
    // resampled: sampling the cusp cell first, failing and resampling cost 7 more (52).
    const p = createArcLengthParametrization(cuspThirdCubic());
    expect(p.cuspCells).toBe(2);
    expect(p.evaluations.firstDerivatives).toBeLessThanOrEqual(45);
    expect(maxParameterError(cuspThirdCubic())).toBeLessThan(1e-10);
  });

  it('a sharp turn at a knot (speed 0.6 % of its neighbours): cells graded towards it', () => {
    const curve = createCatmullRom(SHARP_TURN_POINTS, { parametrization: 'centripetal' });
    const p = createArcLengthParametrization(curve);
    // Equal parts at every level of refinement took 60 cells here; a third off the slow end, 48.
    expect(p.cells).toBeLessThanOrEqual(50);
    expect(maxParameterError(curve)).toBeLessThan(1e-10);
  });

  it('clamps s outside [0, L] (three.js returns NaN there) and u outside [0, 1]', () => {
    const p = createArcLengthParametrization(gentleCubic());
    expect(p.parameterAtArcLength(s(-1))).toBe(0);
    expect(p.parameterAtArcLength(s(p.length + 10))).toBe(1);
    expect(p.pointAtArcLength(s(1e9))).toEqual(gentleCubic().point(1));
    expect(p.arcLengthAt(u(-3))).toBe(0);
    expect(p.arcLengthAt(u(4))).toBeCloseTo(p.length, 14);
  });

  it('rejects NaN and Infinity with a RangeError', () => {
    const p = createArcLengthParametrization(gentleCubic());
    expect(() => p.parameterAtArcLength(s(NaN))).toThrow(RangeError);
    expect(() => p.pointAtArcLength(s(Infinity))).toThrow(RangeError);
    expect(() => p.arcLengthAt(u(NaN))).toThrow(RangeError);
    expect(() => createArcLengthParametrization(gentleCubic(), { tolerance: NaN })).toThrow(
      RangeError,
    );
    expect(() => createArcLengthParametrization(gentleCubic(), { tolerance: 0 })).toThrow(
      RangeError,
    );
  });

  it('is an immutable value: its fields cannot be reassigned', () => {
    const p = createArcLengthParametrization(cuspCubic());
    expect(Object.isFrozen(p)).toBe(true);
    expect(() => {
      (p as { length: number }).length = 3;
    }).toThrow(TypeError);
  });

  it('reports the build cost, far below three.js’s 201 point evaluations on a cubic', () => {
    const p = createArcLengthParametrization(createCubicBezier(...CUSP_POINTS));
    const total = p.evaluations.firstDerivatives + p.evaluations.secondDerivatives;
    expect(p.evaluations.points).toBe(0);
    expect(total).toBeLessThan(201);
  });
});

describe('a curve so small that its cell model underflows', () => {
  it('answers u(L/2) on a closed Bézier of length 2.6e-23 (a Newton step divided 0 by 0: NaN)', () => {
    const e = 1.4229906597824645e-23;
    const curve = createSpline({
      type: 'bezier',
      points: [
        [e, 0, 0],
        [e, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ],
      closed: true,
    });
    const path = createArcLengthParametrization(curve);
    const u = path.parameterAtArcLength((path.length / 2) as ArcLength);
    expect(u).toBeGreaterThanOrEqual(0);
    expect(u).toBeLessThanOrEqual(1);
    expect(path.arcLengthAt(u) / path.length).toBeCloseTo(0.5, 9);
  });
});
