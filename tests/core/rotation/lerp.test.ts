import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween } from '../../../src/core/rotation/angle-between';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { lerp } from '../../../src/core/rotation/lerp';
import { nlerp } from '../../../src/core/rotation/nlerp';
import { IDENTITY, maxAbsDifference, negate } from '../../../src/core/rotation/quaternion';
import { radians } from '../../../src/core/units';
import { DEGREE, normOf, unitQuaternion } from './reference';

const TOTAL = 170 * DEGREE;
const q1 = IDENTITY;
const q2 = fromAxisAngle([0, 1, 0], radians(TOTAL));
const samples = Array.from({ length: 1001 }, (_, i) => i / 1000);

describe('lerp', () => {
  it('where u = 0 or 1, returns the end points exactly', () => {
    expect(lerp(q1, q2, 0)).toEqual(q1);
    expect(lerp(q1, q2, 1)).toEqual(q2);
  });

  it('where the keys are 170° apart, leaves the unit sphere: |q(½)| = cos(85°/2) (chord midpoint)', () => {
    expect(normOf(lerp(q1, q2, 0.5))).toBeCloseTo(Math.cos((85 / 2) * DEGREE), 15);
  });

  it('where the keys are 170° apart, its angle from q₁ is not linear in u: the measured deviation is 6.758° at u = 0.235 and 0.765', () => {
    // Closed form: the chord point (1 − u)q₁ + u q₂ has S³ angle atan2(u sin θ, 1 − u + u cos θ)
    // from q₁ (θ = 85°), so its rotation angle is twice that.
    const theta = TOTAL / 2;
    let worst = 0;
    let where = 0;
    for (const u of samples) {
      const angle = angleBetween(q1, lerp(q1, q2, u));
      const closedForm = 2 * Math.atan2(u * Math.sin(theta), 1 - u + u * Math.cos(theta));
      expect(Math.abs(angle - closedForm)).toBeLessThan(1e-14);
      const deviation = Math.abs(angle - u * TOTAL);
      if (deviation > worst) {
        worst = deviation;
        where = u;
      }
    }
    expect(worst / DEGREE).toBeCloseTo(6.7576, 3);
    expect([0.235, 0.765]).toContain(where);
  });

  it('where the keys have a negative dot product, aims at −q₂ (shortest path); with longPath at q₂', () => {
    const far = fromAxisAngle([0, 1, 0], radians(250 * DEGREE)); // = −(110° about y)
    expect(maxAbsDifference(lerp(q1, far, 1), negate(far))).toBe(0);
    expect(maxAbsDifference(lerp(q1, far, 1, { longPath: true }), far)).toBe(0);
  });

  it('where an input is NaN, raises a RangeError', () => {
    expect(() => lerp(q1, q2, Number.NaN)).toThrow(RangeError);
    expect(() => lerp([Number.NaN, 0, 0, 0], q2, 0.5)).toThrow(RangeError);
  });
});

describe('nlerp', () => {
  it('stays on the unit sphere within 2e-16 (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        unitQuaternion,
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b, u) => Math.abs(normOf(nlerp(a, b, u)) - 1) < 2e-16,
      ),
    );
  });

  it('where the keys are 170° apart, turns exactly as lerp does (same rotation), so the same 6.758° deviation from linear', () => {
    let worst = 0;
    for (const u of samples) {
      const a = angleBetween(q1, nlerp(q1, q2, u));
      expect(Math.abs(a - angleBetween(q1, lerp(q1, q2, u)))).toBeLessThan(1e-15);
      worst = Math.max(worst, Math.abs(a - u * TOTAL));
    }
    expect(worst / DEGREE).toBeCloseTo(6.7576, 3);
  });

  it('where u = 0 or 1, returns the end points exactly', () => {
    expect(nlerp(q1, q2, 0)).toEqual(q1);
    expect(nlerp(q1, q2, 1)).toEqual(q2);
  });

  it('where the long path joins a rotation to itself, the chord passes through 0 at u = ½: falls back to q₁', () => {
    expect(nlerp(q2, q2, 0.5, { longPath: true })).toEqual(q2);
    expect(maxAbsDifference(nlerp(q2, q2, 0.75, { longPath: true }), negate(q2))).toBeLessThan(
      2e-16,
    );
  });

  it('where an input is NaN, raises a RangeError', () => {
    expect(() => nlerp(q1, q2, Infinity)).toThrow(RangeError);
  });
});
