import { describe, expect, it } from 'vitest';
import { createBSpline } from '../../../src/core/curves/bspline';
import { createCatmullRom } from '../../../src/core/curves/catmull-rom';
import { closeFrames, seamAngle } from '../../../src/core/frames/closed';
import { doubleReflectionFrames } from '../../../src/core/frames/double-reflection';
import { signedAngleAbout, type FrameSample } from '../../../src/core/frames/frame';
import { samplePath, type PathSample } from '../../../src/core/frames/samples';
import type { Vec3 } from '../../../src/core/vector';
import { parametrize } from './fixtures';

/** A (2, 3) torus knot through 12 points, as a closed cubic B-spline (C², no seam in T). */
const KNOT: readonly Vec3[] = Array.from({ length: 12 }, (_, i) => {
  const t = (2 * Math.PI * i) / 12;
  const r = 2 + Math.cos(3 * t);
  return [r * Math.cos(2 * t), r * Math.sin(2 * t), Math.sin(3 * t)];
});

function rmfSamples(samples: readonly PathSample[]): FrameSample[] {
  const frames = doubleReflectionFrames(
    samples.map((p) => p.position),
    samples.map((p) => p.tangent),
  );
  return samples.map((p, i) => ({ s: p.s, u: p.u, position: p.position, ...frames[i]! }));
}

describe('closeFrames', () => {
  const path = parametrize(createBSpline(KNOT, 4, { closed: true }));
  const frames = rmfSamples(samplePath(path, 400));

  it('on a knot, the rotation-minimizing frame does not close: a seam angle is reported', () => {
    expect(Math.abs(seamAngle(frames[0]!, frames[frames.length - 1]!))).toBeGreaterThan(0.01);
  });

  it('spreads the seam by arc length and closes to < 1e-9 rad', () => {
    const closed = closeFrames(frames);
    expect(closed.closingError).toBeLessThan(1e-9);
    const first = closed.frames[0]!;
    const last = closed.frames[closed.frames.length - 1]!;
    expect(Math.abs(signedAngleAbout(first.tangent, last.normal, first.normal))).toBeLessThan(1e-9);
  });

  it('with two extra turns, still closes to < 1e-9 rad and spreads seam + 4π', () => {
    const closed = closeFrames(frames, { extraTurns: 2 });
    expect(closed.closingError).toBeLessThan(1e-9);
    expect(Math.abs(closed.spreadAngle - closed.seamAngle - 4 * Math.PI)).toBeLessThan(1e-15);
  });

  it('adds a roll proportional to arc length (at s = L/2, half the seam)', () => {
    const closed = closeFrames(frames);
    const middle = 200;
    const roll = signedAngleAbout(
      frames[middle]!.tangent,
      frames[middle]!.normal,
      closed.frames[middle]!.normal,
    );
    expect(Math.abs(roll - closed.seamAngle / 2)).toBeLessThan(1e-12);
  });

  it('on a planar closed curve, the seam is 0 (to 1e-12)', () => {
    const planar = parametrize(
      createCatmullRom(
        [
          [0, 0, 0],
          [2, 0, 0],
          [2, 1, 0],
          [0, 2, 0],
        ],
        { closed: true },
      ),
    );
    const f = rmfSamples(samplePath(planar, 200));
    expect(Math.abs(seamAngle(f[0]!, f[f.length - 1]!))).toBeLessThan(1e-12);
  });

  it('the seam angle converges: 400 and 4,000 steps agree to 1e-8 (1.4885633 rad)', () => {
    const fine = rmfSamples(samplePath(path, 4000));
    const coarseSeam = seamAngle(frames[0]!, frames[frames.length - 1]!);
    const fineSeam = seamAngle(fine[0]!, fine[fine.length - 1]!);
    expect(Math.abs(fineSeam - coarseSeam)).toBeLessThan(1e-8);
    expect(Math.abs(fineSeam - 1.4885633)).toBeLessThan(1e-7);
  });

  it('refuses a non-integer number of extra turns', () => {
    expect(() => closeFrames(frames, { extraTurns: 0.5 })).toThrow(RangeError);
  });
});
