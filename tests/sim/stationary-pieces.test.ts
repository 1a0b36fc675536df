// Curves that stand still on whole pieces: the core's table builder would subdivide them without
// end, so the sim joins the moving pieces first. Each case must build quickly and answer exactly.
import { describe, expect, it } from 'vitest';
import { createSpline, type SplineDescription } from '../../src/core/curves/spline';
import { arcLength, parameter } from '../../src/core/units';
import { createSafeParametrization } from '../../src/sim/stationary-pieces';

const build = (description: SplineDescription) =>
  createSafeParametrization(createSpline(description));

describe('createSafeParametrization', () => {
  it('a curve with no points, one point or all points equal has length 0 and u(s) = 0', () => {
    for (const points of [
      [],
      [[1, 2, 3]],
      [
        [2, 2, 2],
        [2, 2, 2],
        [2, 2, 2],
      ],
    ] as const) {
      const p = build({ type: 'catmull-rom', points });
      expect(p.length).toBe(0);
      expect(p.parameterAtArcLength(arcLength(5))).toBe(0);
      expect(p.arcLengthAt(parameter(0.7))).toBe(0);
      expect(p.pointAtArcLength(arcLength(0))).toEqual(points[0] ?? [0, 0, 0]);
    }
  });

  it('a polyline through a repeated point: the length of the moving segments, u(s) across', () => {
    const p = build({
      type: 'polyline',
      points: [
        [0, 0, 0],
        [0, 0, 0],
        [1, 0, 0],
        [1, 0, 0],
        [1, 1, 0],
      ],
    });
    expect(p.length).toBeCloseTo(2, 12);
    // Segment 1 (u ∈ [¼, ½]) runs along x, segment 3 (u ∈ [¾, 1]) along y.
    expect(p.parameterAtArcLength(arcLength(0.5))).toBeCloseTo(0.375, 11);
    expect(p.parameterAtArcLength(arcLength(1.5))).toBeCloseTo(0.875, 11);
    expect(p.pointAtArcLength(arcLength(1.5))[1]).toBeCloseTo(0.5, 11);
    expect(p.arcLengthAt(parameter(0.375))).toBeCloseTo(0.5, 11);
    // On the stationary pieces s(u) is constant: 0 before the first move, 1 at the corner.
    expect(p.arcLengthAt(parameter(0.1))).toBe(0);
    expect(p.arcLengthAt(parameter(0.6))).toBeCloseTo(1, 12);
  });

  it('a piecewise Bézier whose first cubic is four equal points', () => {
    const p = build({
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
    });
    expect(p.length).toBeCloseTo(3, 12);
    expect(p.pointAtArcLength(arcLength(1.5))[0]).toBeCloseTo(1.5, 10);
  });

  it('a curve without stationary pieces gets the core parametrization unchanged', () => {
    const curve = createSpline({
      type: 'polyline',
      points: [
        [0, 0, 0],
        [3, 4, 0],
      ],
    });
    const p = createSafeParametrization(curve);
    expect(p.curve).toBe(curve);
    expect(p.length).toBeCloseTo(5, 12);
  });
});
