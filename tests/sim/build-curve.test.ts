import { describe, expect, it } from 'vitest';
import { createSpline } from '../../src/core/curves/spline';
import { arcLength } from '../../src/core/units';
import { cssCubicBezier } from '../../src/core/speed/css-cubic-bezier';
import { easeSine } from '../../src/core/speed/ease-sine';
import { easeSineCruise } from '../../src/core/speed/ease-sine-cruise';
import { curveOf, distanceTimeOf, parametrizationOf } from '../../src/sim/build-curve';
import { createCurveSpec, defaultScene } from '../../src/sim/default-scene';
import type { SpeedSpec } from '../../src/sim/scene';

describe('curveOf', () => {
  it('is the core spline of the spec, for every curve type', () => {
    const points = defaultScene().curves[0]!.points;
    for (const type of ['polyline', 'bezier', 'hermite', 'catmull-rom', 'bspline'] as const) {
      const spec = createCurveSpec({ type, points });
      const reference = createSpline(spec);
      for (const u of [0, 0.13, 0.5, 0.77, 1]) {
        expect(curveOf(spec).point(u), type).toEqual(reference.point(u));
        expect(curveOf(spec).firstDerivative(u), type).toEqual(reference.firstDerivative(u));
      }
    }
  });

  it('rebuilds for a new spec object (an edit) and not for the same one', () => {
    const spec = defaultScene().curves[0]!;
    const moved = { ...spec, points: spec.points.map((p) => [p[0] + 1, p[1], p[2]] as const) };
    expect(curveOf(spec)).toBe(curveOf(spec));
    expect(curveOf(moved)).not.toBe(curveOf(spec));
    expect(curveOf(moved).point(0)[0]).toBe(spec.points[0]![0] + 1);
    expect(parametrizationOf(moved).length).toBeCloseTo(parametrizationOf(spec).length, 12);
  });
});

describe('parametrizationOf', () => {
  it('is the core parametrization, also for a curve that stands still on a piece', () => {
    // A double click: the first Bézier piece is four equal points (the core skips it).
    const spec = createCurveSpec({
      type: 'bezier',
      points: [
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
        [1, 0, 0],
        [2, 0, 0],
        [3, 0, 0],
      ],
    });
    const p = parametrizationOf(spec);
    expect(p).toBe(parametrizationOf(spec));
    expect(p.curve).toBe(curveOf(spec));
    expect(Math.abs(p.length - 3)).toBeLessThanOrEqual(3e-15);
    expect(p.pointAtArcLength(arcLength(1.5))[0]).toBeCloseTo(1.5, 13);
  });
});

describe('distanceTimeOf', () => {
  it('builds every speed kind of the scene', () => {
    const cases: [SpeedSpec, (t: number) => number][] = [
      [{ kind: 'constant' }, (t) => t],
      [{ kind: 'sine' }, (t) => easeSine.position(t)],
      [{ kind: 'sine-cruise', t1: 0.2, t2: 0.7 }, (t) => easeSineCruise(0.2, 0.7).position(t)],
      [
        { kind: 'css', x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 },
        (t) => cssCubicBezier(0.25, 0.1, 0.25, 1).position(t),
      ],
    ];
    for (const [spec, position] of cases) {
      for (const t of [0, 0.3, 0.65, 1]) expect(distanceTimeOf(spec).position(t)).toBe(position(t));
    }
  });

  it('passes keys through and applies the monotone fix when asked', () => {
    // The free cubic through these keys overshoots s = 1 (runs backwards after it); the
    // Fritsch–Carlson fix keeps s(t) within the keys.
    const keys = [
      { t: 0, s: 0, v: 0 },
      { t: 0.5, s: 0.95, v: null },
      { t: 1, s: 1, v: 0 },
    ];
    const free = distanceTimeOf({ kind: 'keys', keys, monotone: false });
    const fixed = distanceTimeOf({ kind: 'keys', keys, monotone: true });
    let freeMax = 0;
    let fixedMax = 0;
    for (let i = 0; i <= 200; i++) {
      freeMax = Math.max(freeMax, free.position(i / 200));
      fixedMax = Math.max(fixedMax, fixed.position(i / 200));
    }
    expect(freeMax).toBeGreaterThan(1);
    expect(fixedMax).toBeLessThanOrEqual(1 + 1e-15);
  });
});
