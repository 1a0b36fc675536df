import { describe, expect, it } from 'vitest';
import { createHelix } from '../../../src/core/curves/helix';
import { bankedFrameAt } from '../../../src/core/frames/banking';
import { orthonormalityError, rollFrame } from '../../../src/core/frames/frame';
import { createObjectFrames, type FrameMode } from '../../../src/core/frames/frame-mode';
import { maxAbsDifference } from '../../../src/core/vector';
import { parametrize, straightRun } from './fixtures';

const modes: readonly FrameMode[] = [
  { kind: 'frenet' },
  { kind: 'rotation-method' },
  { kind: 'rotation-minimizing' },
  { kind: 'up-vector' },
  { kind: 'banked', lookAhead: 0.2 },
  { kind: 'anticipating', lookAhead: 0.5 },
];

describe('createObjectFrames', () => {
  it('every mode gives orthonormal frames along a curve with a straight run (1e-14)', () => {
    const path = parametrize(straightRun);
    for (const mode of modes) {
      const frames = createObjectFrames(path, mode, { steps: 64 });
      for (let k = 0; k <= 40; k++) {
        const { frame } = frames.frameAt((k / 40) * path.length, { speed: 5 });
        expect(orthonormalityError(frame)).toBeLessThan(1e-14);
      }
    }
  });

  it('Frenet says where it is undefined (the straight run) and is ok elsewhere', () => {
    const path = parametrize(straightRun);
    const frames = createObjectFrames(path, { kind: 'frenet' }, { steps: 100 });
    const run = frames.track!.frenet!.undefinedRuns[0]!;
    expect(frames.frameAt(0.5 * (run.from + run.to)).status).toBe('frenet-undefined');
    expect(frames.frameAt(0.05).status).toBe('ok');
  });

  it('banked equals bankedFrameAt at the object’s speed, and reports the bank', () => {
    const path = parametrize(createHelix(5, 0, 1));
    const frames = createObjectFrames(path, { kind: 'banked', up: [0, 0, 1] });
    const result = frames.frameAt(3, { speed: 7 });
    const direct = bankedFrameAt(path, 3, 7, { up: [0, 0, 1] });
    expect(result.bank).toBe(direct.angle);
    expect(maxAbsDifference(result.frame.normal, direct.frame.normal)).toBe(0);
    expect(Math.abs(Math.abs(result.bank) - Math.atan(49 / (9.81 * 5)))).toBeLessThan(1e-12);
  });

  it('a tilt rolls the mode’s frame about its tangent', () => {
    const path = parametrize(createHelix(1, 0.3, 1));
    const frames = createObjectFrames(path, { kind: 'rotation-minimizing' }, { steps: 32 });
    const plain = frames.frameAt(2).frame;
    const tilted = frames.frameAt(2, { tilt: 0.4 }).frame;
    expect(maxAbsDifference(tilted.normal, rollFrame(plain, 0.4).normal)).toBe(0);
  });
});
