import { describe, expect, it } from 'vitest';
import {
  measureShape,
  pointAtFraction,
  resampleByArcLength,
  shapeCurve,
} from '../../../src/core/inbetween';
import { createArcLengthParametrization } from '../../../src/core/arc-length/parametrization';
import { arcLength } from '../../../src/core/units';
import { closedPolyline, distance2, openPolyline } from './helpers';

describe('measureShape', () => {
  it('measures a polyline exactly as the core’s arc-length parametrization does (1e-12), repeated points included', () => {
    const shape = closedPolyline([
      [0, 0],
      [3, 0],
      [3, 0],
      [3, 2],
      [-1, 4],
    ]);
    const ours = measureShape(shape);
    const core = createArcLengthParametrization(shapeCurve(shape));
    expect(Math.abs(ours.length - core.length)).toBeLessThan(1e-12);
    for (let i = 0; i <= 200; i++) {
      const s = (i / 200) * core.length;
      const p = core.pointAtArcLength(arcLength(s));
      expect(distance2(ours.pointAtArcLength(s), [p[0], p[1]])).toBeLessThan(1e-12);
    }
  });
});

describe('resampleByArcLength', () => {
  it('puts a unit square’s 8 samples at its corners and edge midpoints (equal arc length, closed)', () => {
    const square = closedPolyline([
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ]);
    const expected = [
      [0, 0],
      [0.5, 0],
      [1, 0],
      [1, 0.5],
      [1, 1],
      [0.5, 1],
      [0, 1],
      [0, 0.5],
    ] as const;
    resampleByArcLength(square, 8).forEach((p, i) => {
      expect(distance2(p, expected[i]!)).toBeLessThan(1e-10);
    });
  });

  it('spaces the samples of an open polyline with uneven edges equally along the curve, ends included', () => {
    const path = openPolyline([
      [0, 0],
      [3, 0],
      [3, 1],
    ]);
    const samples = resampleByArcLength(path, 5); // length 4: steps of 1
    expect(samples[0]).toEqual([0, 0]);
    expect(distance2(samples[3]!, [3, 0])).toBeLessThan(1e-10);
    expect(distance2(samples[4]!, [3, 1])).toBeLessThan(1e-10);
  });

  it('follows a cubic Bézier path by its own arc length, not its control polygon (a quarter circle approximation)', () => {
    const k = 0.5522847498;
    const arc = {
      kind: 'bezier' as const,
      points: [
        [1, 0],
        [1, k],
        [k, 1],
        [0, 1],
      ] as const,
      closed: false,
    };
    const measured = measureShape(arc);
    const samples = resampleByArcLength(measured, 11);
    // Consecutive chords are equal to the arc-length step to O(h³): all within 1e-5 of each other.
    const chords = samples.slice(1).map((p, i) => distance2(p, samples[i]!));
    const spread = Math.max(...chords) - Math.min(...chords);
    expect(spread).toBeLessThan(1e-5);
    // And the length is the curve's (≈ π/2 · (1 + 2.7e-4)), not the polygon's 1 + 2(1 − k)… ≈ 2.34.
    expect(measured.length).toBeCloseTo(1.5711, 3);
    expect(shapeCurve(arc).point(0.5)[2]).toBe(0);
  });

  it('gives n copies of the point for a one-point shape and for coincident points (length 0)', () => {
    expect(resampleByArcLength(closedPolyline([[2, 3]]), 4)).toEqual([
      [2, 3],
      [2, 3],
      [2, 3],
      [2, 3],
    ]);
    const same = resampleByArcLength(
      openPolyline([
        [1, 1],
        [1, 1],
        [1, 1],
      ]),
      3,
    );
    expect(same.every((p) => p[0] === 1 && p[1] === 1)).toBe(true);
  });

  it('wraps fractions on a closed shape and clamps them on an open one', () => {
    const square = measureShape(
      closedPolyline([
        [0, 0],
        [1, 0],
        [1, 1],
        [0, 1],
      ]),
    );
    expect(distance2(pointAtFraction(square, 1.25), [1, 0])).toBeLessThan(1e-10);
    const line = measureShape(
      openPolyline([
        [0, 0],
        [2, 0],
      ]),
    );
    expect(pointAtFraction(line, -1)).toEqual([0, 0]);
    expect(distance2(pointAtFraction(line, 3), [2, 0])).toBeLessThan(1e-12);
  });

  it('refuses a count that is not a whole number ≥ 1', () => {
    const line = openPolyline([
      [0, 0],
      [1, 0],
    ]);
    expect(() => resampleByArcLength(line, 0)).toThrow(RangeError);
    expect(() => resampleByArcLength(line, 2.5)).toThrow(RangeError);
  });
});
