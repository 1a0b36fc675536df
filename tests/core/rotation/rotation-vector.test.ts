import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween } from '../../../src/core/rotation/angle-between';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { exp } from '../../../src/core/rotation/exp-log';
import {
  IDENTITY,
  multiply,
  rotationDifference,
  type Quaternion,
} from '../../../src/core/rotation/quaternion';
import { angleFrom, rotationVector } from '../../../src/core/rotation/rotation-vector';
import { degrees, toRadians } from '../../../src/core/units';
import type { Vec3 } from '../../../src/core/vector';
import { DEGREE, unitQuaternion } from './reference';

/** The rotation by `angle` degrees about `axis`. */
const rotationDegrees = (axis: Vec3, angle: number): Quaternion =>
  fromAxisAngle(axis, toRadians(degrees(angle)));

describe('rotationVector: S³ as the ball of radius 2π', () => {
  it('is θ·n for a rotation by θ about n, relative to the reference', () => {
    const q = rotationDegrees([0, 0, 1], 90);
    const r = rotationVector(IDENTITY, q);
    expect(r[0]).toBeCloseTo(0, 15);
    expect(r[2]).toBeCloseTo(Math.PI / 2, 14);
    // Relative to a reference: q₁*·q₂ for two rotations about one axis is their difference.
    const relative = rotationVector(rotationDegrees([0, 0, 1], 30), q);
    expect(relative[2]).toBeCloseTo(60 * DEGREE, 14);
  });

  it('sends −q to the opposite side at 2π − θ: the other sheet of the double cover', () => {
    const q = rotationDegrees([0, 1, 0], 170);
    const minus: Quaternion = [-q[0], -q[1], -q[2], -q[3]];
    expect(rotationVector(IDENTITY, q)[1]).toBeCloseTo(170 * DEGREE, 14);
    expect(rotationVector(IDENTITY, minus)[1]).toBeCloseTo(-190 * DEGREE, 14);
    expect(angleFrom(IDENTITY, minus)).toBeCloseTo(190 * DEGREE, 14);
  });

  it('keeps full accuracy near the identity, where acos would lose half the digits', () => {
    const tiny = 1e-9;
    expect(angleFrom(IDENTITY, rotationDegrees([1, 0, 0], tiny / DEGREE))).toBeCloseTo(tiny, 22);
  });
});

describe('rotationVector as the log map at the reference', () => {
  it('is inverted by exp: reference · exp(r/2) = q to 1e-14 (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (reference, q) => {
        const [x, y, z] = rotationVector(reference, q);
        const back = multiply(reference, exp([0, x / 2, y / 2, z / 2]));
        return rotationDifference(back, q) < 1e-14;
      }),
    );
  });

  it('angleFrom is angleBetween or 2π minus it, by the sign of q (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (reference, q) => {
        const angle = angleFrom(reference, q);
        const shorter = angleBetween(reference, q);
        return Math.min(Math.abs(angle - shorter), Math.abs(2 * Math.PI - angle - shorter)) < 1e-14;
      }),
    );
  });

  it('where q = −reference (θ = 2π, no axis), returns 2π·x̂ on the outer sphere', () => {
    const r = rotationVector(IDENTITY, [-1, 0, 0, 0]);
    expect(r).toEqual([2 * Math.PI, 0, 0]);
  });

  it('refuses NaN and Infinity with a RangeError', () => {
    expect(() => rotationVector(IDENTITY, [Number.NaN, 0, 0, 0])).toThrow(RangeError);
    expect(() => rotationVector([Infinity, 0, 0, 0], IDENTITY)).toThrow(RangeError);
  });
});
