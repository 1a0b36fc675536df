import { describe, expect, it } from 'vitest';
import { createBSpline } from '../../../src/core/curves/bspline';
import { createHelix } from '../../../src/core/curves/helix';
import { orthonormalityError, signedAngleAbout } from '../../../src/core/frames/frame';
import { createFrameTrack, FRAME_METHODS } from '../../../src/core/frames/frame-track';
import {
  helixFrenetFrame,
  helixRotationMinimizingFrame,
} from '../../../src/core/frames/helix-frame';
import { maxAbsDifference } from '../../../src/core/vector';
import { normalAngle, parametrize, straightRun } from './fixtures';

const helix = createHelix(1, 0.5, 2);
const helixPath = parametrize(helix);

describe('createFrameTrack', () => {
  it('rotation-minimizing: frameAt between samples is as close to the helix’s closed form as the table (2e-6 at 64 steps; 1.9e-6 at the end)', () => {
    const track = createFrameTrack(helixPath, {
      method: 'rotation-minimizing',
      steps: 64,
      initialNormal: helixFrenetFrame(helix, 0).normal,
    });
    for (const f of [0.013, 0.25, 0.5071, 0.9, 1]) {
      const s = f * helixPath.length;
      const frame = track.frameAt(s);
      const exact = helixRotationMinimizingFrame(helix, frame.u);
      expect(normalAngle(frame, exact)).toBeLessThan(2e-6);
    }
  });

  it('rotation-minimizing: frameAt at a sample equals the table’s frame', () => {
    const track = createFrameTrack(helixPath, { method: 'rotation-minimizing', steps: 32 });
    const i = 11;
    expect(
      maxAbsDifference(track.frameAt(track.samples[i]!.s).normal, track.frames[i]!.normal),
    ).toBeLessThan(1e-14);
  });

  it('closed: the seam is spread, frameAt(0) and frameAt(L) agree to 1e-9 rad', () => {
    const knot = parametrize(
      createBSpline(
        Array.from({ length: 10 }, (_, i) => {
          const t = (2 * Math.PI * i) / 10;
          return [
            Math.cos(2 * t) * (2 + Math.cos(3 * t)),
            Math.sin(2 * t) * (2 + Math.cos(3 * t)),
            Math.sin(3 * t),
          ] as const;
        }),
        4,
        { closed: true },
      ),
    );
    const track = createFrameTrack(knot, {
      method: 'rotation-minimizing',
      closed: true,
      steps: 200,
    });
    expect(track.seamAngle).not.toBeNull();
    const start = track.frameAt(0);
    const end = track.frameAt(knot.length);
    expect(Math.abs(signedAngleAbout(start.tangent, end.normal, start.normal))).toBeLessThan(1e-9);
  });

  it('frenet: exact at s where defined, and reports the straight run', () => {
    const track = createFrameTrack(helixPath, { method: 'frenet', steps: 16 });
    const frame = track.frameAt(1.234);
    expect(normalAngle(frame, helixFrenetFrame(helix, frame.u))).toBeLessThan(1e-14);
    const run = createFrameTrack(parametrize(straightRun), { method: 'frenet', steps: 100 });
    expect(run.frenet!.undefinedRuns.length).toBeGreaterThan(0);
  });

  it('every method gives orthonormal frames between samples (1e-14)', () => {
    const path = parametrize(straightRun);
    for (const method of FRAME_METHODS) {
      const track = createFrameTrack(path, { method, steps: 40 });
      for (let k = 0; k <= 50; k++) {
        expect(orthonormalityError(track.frameAt((k / 50) * path.length))).toBeLessThan(1e-14);
      }
    }
  });

  it('refuses s = NaN', () => {
    const track = createFrameTrack(helixPath, { method: 'up-vector' });
    expect(() => track.frameAt(Number.NaN)).toThrow(RangeError);
  });
});
