import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween } from '../../../src/core/rotation/angle-between';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { multiply, negate } from '../../../src/core/rotation/quaternion';
import { radians } from '../../../src/core/units';
import { DEGREE, toThree, unitQuaternion } from './reference';

describe('angleBetween', () => {
  it('where the rotations differ by α about any axis, returns α for α in [0, π]', () => {
    const base = fromAxisAngle([0.2, -0.4, 0.9], radians(0.7));
    for (const degrees of [0, 1e-10, 1, 45, 90, 170, 179.999, 180]) {
      const alpha = degrees * DEGREE;
      const other = multiply(base, fromAxisAngle([1, 2, 3], radians(alpha)));
      const error = Math.abs(angleBetween(base, other) - alpha);
      expect(error).toBeLessThanOrEqual(4e-16 * Math.max(1, alpha));
    }
  });

  it('where the difference is 270°, returns 90° (the shorter way round)', () => {
    const a = fromAxisAngle([0, 1, 0], radians(0));
    const b = fromAxisAngle([0, 1, 0], radians(270 * DEGREE));
    expect(angleBetween(a, b)).toBeCloseTo(90 * DEGREE, 14);
  });

  it('is blind to the double cover: angle(a, b) = angle(a, −b) = angle(−a, b) (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (a, b) => {
        const angle = angleBetween(a, b);
        return angle === angleBetween(a, negate(b)) && angle === angleBetween(negate(a), b);
      }),
    );
  });

  it('agrees with three.js Quaternion.angleTo to 1e-7 (three uses acos, accurate to √ε near 0)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        unitQuaternion,
        (a, b) => Math.abs(angleBetween(a, b) - toThree(a).angleTo(toThree(b))) < 1e-7,
      ),
    );
  });

  it('where a rotation is compared with itself, returns 0 within 4e-16', () => {
    fc.assert(fc.property(unitQuaternion, (q) => angleBetween(q, q) <= 4e-16));
  });

  it('where a component is NaN, raises a RangeError', () => {
    expect(() => angleBetween([1, 0, 0, 0], [Number.NaN, 0, 0, 0])).toThrow(RangeError);
  });
});
