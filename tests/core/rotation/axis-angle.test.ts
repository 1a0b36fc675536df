import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Vector3 } from 'three';
import { fromAxisAngle, toAxisAngle } from '../../../src/core/rotation/axis-angle';
import {
  maxAbsDifference,
  negate,
  rotationDifference,
} from '../../../src/core/rotation/quaternion';
import { radians } from '../../../src/core/units';
import { maxAbsDifference as maxVectorDifference } from '../../../src/core/vector';
import { DEGREE, fromThree, unitQuaternion, unitVector, toThree } from './reference';

describe('fromAxisAngle', () => {
  it('where the axis is unit, agrees with three.js setFromAxisAngle to 1e-15 (property)', () => {
    fc.assert(
      fc.property(unitVector, fc.double({ min: -10, max: 10, noNaN: true }), (axis, angle) => {
        const peer = fromThree(toThree([1, 0, 0, 0]).setFromAxisAngle(new Vector3(...axis), angle));
        return maxAbsDifference(fromAxisAngle(axis, radians(angle)), peer) < 1e-15;
      }),
    );
  });

  it('where the axis is not unit, normalizes it first: 90° about [0, 0, 5] is [cos 45°, 0, 0, sin 45°]', () => {
    const q = fromAxisAngle([0, 0, 5], radians(90 * DEGREE));
    expect(maxAbsDifference(q, [Math.SQRT1_2, 0, 0, Math.SQRT1_2])).toBeLessThan(2e-16);
  });

  it('where the axis is zero, falls back to the identity', () => {
    expect(fromAxisAngle([0, 0, 0], radians(1))).toEqual([1, 0, 0, 0]);
  });

  it('where the angle or the axis is not finite, raises a RangeError', () => {
    expect(() => fromAxisAngle([0, 1, 0], radians(Number.NaN))).toThrow(RangeError);
    expect(() => fromAxisAngle([0, Infinity, 0], radians(1))).toThrow(RangeError);
  });
});

describe('toAxisAngle', () => {
  it('where the rotation is 120° about [1, 1, 1]/√3, recovers both', () => {
    const axis = [1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3)] as const;
    const { axis: found, angle } = toAxisAngle(fromAxisAngle(axis, radians(120 * DEGREE)));
    expect(angle).toBeCloseTo(120 * DEGREE, 15);
    expect(maxVectorDifference(found, axis)).toBeLessThan(1e-15);
  });

  it('where the angle is 270°, reports the equivalent 90° about the opposite axis (range [0, π])', () => {
    const { axis, angle } = toAxisAngle(fromAxisAngle([0, 1, 0], radians(270 * DEGREE)));
    expect(angle).toBeCloseTo(90 * DEGREE, 14);
    expect(maxVectorDifference(axis, [0, -1, 0])).toBeLessThan(1e-15);
  });

  it('where q and −q are given, reports the same axis and angle (double cover)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const a = toAxisAngle(q);
        const b = toAxisAngle(negate(q));
        return a.angle === b.angle && maxVectorDifference(a.axis, b.axis) === 0;
      }),
    );
  });

  it('round trip fromAxisAngle(toAxisAngle(q)) = ±q within 1e-15, angle in [0, π] (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const { axis, angle } = toAxisAngle(q);
        const back = fromAxisAngle(axis, angle);
        return angle >= 0 && angle <= Math.PI && rotationDifference(back, q) < 1e-15;
      }),
    );
  });

  it('where the angle is tiny (1e-12 rad), keeps full relative accuracy (atan2, not acos)', () => {
    const { angle } = toAxisAngle(fromAxisAngle([1, 0, 0], radians(1e-12)));
    expect(Math.abs(angle - 1e-12) / 1e-12).toBeLessThan(1e-15);
  });

  it('where the rotation is exactly 180°, q and −q report the same axis (first component positive)', () => {
    expect(maxVectorDifference(toAxisAngle([0, 0, 0, -1]).axis, [0, 0, 1])).toBe(0);
    expect(maxVectorDifference(toAxisAngle([-0, 0, 0, 1]).axis, [0, 0, 1])).toBe(0);
    expect(maxVectorDifference(toAxisAngle([0, -0.6, 0.8, 0]).axis, [0.6, -0.8, 0])).toBe(0);
  });

  it('where q is the identity, falls back to the x axis and angle 0', () => {
    expect(toAxisAngle([1, 0, 0, 0])).toEqual({ axis: [1, 0, 0], angle: 0 });
  });

  it('where q has a NaN, raises a RangeError', () => {
    expect(() => toAxisAngle([Number.NaN, 0, 0, 0])).toThrow(RangeError);
  });
});
