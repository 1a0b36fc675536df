import { describe, expect, it } from 'vitest';
import {
  isMonotone,
  maximumSpeed,
  sampleAtFrames,
  speedExtremes,
  timeAtDistance,
} from '../../../src/core/speed/analysis';
import { easeParabolic } from '../../../src/core/speed/ease-parabolic';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { easeSineCruise } from '../../../src/core/speed/ease-sine-cruise';
import { generalDistanceTime } from '../../../src/core/speed/general-distance-time';

describe('speed analysis', () => {
  it('samples s at frames 0 … N (the motion trail of the lecture example)', () => {
    const ease = easeParabolic(20 / 60, 35 / 60);
    const samples = sampleAtFrames(ease, 60);
    expect(samples).toHaveLength(61);
    expect(samples[0]).toBe(0);
    expect(samples[60]).toBeCloseTo(1, 15);
    // Frame 20 ends the acceleration: s = v₀ t₁ / 2 = 1.6 · (1/3) / 2.
    expect(samples[20]).toBeCloseTo(1.6 / 3 / 2, 15);
    expect(() => sampleAtFrames(ease, 0)).toThrow(RangeError);
    expect(() => sampleAtFrames(ease, 2.5)).toThrow(RangeError);
  });

  it('finds the peak speed π/2 of the sine ease at t = ½', () => {
    const extremes = speedExtremes(easeSine);
    expect(extremes.maximum).toBeCloseTo(Math.PI / 2, 15);
    expect(extremes.timeOfMaximum).toBeCloseTo(0.5, 7);
    expect(extremes.minimum).toBe(0);
  });

  it('finds the cruise speeds of the parabolic and sine-cruise eases', () => {
    expect(maximumSpeed(easeParabolic(0.2, 0.6))).toBeCloseTo(2 / 1.4, 15);
    const cruise = easeSineCruise(0.25, 0.75);
    expect(maximumSpeed(cruise)).toBeCloseTo(cruise.cruiseSpeed, 15);
  });

  it('finds an interior speed minimum of a keyed curve by bisection on the exact acceleration', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: 0.5 },
      { t: 0.5, s: 0.5, v: 4 },
      { t: 1, s: 1, v: 0.5 },
    ]);
    const extremes = speedExtremes(curve);
    expect(extremes.minimum).toBeLessThan(0);
    expect(curve.acceleration(extremes.timeOfMinimum)).toBeCloseTo(0, 8);
    expect(isMonotone(curve)).toBe(false);
    expect(isMonotone(easeSine)).toBe(true);
  });
});

describe('timeAtDistance', () => {
  it('inverts the sine ease in closed form: t = arccos(1 − 2s)/π', () => {
    for (const s of [0, 0.1, 0.5, 0.9, 1]) {
      expect(timeAtDistance(easeSine, s)!).toBeCloseTo(Math.acos(1 - 2 * s) / Math.PI, 12);
    }
  });

  it('finds frame 20 of the lecture example at the end of its acceleration', () => {
    const ease = easeParabolic(20 / 60, 35 / 60);
    expect(timeAtDistance(ease, ease.position(20 / 60))! * 60).toBeCloseTo(20, 11);
  });

  it('returns null for a distance the motion never reaches', () => {
    expect(timeAtDistance(easeSine, 1.2)).toBeNull();
    expect(timeAtDistance(easeSine, -0.1)).toBeNull();
  });
});

describe('speedExtremes input check', () => {
  it('rejects a cell count that is not a positive integer', () => {
    expect(() => speedExtremes(easeSine, 0)).toThrow(RangeError);
    expect(() => speedExtremes(easeSine, 2.5)).toThrow(RangeError);
    expect(() => speedExtremes(easeSine, Number.NaN)).toThrow(RangeError);
    expect(speedExtremes(easeSine, 1).maximum).toBeCloseTo(Math.PI / 2, 12);
  });
});
