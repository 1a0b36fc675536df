import { describe, expect, it } from 'vitest';
import { findBackwardMotion } from '../../../src/core/speed/backward-motion';
import { generalDistanceTime } from '../../../src/core/speed/general-distance-time';

describe('findBackwardMotion', () => {
  it('finds both dips of keys with too steep a middle tangent, with the exact extent and minimum', () => {
    // Piece 1 is s = −½u² + u³ in u = 2t, so v = −u + 3u² < 0 for u < ⅓: t ∈ (0, 1/6), and the
    // slowest point is u = 1/6 (t = 1/12) with v = −(1/12)/½ = −1/6. Piece 2 mirrors it.
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: 0 },
      { t: 0.5, s: 0.5, v: 4 },
      { t: 1, s: 1, v: 0 },
    ]);
    const found = findBackwardMotion(curve);
    expect(found).toHaveLength(2);
    const [first, second] = found as [(typeof found)[0], (typeof found)[0]];
    expect(first.start).toBe(0);
    expect(first.end).toBeCloseTo(1 / 6, 14);
    expect(first.minimumVelocity).toBeCloseTo(-1 / 6, 14);
    expect(first.timeOfMinimum).toBeCloseTo(1 / 12, 14);
    expect(first.cause).toBe('velocities');
    expect(first.pieces).toEqual([0]);
    expect(second.start).toBeCloseTo(5 / 6, 14);
    expect(second.end).toBe(1);
    expect(second.minimumVelocity).toBeCloseTo(-1 / 6, 14);
    expect(second.timeOfMinimum).toBeCloseTo(11 / 12, 14);
  });

  it('blames the keys when the positions themselves go back', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: null },
      { t: 0.4, s: 0.8, v: null },
      { t: 0.7, s: 0.6, v: 0 },
      { t: 1, s: 1, v: null },
    ]);
    const found = findBackwardMotion(curve);
    expect(found.some((interval) => interval.cause === 'keys')).toBe(true);
    const keysInterval = found.find((interval) => interval.cause === 'keys')!;
    expect(keysInterval.start).toBeLessThanOrEqual(0.7);
    expect(keysInterval.end).toBeGreaterThan(0.4);
    expect(keysInterval.minimumVelocity).toBeLessThan(0);
  });

  it('merges a reversal that runs across a key into one interval', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: 1 },
      { t: 0.5, s: 0.5, v: -1 },
      { t: 1, s: 1, v: 1 },
    ]);
    const found = findBackwardMotion(curve);
    expect(found).toHaveLength(1);
    expect(found[0]!.pieces).toEqual([0, 1]);
    expect(found[0]!.start).toBeLessThan(0.5);
    expect(found[0]!.end).toBeGreaterThan(0.5);
    expect(found[0]!.minimumVelocity).toBeCloseTo(-1, 14);
    expect(found[0]!.timeOfMinimum).toBe(0.5);
  });

  it('finds nothing for a curve that stops at a key but never reverses', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: 0 },
      { t: 0.5, s: 0.5, v: 0 },
      { t: 1, s: 1, v: 0 },
    ]);
    expect(findBackwardMotion(curve)).toEqual([]);
  });

  it('finds the narrow dip of a quintic piece', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: 1, a: -60 },
      { t: 1, s: 1, v: 1 },
    ]);
    const found = findBackwardMotion(curve);
    expect(found).toHaveLength(1);
    expect(found[0]!.start).toBeGreaterThan(0);
    expect(curve.velocity(found[0]!.timeOfMinimum)).toBeCloseTo(found[0]!.minimumVelocity, 12);
    expect(curve.velocity(found[0]!.start)).toBeCloseTo(0, 10);
    expect(curve.velocity(found[0]!.end)).toBeCloseTo(0, 10);
  });
});
