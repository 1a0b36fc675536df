import { describe, expect, it } from 'vitest';
import { createArcLengthParametrization } from '../../../src/core/arc-length/parametrization';
import { createBezier } from '../../../src/core/curves/bezier';
import { createHelix } from '../../../src/core/curves/helix';
import { createPolyline } from '../../../src/core/curves/polyline';
import { createBSpline } from '../../../src/core/curves/bspline';
import { orthonormalityError, signedAngleAbout } from '../../../src/core/frames/frame';
import { curvatureJumps, frenetFrame, frenetFrames } from '../../../src/core/frames/frenet';
import { helixFrenetFrame } from '../../../src/core/frames/helix-frame';
import { samplePath } from '../../../src/core/frames/samples';
import { cross, dot, maxAbsDifference } from '../../../src/core/vector';
import { parametrize, sCurve, straightRun, twoCircles } from './fixtures';

describe('frenetFrame', () => {
  it('on a helix, equals the closed form T, N, B to 1e-15', () => {
    const helix = createHelix(1.5, 0.4, 2);
    for (const u of [0, 0.13, 0.5, 0.77, 1]) {
      const f = frenetFrame(helix.firstDerivative(u), helix.secondDerivative(u), 10)!;
      const exact = helixFrenetFrame(helix, u);
      expect(maxAbsDifference(f.tangent, exact.tangent)).toBeLessThan(1e-15);
      expect(maxAbsDifference(f.normal, exact.normal)).toBeLessThan(1e-15);
      expect(maxAbsDifference(f.binormal, exact.binormal)).toBeLessThan(1e-15);
    }
  });

  it('follows the lecture: w = P′, u = P′ × P″, v = w × u, so normal = −v and binormal = u', () => {
    const p1 = [1, 2, 0.5] as const;
    const p2 = [-0.3, 0.4, 2] as const;
    const f = frenetFrame(p1, p2, 1)!;
    const u = cross(p1, p2);
    const w = p1;
    const v = cross(w, u);
    expect(dot(f.binormal, u) / Math.hypot(...u)).toBeCloseTo(1, 15);
    expect(dot(f.tangent, w) / Math.hypot(...w)).toBeCloseTo(1, 15);
    expect(dot(f.normal, v) / Math.hypot(...v)).toBeCloseTo(-1, 15);
  });

  it('is undefined (null) on a straight line and where the speed is 0', () => {
    expect(frenetFrame([1, 0, 0], [3, 0, 0], 1)).toBeNull();
    expect(frenetFrame([0, 0, 0], [0, 1, 0], 1)).toBeNull();
  });
});

describe('frenetFrames', () => {
  it('across a straight run, slerps the end frames: exact tangent (1e-12), roll linear in s within the square of the end tangents’ 3e-5 tilt (2e-9)', () => {
    const path = parametrize(straightRun);
    const result = frenetFrames(samplePath(path, 300), path.length);
    const run = result.undefinedRuns.find((r) => r.fix === 'interpolated')!;
    expect(run).toBeDefined();
    expect(run.twist).toBeGreaterThan(1);
    const before = result.frames[run.firstIndex - 1]!;
    const after = result.frames[run.lastIndex + 1]!;
    const total = signedAngleAbout(before.tangent, before.normal, after.normal);
    for (let i = run.firstIndex; i <= run.lastIndex; i++) {
      const f = result.frames[i]!;
      expect(maxAbsDifference(f.tangent, [1, 0, 0])).toBeLessThan(1e-12);
      const fraction = (f.s - before.s) / (after.s - before.s);
      const roll = signedAngleAbout(f.tangent, before.normal, f.normal);
      expect(Math.abs(roll - fraction * total)).toBeLessThan(2e-9);
    }
  });

  it('on an S-curve, reports one flip at the inflection (s = L/2)', () => {
    const path = parametrize(sCurve);
    const result = frenetFrames(samplePath(path, 64), path.length);
    expect(result.flips).toHaveLength(1);
    expect(Math.abs(result.flips[0]!.s - path.length / 2)).toBeLessThan(path.length / 64);
    expect(result.flips[0]!.angle).toBeGreaterThan(3);
  });

  it('on a helix, reports no undefined run and no flip', () => {
    const path = parametrize(createHelix(1, 0.3, 2));
    const result = frenetFrames(samplePath(path, 64), path.length);
    expect(result.undefinedRuns).toEqual([]);
    expect(result.flips).toEqual([]);
  });

  it('on a straight line, is undefined everywhere and falls back to the rotation-minimizing frame', () => {
    const path = parametrize(
      createPolyline([
        [0, 0, 0],
        [1, 2, 3],
      ]),
    );
    const result = frenetFrames(samplePath(path, 10), path.length);
    expect(result.undefinedRuns).toHaveLength(1);
    expect(result.undefinedRuns[0]!.fix).toBe('rotation-minimizing');
    for (const f of result.frames) expect(orthonormalityError(f)).toBeLessThan(1e-15);
  });

  it('where the run touches the start of the path, carries the first defined frame back', () => {
    // Straight from (0,0,0) to (2,0,0), then bending: a clamped cubic B-spline.
    const curve = createBSpline(
      [
        [0, 0, 0],
        [1, 0, 0],
        [2, 0, 0],
        [3, 0, 0],
        [4, 1, 0],
      ],
      4,
      { clamped: true },
    );
    const path = createArcLengthParametrization(curve);
    const result = frenetFrames(samplePath(path, 100), path.length);
    expect(result.undefinedRuns[0]!.fix).toBe('extended');
    expect(result.undefinedRuns[0]!.firstIndex).toBe(0);
    for (const f of result.frames) expect(orthonormalityError(f)).toBeLessThan(1e-14);
  });

  it('on a constant curve (length 0), gives finite orthonormal frames', () => {
    const path = parametrize(
      createBezier([
        [1, 1, 1],
        [1, 1, 1],
        [1, 1, 1],
      ]),
    );
    const result = frenetFrames(samplePath(path, 5), path.length);
    for (const f of result.frames) expect(orthonormalityError(f)).toBeLessThan(1e-15);
  });
});

describe('curvatureJumps', () => {
  it('at the join of two circles, finds K switching from (−1, 0, 0) to (1, 0, 0): a half turn', () => {
    const path = parametrize(twoCircles);
    const jumps = curvatureJumps(path);
    expect(jumps).toHaveLength(1);
    const jump = jumps[0]!;
    expect(jump.u).toBe(0.5);
    expect(Math.abs(jump.s - Math.PI)).toBeLessThan(1e-10);
    expect(maxAbsDifference(jump.before, [-1, 0, 0])).toBeLessThan(1e-7);
    expect(maxAbsDifference(jump.after, [1, 0, 0])).toBeLessThan(1e-15);
    expect(Math.abs(jump.jump - 2)).toBeLessThan(1e-7);
    expect(Math.abs(jump.normalTurn! - Math.PI)).toBeLessThan(1e-7);
  });

  it('on a C² cubic B-spline, finds none', () => {
    const curve = createBSpline(
      [
        [0, 0, 0],
        [1, 2, 0],
        [2, -1, 1],
        [3, 1, 0],
        [4, 0, 2],
        [5, 1, 1],
      ],
      4,
    );
    expect(curvatureJumps(parametrize(curve))).toEqual([]);
  });
});
