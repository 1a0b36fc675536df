import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Quaternion as ThreeQuaternion, Vector3 } from 'three';
import { toAxisAngle } from '../../../src/core/rotation/axis-angle';
import { maxAbsDifference } from '../../../src/core/rotation/quaternion';
import { rotateVector } from '../../../src/core/rotation/rotate-vector';
import { fromUnitVectors } from '../../../src/core/rotation/unit-vectors';
import { dot, maxAbsDifference as maxVectorDifference, type Vec3 } from '../../../src/core/vector';
import { fromThree, unitVector } from './reference';

describe('fromUnitVectors', () => {
  it('agrees with three.js setFromUnitVectors to 1e-12 away from opposite vectors (property)', () => {
    // three forms 1 + a·b directly, which loses digits as a·b → −1 (1e-13 at a·b = −0.999).
    fc.assert(
      fc.property(unitVector, unitVector, (a, b) => {
        fc.pre(dot(a, b) > -0.999);
        const peer = fromThree(
          new ThreeQuaternion().setFromUnitVectors(new Vector3(...a), new Vector3(...b)),
        );
        return maxAbsDifference(fromUnitVectors(a, b), peer) < 1e-12;
      }),
    );
  });

  it('rotates `from` onto `to` within 1e-15, or |a + b| where they count as opposite (property)', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (a, b) => {
        const sum = Math.hypot(a[0] + b[0], a[1] + b[1], a[2] + b[2]);
        const bound = 1e-15 + (sum < 1e-12 ? sum : 0);
        return maxVectorDifference(rotateVector(fromUnitVectors(a, b), a), b) < bound;
      }),
    );
  });

  it('where the vectors are parallel, returns the identity', () => {
    const a: Vec3 = [0.6, 0, 0.8];
    expect(maxAbsDifference(fromUnitVectors(a, a), [1, 0, 0, 0])).toBe(0);
  });

  it('where the vectors are opposite, returns a half turn about a perpendicular axis, like three.js', () => {
    for (const a of [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [0.6, 0, -0.8],
      [1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3)],
    ] as Vec3[]) {
      const b: Vec3 = [-a[0], -a[1], -a[2]];
      const q = fromUnitVectors(a, b);
      const { axis, angle } = toAxisAngle(q);
      expect(angle).toBeCloseTo(Math.PI, 15);
      expect(Math.abs(dot(axis, a))).toBeLessThan(1e-16);
      expect(maxVectorDifference(rotateVector(q, a), b)).toBeLessThan(3e-16);
      const peer = fromThree(
        new ThreeQuaternion().setFromUnitVectors(new Vector3(...a), new Vector3(...b)),
      );
      expect(maxAbsDifference(q, peer)).toBeLessThan(1e-16);
    }
  });

  it('where the vectors are 1e-10 rad from opposite, keeps the true axis (three.js snaps to its fallback)', () => {
    const a: Vec3 = [1, 0, 0];
    const delta = 1e-10;
    const b: Vec3 = [-Math.cos(delta), Math.sin(delta), 0]; // about z by π − δ
    const q = fromUnitVectors(a, b);
    const { axis, angle } = toAxisAngle(q);
    expect(maxVectorDifference(axis, [0, 0, 1])).toBeLessThan(1e-15);
    expect(Math.abs(angle - (Math.PI - delta))).toBeLessThan(1e-15);
    expect(maxVectorDifference(rotateVector(q, a), b)).toBeLessThan(3e-16);
  });

  it('where the vectors are not unit, normalizes them; where one is zero, returns the identity', () => {
    expect(
      maxAbsDifference(fromUnitVectors([2, 0, 0], [0, 3, 0]), [Math.SQRT1_2, 0, 0, Math.SQRT1_2]),
    ).toBeLessThan(2e-16);
    expect(fromUnitVectors([0, 0, 0], [0, 1, 0])).toEqual([1, 0, 0, 0]);
  });

  it('where a component is NaN, raises a RangeError', () => {
    expect(() => fromUnitVectors([Number.NaN, 0, 0], [0, 1, 0])).toThrow(RangeError);
  });
});
