import { describe, expect, it } from 'vitest';
import { easeParabolic } from '../../../src/core/speed/ease-parabolic';
import {
  LECTURE_EXAMPLE_PRESET,
  parabolicFromFrames,
  SPEED_PRESETS,
} from '../../../src/core/speed/presets';
import { createDistanceTime } from '../../../src/core/speed/speed-function';

describe('speed presets', () => {
  it('puts the lecture example at t₁ = 20/60, t₂ = 35/60 on 60 frames', () => {
    expect(LECTURE_EXAMPLE_PRESET.frames).toBe(60);
    expect(LECTURE_EXAMPLE_PRESET.spec).toEqual({ kind: 'parabolic', t1: 20 / 60, t2: 35 / 60 });
    const ease = createDistanceTime(LECTURE_EXAMPLE_PRESET.spec);
    const reference = easeParabolic(1 / 3, 7 / 12);
    for (const frame of [0, 10, 20, 30, 35, 50, 60]) {
      expect(ease.position(frame / 60)).toBeCloseTo(reference.position(frame / 60), 15);
    }
    // It stops at B: at rest at frame 60 and accelerating only until frame 20.
    expect(ease.velocity(1)).toBeCloseTo(0, 15);
    expect(ease.acceleration(25 / 60)).toBe(0);
  });

  it('has unique ids and builds every preset into a function from s = 0 to s = 1', () => {
    const ids = SPEED_PRESETS.map((p) => p.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const preset of SPEED_PRESETS) {
      const ease = createDistanceTime(preset.spec);
      expect(ease.position(0)).toBe(0);
      expect(ease.position(1)).toBeCloseTo(1, 14);
    }
  });

  it('is plain data that survives JSON (it goes into links)', () => {
    expect(JSON.parse(JSON.stringify(SPEED_PRESETS))).toEqual(SPEED_PRESETS);
  });

  it('rejects frames out of order', () => {
    expect(() => parabolicFromFrames(35, 20, 60)).toThrow(RangeError);
    expect(() => parabolicFromFrames(0, 0, 0)).toThrow(RangeError);
    expect(parabolicFromFrames(0, 60, 60)).toEqual({ kind: 'parabolic', t1: 0, t2: 1 });
  });
});
