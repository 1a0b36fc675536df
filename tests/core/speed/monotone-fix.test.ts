import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { findBackwardMotion } from '../../../src/core/speed/backward-motion';
import { generalDistanceTime } from '../../../src/core/speed/general-distance-time';
import { monotoneKeys } from '../../../src/core/speed/monotone-fix';

describe('monotoneKeys (Fritsch–Carlson)', () => {
  it('scales an overshooting tangent back onto the circle α² + β² = 9', () => {
    const fixed = monotoneKeys([
      { t: 0, s: 0, v: 0 },
      { t: 0.5, s: 0.5, v: 4 },
      { t: 1, s: 1, v: 0 },
    ]);
    expect(fixed.map((k) => k.v)).toEqual([0, 3, 0]);
    expect(findBackwardMotion(generalDistanceTime(fixed))).toEqual([]);
  });

  it('zeroes tangents that point against the keys, at flat stretches and at extrema of the keys', () => {
    const fixed = monotoneKeys([
      { t: 0, s: 0, v: -1 },
      { t: 0.25, s: 0.5, v: 2 },
      { t: 0.5, s: 0.5, v: 1 },
      { t: 0.75, s: 0.9, v: 1 },
      { t: 1, s: 0.7, v: 1 },
    ]);
    expect(fixed.map((k) => k.v)).toEqual([0, 0, 0, 0, 0]);
    // The last pair goes back: that interval stays (the keys demand it), monotone decreasing.
    const found = findBackwardMotion(generalDistanceTime(fixed));
    expect(found.every((interval) => interval.cause === 'keys')).toBe(true);
    expect(found.map((i) => [i.start, i.end])).toEqual([[0.75, 1]]);
  });

  it('keeps velocities that already satisfy the conditions and drops accelerations', () => {
    const keys = [
      { t: 0, s: 0, v: 0.5, a: 1 },
      { t: 0.5, s: 0.4, v: 1 },
      { t: 1, s: 1, v: 1.1 },
    ];
    const fixed = monotoneKeys(keys);
    expect(fixed.map((k) => k.v)).toEqual([0.5, 1, 1.1]);
    expect(fixed.every((k) => k.a === null)).toBe(true);
  });

  it('fills missing velocities from the data before fixing them', () => {
    const fixed = monotoneKeys([
      { t: 0, s: 0 },
      { t: 0.1, s: 0.9 },
      { t: 1, s: 1 },
    ]);
    expect(fixed.every((k) => typeof k.v === 'number')).toBe(true);
    expect(findBackwardMotion(generalDistanceTime(fixed))).toEqual([]);
  });

  const monotoneData = fc
    .array(
      fc.record({
        dt: fc.double({ min: 0.01, max: 1, noNaN: true }),
        ds: fc.oneof(fc.constant(0), fc.double({ min: 0, max: 1, noNaN: true })),
        v: fc.option(fc.double({ min: -20, max: 20, noNaN: true })),
      }),
      { minLength: 2, maxLength: 8 },
    )
    .map((steps) => {
      let t = 0;
      let s = 0;
      return steps.map((step, i) => {
        if (i > 0) {
          t += step.dt;
          s += step.ds;
        }
        return { t, s, v: step.v };
      });
    });

  it('property: monotone keys with arbitrary tangents never run backwards after the fix', () => {
    fc.assert(
      fc.property(monotoneData, (keys) => {
        const curve = generalDistanceTime(monotoneKeys(keys));
        expect(findBackwardMotion(curve)).toEqual([]);
        // And, evaluated on a grid, s never decreases.
        const last = keys[keys.length - 1]!.t;
        let largestDrop = 0;
        let previous = curve.position(0);
        for (let i = 1; i <= 100; i++) {
          const s = curve.position((last * i) / 100);
          largestDrop = Math.max(largestDrop, previous - s);
          previous = s;
        }
        expect(largestDrop).toBeLessThanOrEqual(1e-14);
      }),
      { seed: 2016, numRuns: 200 },
    );
  });

  it('property: after the fix the only backward intervals are where the keys go back', () => {
    const anyKeys = fc
      .array(
        fc.tuple(
          fc.double({ min: 0.05, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
        ),
        {
          minLength: 2,
          maxLength: 7,
        },
      )
      .map((steps) => {
        let t = 0;
        return steps.map(([dt, s], i) => {
          if (i > 0) t += dt;
          return { t, s, v: null };
        });
      });
    fc.assert(
      fc.property(anyKeys, (keys) => {
        const found = findBackwardMotion(generalDistanceTime(monotoneKeys(keys)));
        expect(found.every((interval) => interval.cause === 'keys')).toBe(true);
      }),
      { seed: 2016, numRuns: 300 },
    );
  });
});
