import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Euler, Quaternion as ThreeQuaternion } from 'three';
import { facingRotation } from '../../../src/core/rotation/facing-rotation';
import { maxAbsDifference } from '../../../src/core/rotation/quaternion';
import { rotateVector } from '../../../src/core/rotation/rotate-vector';
import type { Vec3 } from '../../../src/core/vector';
import { fromThree, normOf as norm, vector } from './reference';

describe('facingRotation', () => {
  it('turns +Z to any direction, including straight up and down (yaw 0 there)', () => {
    const directions: Vec3[] = [
      [0, 0, 1],
      [0, 0, -1],
      [1, 0, 0],
      [0, 1, 0],
      [0, -1, 0],
      [0.6, -0.8, 0],
      [0.48, 0.6, 0.64],
    ];
    for (const direction of directions) {
      const q = facingRotation(direction);
      expect(norm(q)).toBeCloseTo(1, 15);
      rotateVector(q, [0, 0, 1]).forEach((x, i) => expect(x).toBeCloseTo(direction[i]!, 15));
    }
    expect(facingRotation([0, 1, 0])[2]).toBe(0);
  });
});

describe('facingRotation against three.js and its invariants', () => {
  it('equals three.js Euler(pitch, yaw, 0, "YXZ") to 1e-15 for any direction (property)', () => {
    fc.assert(
      fc.property(
        vector.filter((v) => Math.hypot(v[0], v[2]) > 1e-6),
        (v) => {
          const pitch = Math.atan2(-v[1], Math.hypot(v[0], v[2]));
          const yaw = Math.atan2(v[0], v[2]);
          const peer = fromThree(
            new ThreeQuaternion().setFromEuler(new Euler(pitch, yaw, 0, 'YXZ')),
          );
          return maxAbsDifference(facingRotation(v), peer) < 1e-15;
        },
      ),
    );
  });

  it('keeps the body x axis horizontal and turns +Z onto v/|v|, for any length of v (property)', () => {
    fc.assert(
      fc.property(
        vector.filter((v) => Math.hypot(...v) > 1e-6),
        (v) => {
          const q = facingRotation(v);
          const length = Math.hypot(...v);
          const forward = rotateVector(q, [0, 0, 1]);
          return (
            Math.abs(norm(q) - 1) < 1e-15 &&
            Math.abs(rotateVector(q, [1, 0, 0])[1]) < 1e-15 &&
            forward.every((x, i) => Math.abs(x - v[i]! / length) < 1e-14)
          );
        },
      ),
    );
  });

  it('where the direction is the zero vector, gives the identity', () => {
    const q = facingRotation([0, 0, 0]);
    expect(maxAbsDifference(q, [1, 0, 0, 0])).toBe(0);
  });

  it('refuses NaN and Infinity with a RangeError', () => {
    expect(() => facingRotation([Number.NaN, 0, 1])).toThrow(RangeError);
    expect(() => facingRotation([0, Infinity, 1])).toThrow(RangeError);
  });
});
