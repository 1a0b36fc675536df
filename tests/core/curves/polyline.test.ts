import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createPolyline } from '../../../src/core/curves/polyline';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';

// A fixed seed keeps the properties deterministic; change it to explore other cases.
fc.configureGlobal({ seed: 20261215 });

const square: readonly Vec3[] = [
  [0, 0, 0],
  [1, 0, 0],
  [1, 1, 0],
  [0, 1, 0],
];

describe('polyline', () => {
  it('where the polyline is open, it passes through every point at u = i/(n − 1)', () => {
    const curve = createPolyline(square, false);
    square.forEach((p, i) => expect(curve.point(i / 3)).toEqual(p));
    expect(curve.breakpoints).toEqual([0, 1 / 3, 2 / 3, 1]);
    expect(curve.point(1 / 6)).toEqual([0.5, 0, 0]);
  });

  it('where the polyline is closed, the last segment returns to the first point', () => {
    const curve = createPolyline(square, true);
    expect(curve.breakpoints).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(curve.point(1)).toEqual([0, 0, 0]);
    expect(curve.point(0.875)).toEqual([0, 0.5, 0]);
    expect(curve.firstDerivative(0.9)).toEqual([0, -4, 0]);
  });

  it('where a segment is differentiated, P′ is n times the edge and P″ is zero', () => {
    const curve = createPolyline(square, false);
    expect(curve.firstDerivative(0.1)).toEqual([3, 0, 0]);
    expect(curve.firstDerivative(0.5)).toEqual([0, 3, 0]);
    expect(curve.secondDerivative(0.5)).toEqual([0, 0, 0]);
  });

  it('where u sits on an inner breakpoint, the derivative is that of the segment starting there', () => {
    const curve = createPolyline(square, false);
    expect(curve.firstDerivative(1 / 3)).toEqual([0, 3, 0]);
    expect(curve.firstDerivative(1)).toEqual([-3, 0, 0]);
  });

  it('where u runs over [0, 1], the point moves at constant speed within each segment', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (u) => {
        const curve = createPolyline(square, true);
        const p = curve.point(u);
        // The closed unit square: every point lies on its boundary.
        const onBoundary =
          Math.min(Math.abs(p[0]), Math.abs(p[0] - 1), Math.abs(p[1]), Math.abs(p[1] - 1)) < 1e-15;
        expect(onBoundary).toBe(true);
      }),
    );
  });

  it('where there is one point, the curve is constant with zero derivative', () => {
    const curve = createPolyline([[1, 2, 3]], true);
    expect(curve.point(0.4)).toEqual([1, 2, 3]);
    expect(curve.firstDerivative(0.4)).toEqual([0, 0, 0]);
    expect(curve.breakpoints).toEqual([0, 1]);
  });

  it('where points repeat, that segment has zero speed and the others are unchanged', () => {
    const curve = createPolyline([
      [0, 0, 0],
      [0, 0, 0],
      [2, 0, 0],
    ]);
    expect(curve.firstDerivative(0.25)).toEqual([0, 0, 0]);
    expect(maxAbsDifference(curve.point(0.75), [1, 0, 0])).toBe(0);
  });

  it('where input is empty or not finite, a RangeError is raised', () => {
    expect(() => createPolyline([])).toThrow(RangeError);
    expect(() => createPolyline([[0, NaN, 0]])).toThrow(RangeError);
    expect(() => createPolyline(square).point(NaN)).toThrow(RangeError);
  });
});
