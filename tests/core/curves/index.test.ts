import { describe, expect, it } from 'vitest';
import * as curves from '../../../src/core/curves';
import type { Vec3 } from '../../../src/core/vector';

const points: readonly Vec3[] = [
  [0, 0, 0],
  [1, 1, 0],
  [2, 0, 1],
  [3, 1, 1],
];

describe('curves index', () => {
  it('where every family is built through the index, each is a Curve on [0, 1] with breakpoints 0 … 1', () => {
    const built: curves.Curve[] = [
      curves.createPolyline(points),
      curves.createBezier(points),
      curves.createCubicBezier(...(points as [Vec3, Vec3, Vec3, Vec3])),
      curves.createQuadraticBezier(points[0] as Vec3, points[1] as Vec3, points[2] as Vec3),
      curves.createBSpline(points, 3, { clamped: true }),
      curves.createHermiteSegment(points[0] as Vec3, points[1] as Vec3, [1, 0, 0], [1, 0, 0]),
      curves.createPiecewiseHermite(points, curves.catmullRomTangents(points)),
      curves.createCatmullRom(points, { parametrization: 'chordal', closed: true }),
      curves.createHelix(1, 0.2, 2),
      curves.createSpline({ type: 'bspline', points, bspline: { order: 4, clamped: false } }),
    ];
    for (const curve of built) {
      expect(curve.kind.length).toBeGreaterThan(0);
      expect(curve.breakpoints[0]).toBe(0);
      expect(curve.breakpoints[curve.breakpoints.length - 1]).toBe(1);
      for (const value of [
        ...curve.point(0.5),
        ...curve.firstDerivative(0.5),
        ...curve.secondDerivative(0.5),
      ]) {
        expect(Number.isFinite(value)).toBe(true);
      }
    }
    expect(curves.matrixForm('hermite').columnLabels).toEqual(['P₀', 'P₁', 'T₀', 'T₁']);
    expect(curves.basisRow(curves.clampedKnots(2, 3), 2, 0.5)).toEqual([0, 1, 0]);
  });
});
