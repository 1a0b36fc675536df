import { describe, expect, it } from 'vitest';
import { constantSpeed } from '../../../src/core/speed/constant-speed';
import { cssCubicBezier } from '../../../src/core/speed/css-cubic-bezier';
import {
  clampTime,
  requireSplitTimes,
  type DistanceTime,
} from '../../../src/core/speed/distance-time';
import { easeParabolic } from '../../../src/core/speed/ease-parabolic';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { easeSineCruise } from '../../../src/core/speed/ease-sine-cruise';
import { generalDistanceTime } from '../../../src/core/speed/general-distance-time';
import { integrate } from './quadrature';

const eases: readonly (readonly [string, DistanceTime])[] = [
  ['constant speed', constantSpeed],
  ['sine ease', easeSine],
  ['sine cruise (0.2, 0.7)', easeSineCruise(0.2, 0.7)],
  ['sine cruise without cruise (0.4, 0.4)', easeSineCruise(0.4, 0.4)],
  ['sine cruise without ease-in (0, 0.6)', easeSineCruise(0, 0.6)],
  ['sine cruise without ease-out (0.3, 1)', easeSineCruise(0.3, 1)],
  ['parabolic (0.25, 0.75)', easeParabolic(0.25, 0.75)],
  ['parabolic, lecture frames (20/60, 35/60)', easeParabolic(20 / 60, 35 / 60)],
  ['parabolic without cruise (0.5, 0.5)', easeParabolic(0.5, 0.5)],
  ['parabolic without deceleration (0.3, 1)', easeParabolic(0.3, 1)],
  ['CSS ease', cssCubicBezier(0.25, 0.1, 0.25, 1)],
  ['CSS ease-in-out', cssCubicBezier(0.42, 0, 0.58, 1)],
  [
    'keys with a quintic piece',
    generalDistanceTime([
      { t: 0, s: 0, v: 0 },
      { t: 0.4, s: 0.3, v: 1, a: 2 },
      { t: 1, s: 1, v: 0 },
    ]),
  ],
];

describe.each(eases)('%s', (_name, ease) => {
  it('starts at s = 0 and ends at s = 1', () => {
    expect(ease.position(0)).toBe(0);
    expect(ease.position(1)).toBeCloseTo(1, 15);
  });

  it('clamps times outside [0, 1], infinite ones included', () => {
    expect(ease.position(-0.5)).toBe(ease.position(0));
    expect(ease.position(1.5)).toBe(ease.position(1));
    expect(ease.position(-Infinity)).toBe(ease.position(0));
    expect(ease.velocity(Infinity)).toBe(ease.velocity(1));
  });

  it('raises RangeError for t = NaN in position, velocity and acceleration', () => {
    expect(() => ease.position(NaN)).toThrow(RangeError);
    expect(() => ease.velocity(NaN)).toThrow(RangeError);
    expect(() => ease.acceleration(NaN)).toThrow(RangeError);
  });

  it('has breakpoints sorted from 0 to 1', () => {
    const b = ease.breakpoints;
    expect(b[0]).toBe(0);
    expect(b[b.length - 1]).toBe(1);
    for (let i = 1; i < b.length; i++) expect(b[i]!).toBeGreaterThan(b[i - 1]!);
  });

  it('has velocity whose integral over each piece is the change of position', () => {
    const b = ease.breakpoints;
    for (let i = 0; i + 1 < b.length; i++) {
      const integral = integrate((t) => ease.velocity(t), b[i]!, b[i + 1]!);
      expect(integral).toBeCloseTo(ease.position(b[i + 1]!) - ease.position(b[i]!), 10);
    }
  });

  it('has acceleration whose integral over each piece is the change of velocity', () => {
    const b = ease.breakpoints;
    for (let i = 0; i + 1 < b.length; i++) {
      const low = b[i]! + 1e-9;
      const high = b[i + 1]! - 1e-9;
      // CSS curves with x1 = 0 have an integrable singularity at 0; those are tested elsewhere.
      const integral = integrate((t) => ease.acceleration(t), low, high, 64);
      expect(integral).toBeCloseTo(ease.velocity(high) - ease.velocity(low), 6);
    }
  });

  it('is continuous in position and velocity at every split (to 1e-12)', () => {
    for (const t of ease.breakpoints.slice(1, -1)) {
      const before = t - 1e-13;
      expect(Math.abs(ease.position(t) - ease.position(before))).toBeLessThan(1e-12);
      expect(Math.abs(ease.velocity(t) - ease.velocity(before))).toBeLessThan(1e-11);
    }
  });
});

describe('clampTime', () => {
  it('clamps to the unit interval and keeps NaN for the boundary to reject', () => {
    expect(clampTime(-1)).toBe(0);
    expect(clampTime(2)).toBe(1);
    expect(clampTime(0.3)).toBe(0.3);
    expect(clampTime(NaN)).toBeNaN();
  });
});

describe('requireSplitTimes', () => {
  it('rejects t1 > t2, times outside [0, 1] and NaN', () => {
    expect(() => requireSplitTimes(0.6, 0.5)).toThrow(RangeError);
    expect(() => requireSplitTimes(-0.1, 0.5)).toThrow(RangeError);
    expect(() => requireSplitTimes(0.1, 1.5)).toThrow(RangeError);
    expect(() => requireSplitTimes(NaN, 0.5)).toThrow(/t1/);
    expect(() => requireSplitTimes(0, Infinity)).toThrow(/t2/);
  });
});
