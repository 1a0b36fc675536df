import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Vector3 } from 'three';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { multiply, negate } from '../../../src/core/rotation/quaternion';
import { rotateVector } from '../../../src/core/rotation/rotate-vector';
import { toRotationMatrix } from '../../../src/core/rotation/rotation-matrix';
import { radians } from '../../../src/core/units';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';
import { DEGREE, toThree, unitQuaternion, vector, vectorLength } from './reference';

describe('rotateVector', () => {
  it('agrees with three.js Vector3.applyQuaternion to 1e-13 for |v| ≤ 100 (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, vector, (q, v) => {
        const peer = new Vector3(...v).applyQuaternion(toThree(q));
        return maxAbsDifference(rotateVector(q, v), [peer.x, peer.y, peer.z]) < 1e-13;
      }),
    );
  });

  it('preserves length: ||q v q*| − |v|| ≤ 1e-15·|v| (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        vector,
        (q, v) =>
          Math.abs(vectorLength(rotateVector(q, v)) - vectorLength(v)) <=
          1e-15 * vectorLength(v) + 1e-300,
      ),
    );
  });

  it('agrees with the rotation matrix M v to 1e-13 (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, vector, (q, v) => {
        const m = toRotationMatrix(q);
        const mv: Vec3 = [
          m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
          m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2],
        ];
        return maxAbsDifference(rotateVector(q, v), mv) < 1e-13;
      }),
    );
  });

  it('where q = 90° about z, maps x to y and y to −x', () => {
    const q = fromAxisAngle([0, 0, 1], radians(90 * DEGREE));
    expect(maxAbsDifference(rotateVector(q, [1, 0, 0]), [0, 1, 0])).toBeLessThan(3e-16);
    expect(maxAbsDifference(rotateVector(q, [0, 1, 0]), [-1, 0, 0])).toBeLessThan(3e-16);
  });

  it('where q and −q are given, rotates the same way (double cover); ab rotates by b first', () => {
    const a = fromAxisAngle([0, 0, 1], radians(90 * DEGREE));
    const b = fromAxisAngle([1, 0, 0], radians(90 * DEGREE));
    const v: Vec3 = [0, 1, 0];
    expect(maxAbsDifference(rotateVector(negate(a), v), rotateVector(a, v))).toBeLessThan(1e-16);
    expect(
      maxAbsDifference(rotateVector(multiply(a, b), v), rotateVector(a, rotateVector(b, v))),
    ).toBeLessThan(1e-15);
  });

  it('where q or v has a NaN, raises a RangeError', () => {
    expect(() => rotateVector([Number.NaN, 0, 0, 0], [1, 0, 0])).toThrow(RangeError);
    expect(() => rotateVector([1, 0, 0, 0], [1, Number.NaN, 0])).toThrow(RangeError);
  });
});
