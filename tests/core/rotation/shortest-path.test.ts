import { describe, expect, it } from 'vitest';
import { alignForPath } from '../../../src/core/rotation/shortest-path';
import { maxAbsDifference, negate, type Quaternion } from '../../../src/core/rotation/quaternion';

const a: Quaternion = [1, 0, 0, 0];
const near: Quaternion = [0.8, 0.6, 0, 0];
const far: Quaternion = [-0.8, 0.6, 0, 0];
const perpendicular: Quaternion = [0, 1, 0, 0];

describe('alignForPath', () => {
  it('where q₁·q₂ > 0, keeps q₂ on the short path and negates it on the long path', () => {
    expect(alignForPath(a, near)).toBe(near);
    expect(maxAbsDifference(alignForPath(a, near, true), negate(near))).toBe(0);
  });

  it('where q₁·q₂ < 0, negates q₂ on the short path and keeps it on the long path', () => {
    expect(maxAbsDifference(alignForPath(a, far), negate(far))).toBe(0);
    expect(alignForPath(a, far, true)).toBe(far);
  });

  it('where q₁·q₂ = 0 (a 180° rotation), short keeps q₂ and long takes −q₂: two different arcs', () => {
    expect(alignForPath(a, perpendicular)).toBe(perpendicular);
    expect(maxAbsDifference(alignForPath(a, perpendicular, true), negate(perpendicular))).toBe(0);
  });

  it('where an input is NaN, raises a RangeError', () => {
    expect(() => alignForPath(a, [Number.NaN, 0, 0, 0])).toThrow(RangeError);
  });
});
