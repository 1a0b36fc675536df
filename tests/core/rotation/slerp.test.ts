import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween } from '../../../src/core/rotation/angle-between';
import { fromAxisAngle, toAxisAngle } from '../../../src/core/rotation/axis-angle';
import {
  dot,
  IDENTITY,
  maxAbsDifference,
  multiply,
  negate,
  rotationDifference,
  type Quaternion,
} from '../../../src/core/rotation/quaternion';
import { rotateVector } from '../../../src/core/rotation/rotate-vector';
import { toRotationMatrix } from '../../../src/core/rotation/rotation-matrix';
import { slerp, slerpAngularVelocity } from '../../../src/core/rotation/slerp';
import { radians } from '../../../src/core/units';
import { maxAbsDifference as maxVectorDifference } from '../../../src/core/vector';
import { DEGREE, fromThree, normOf, toThree, unitQuaternion } from './reference';

const parameter = fc.double({ min: 0, max: 1, noNaN: true });
const samples = Array.from({ length: 101 }, (_, i) => i / 100);

describe('slerp', () => {
  it('stays on the unit sphere within 6e-16, about 3 ulps, without renormalizing (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        unitQuaternion,
        parameter,
        (a, b, u) => Math.abs(normOf(slerp(a, b, u)) - 1) < 6e-16,
      ),
    );
  });

  it('where the keys are 170° apart, its angle from q₁ grows linearly in u within 1e-15', () => {
    const q1 = fromAxisAngle([0.3, 0.1, -0.5], radians(0.4));
    const q2 = multiply(fromAxisAngle([1, 2, 0.5], radians(170 * DEGREE)), q1);
    for (const u of samples) {
      expect(Math.abs(angleBetween(q1, slerp(q1, q2, u)) - u * 170 * DEGREE)).toBeLessThan(1e-15);
    }
  });

  it('turns at constant angle for any pair: angle(q₁, slerp(u)) = u·angle(q₁, q₂) within 1e-12 (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        unitQuaternion,
        parameter,
        (a, b, u) => Math.abs(angleBetween(a, slerp(a, b, u)) - u * angleBetween(a, b)) < 1e-12,
      ),
    );
  });

  it('is symmetric: slerp(q₁, q₂, u) = ±slerp(q₂, q₁, 1 − u) within 1e-15 (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        unitQuaternion,
        parameter,
        (a, b, u) => rotationDifference(slerp(a, b, u), slerp(b, a, 1 - u)) < 1e-15,
      ),
    );
  });

  it('where u = 0 or 1, returns q₁ and q₂ (or −q₂ on the short way) exactly', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (a, b) => {
        const end = dot(a, b) < 0 ? negate(b) : b;
        return (
          maxAbsDifference(slerp(a, b, 0), a) === 0 && maxAbsDifference(slerp(a, b, 1), end) === 0
        );
      }),
    );
  });

  it('agrees with three.js Quaternion.slerp to 1e-12 where three does not fall back to lerp (dot < 0.9995)', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, parameter, (a, b, u) => {
        fc.pre(Math.abs(dot(a, b)) < 0.9995);
        const peer = fromThree(toThree(a).slerp(toThree(b), u));
        return maxAbsDifference(slerp(a, b, u), peer) < 1e-12;
      }),
    );
  });

  it('double cover: q₂ and −q₂ give the same path (shortest), and the same rotation matrices', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, parameter, (a, b, u) => {
        const m1 = toRotationMatrix(slerp(a, b, u));
        const m2 = toRotationMatrix(slerp(a, negate(b), u));
        return m1.every((entry, i) => Math.abs(entry - m2[i]!) < 1e-15);
      }),
    );
  });

  it('where the keys are 250° apart about y, the short path turns 110° the other way and the long path 250°', () => {
    const q1 = IDENTITY;
    const q2 = fromAxisAngle([0, 1, 0], radians(250 * DEGREE));
    const short = toAxisAngle(slerp(q1, q2, 0.5));
    expect(short.angle).toBeCloseTo(55 * DEGREE, 14);
    expect(maxVectorDifference(short.axis, [0, -1, 0])).toBeLessThan(1e-15);
    const long = toAxisAngle(slerp(q1, q2, 0.5, { longPath: true }));
    expect(long.angle).toBeCloseTo(125 * DEGREE, 14);
    expect(maxVectorDifference(long.axis, [0, 1, 0])).toBeLessThan(1e-15);
  });

  it('where the keys are 170° apart, the long path is the 190° turn the other way round', () => {
    const q2 = fromAxisAngle([0, 0, 1], radians(170 * DEGREE));
    for (const u of samples) {
      const q = slerp(IDENTITY, q2, u, { longPath: true });
      // Rotation by −190°·u about z, i.e. the x axis goes clockwise.
      const expected = fromAxisAngle([0, 0, 1], radians(-190 * DEGREE * u));
      expect(rotationDifference(q, expected)).toBeLessThan(1e-15);
    }
  });

  it('where the rotation is exactly 180° (θ = 90° on S³), both paths are half turns, in opposite senses', () => {
    const q2 = fromAxisAngle([1, 0, 0], radians(Math.PI));
    const short = slerp(IDENTITY, q2, 0.5);
    const long = slerp(IDENTITY, q2, 0.5, { longPath: true });
    expect(rotationDifference(short, fromAxisAngle([1, 0, 0], radians(Math.PI / 2)))).toBeLessThan(
      3e-16,
    );
    expect(rotationDifference(long, fromAxisAngle([1, 0, 0], radians(-Math.PI / 2)))).toBeLessThan(
      3e-16,
    );
  });

  it('where the keys are 1e-9 rad apart (below SLERP_SMALL_ANGLE), the nlerp fallback still turns linearly within 1e-22', () => {
    const q2 = fromAxisAngle([0, 1, 0], radians(1e-9));
    for (const u of samples) {
      const q = slerp(IDENTITY, q2, u);
      expect(Math.abs(normOf(q) - 1)).toBeLessThan(2e-16);
      expect(Math.abs(angleBetween(IDENTITY, q) - u * 1e-9)).toBeLessThan(1e-22);
    }
  });

  it('where the keys are 1e-5 rad apart (above the threshold), the atan2 angle keeps slerp linear within 1e-20', () => {
    const q2 = fromAxisAngle([0, 1, 0], radians(1e-5));
    for (const u of samples) {
      expect(Math.abs(angleBetween(IDENTITY, slerp(IDENTITY, q2, u)) - u * 1e-5)).toBeLessThan(
        1e-20,
      );
    }
  });

  it('where the keys are identical, returns the key for every u', () => {
    const q = fromAxisAngle([1, 1, 1], radians(1));
    for (const u of samples) expect(maxAbsDifference(slerp(q, q, u), q)).toBeLessThan(2e-16);
  });

  it("where the long path joins a rotation to itself (q₂′ = −q₁), makes one full turn about q₁'s own x axis", () => {
    const q = fromAxisAngle([0, 0, 1], radians(0.8));
    for (const u of samples) {
      const expected = multiply(q, fromAxisAngle([1, 0, 0], radians(2 * Math.PI * u)));
      expect(maxAbsDifference(slerp(q, q, u, { longPath: true }), expected)).toBeLessThan(1e-15);
    }
    expect(maxAbsDifference(slerp(q, q, 1, { longPath: true }), negate(q))).toBe(0);
  });

  it('where the long path ends 1e-8 rad from the antipode, follows the true great circle (no fallback axis)', () => {
    const q1 = IDENTITY;
    const q2 = fromAxisAngle([0, 1, 0], radians(1e-8)); // long path: 2π − 1e-8 about y
    const q = slerp(q1, q2, 0.5, { longPath: true });
    expect(
      rotationDifference(q, fromAxisAngle([0, 1, 0], radians(-(Math.PI - 0.5e-8)))),
    ).toBeLessThan(1e-15);
  });

  it('where an input is NaN or infinite, raises a RangeError', () => {
    expect(() => slerp(IDENTITY, IDENTITY, Number.NaN)).toThrow(RangeError);
    expect(() => slerp([Number.NaN, 0, 0, 0], IDENTITY, 0.5)).toThrow(RangeError);
    expect(() => slerp(IDENTITY, [1, 0, Infinity, 0], 0.5)).toThrow(/q2/);
  });
});

describe('slerpAngularVelocity', () => {
  it('is 2θ about the axis of q₂q₁*: 170° about z gives [0, 0, 170°] per unit u', () => {
    const q2 = fromAxisAngle([0, 0, 1], radians(170 * DEGREE));
    expect(
      maxVectorDifference(slerpAngularVelocity(IDENTITY, q2), [0, 0, 170 * DEGREE]),
    ).toBeLessThan(1e-15);
    expect(
      maxVectorDifference(slerpAngularVelocity(IDENTITY, q2, { longPath: true }), [
        0,
        0,
        -190 * DEGREE,
      ]),
    ).toBeLessThan(1e-14);
  });

  it('agrees with a central difference of slerp within 1e-8 (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        unitQuaternion,
        fc.double({ min: 0.1, max: 0.9, noNaN: true }),
        (a, b, u) => {
          const h = 1e-5;
          const ahead = slerp(a, b, u + h);
          const behind = slerp(a, b, u - h);
          const q = slerp(a, b, u);
          const derivative = ahead.map(
            (c, i) => (c - behind[i]!) / (2 * h),
          ) as unknown as Quaternion;
          const product = multiply(derivative, [q[0], -q[1], -q[2], -q[3]]);
          const numeric = [2 * product[1], 2 * product[2], 2 * product[3]] as const;
          return maxVectorDifference(slerpAngularVelocity(a, b), numeric) < 1e-8;
        },
      ),
    );
  });

  it("where the long path joins equal rotations, is 2π about the key's own x axis", () => {
    const q = fromAxisAngle([0, 0, 1], radians(Math.PI / 2));
    const w = slerpAngularVelocity(q, q, { longPath: true });
    expect(maxVectorDifference(w, rotateVector(q, [2 * Math.PI, 0, 0]))).toBeLessThan(1e-15);
  });
});
