import { describe, expect, it } from 'vitest';
import { fixKeySigns } from '../../../src/core/rotation/key-signs';
import {
  dot,
  maxAbsDifference,
  negate,
  type Quaternion,
} from '../../../src/core/rotation/quaternion';

const a: Quaternion = [1, 0, 0, 0];
const near: Quaternion = [0.8, 0.6, 0, 0];
const far: Quaternion = [-0.8, 0.6, 0, 0];
const perpendicular: Quaternion = [0, 1, 0, 0];

describe('fixKeySigns', () => {
  const keys: Quaternion[] = [a, far, near, negate(near), perpendicular];

  it('makes consecutive dot products ≥ 0 and keeps each key the same rotation', () => {
    const fixed = fixKeySigns(keys);
    expect(fixed[0]).toBe(a);
    for (let i = 1; i < fixed.length; i += 1) {
      expect(dot(fixed[i - 1]!, fixed[i]!)).toBeGreaterThanOrEqual(0);
      const same = maxAbsDifference(fixed[i]!, keys[i]!) === 0;
      const opposite = maxAbsDifference(fixed[i]!, negate(keys[i]!)) === 0;
      expect(same || opposite).toBe(true);
    }
  });

  it('with longPath, makes consecutive dot products ≤ 0', () => {
    const fixed = fixKeySigns(keys, true);
    for (let i = 1; i < fixed.length; i += 1) {
      expect(dot(fixed[i - 1]!, fixed[i]!)).toBeLessThanOrEqual(0);
    }
  });

  it('where there are no keys, returns none; where a key is NaN, raises a RangeError naming it', () => {
    expect(fixKeySigns([])).toEqual([]);
    expect(() => fixKeySigns([a, [Number.NaN, 0, 0, 0]])).toThrow(/keys\[1\]/);
  });
});
