import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Euler, Matrix4, Quaternion as ThreeQuaternion } from 'three';
import { EULER_ORDERS, fromEuler, toEuler } from '../../../src/core/rotation/euler';
import { maxAbsDifference, rotationDifference } from '../../../src/core/rotation/quaternion';
import { toRotationMatrix } from '../../../src/core/rotation/rotation-matrix';
import { radians } from '../../../src/core/units';
import { DEGREE, fromThree, toThree, unitQuaternion } from './reference';

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

describe('fromEuler against three.js Quaternion.setFromEuler', () => {
  for (const order of EULER_ORDERS) {
    it(`where the order is ${order}, agrees to 1e-15 for random angles (property)`, () => {
      fc.assert(
        fc.property(angle, angle, angle, (x, y, z) => {
          const peer = fromThree(new ThreeQuaternion().setFromEuler(new Euler(x, y, z, order)));
          const q = fromEuler({ x: radians(x), y: radians(y), z: radians(z), order });
          return maxAbsDifference(q, peer) < 1e-15;
        }),
      );
    });
  }

  it('where only one angle is non-zero, gives the rotation about that axis in every order', () => {
    for (const order of EULER_ORDERS) {
      const q = fromEuler({ x: radians(0), y: radians(90 * DEGREE), z: radians(0), order });
      expect(maxAbsDifference(q, [Math.SQRT1_2, 0, Math.SQRT1_2, 0])).toBeLessThan(2e-16);
    }
  });

  it('where an angle is NaN, raises a RangeError', () => {
    expect(() =>
      fromEuler({ x: radians(Number.NaN), y: radians(0), z: radians(0), order: 'XYZ' }),
    ).toThrow(/euler.x/);
  });
});

describe('toEuler against three.js Euler.setFromQuaternion', () => {
  for (const order of EULER_ORDERS) {
    it(`where the order is ${order}, agrees to 1e-12 for random rotations (property)`, () => {
      fc.assert(
        fc.property(unitQuaternion, (q) => {
          const peer = new Euler().setFromQuaternion(toThree(q), order);
          const e = toEuler(q, order);
          return (
            Math.abs(e.x - peer.x) < 1e-12 &&
            Math.abs(e.y - peer.y) < 1e-12 &&
            Math.abs(e.z - peer.z) < 1e-12 &&
            e.order === order
          );
        }),
      );
    });

    it(`where the order is ${order}, the round trip fromEuler(toEuler(q)) = ±q within 1e-15/cos(middle angle)`, () => {
      // The outer angles come from atan2 of entries that shrink like the middle angle's cosine, so
      // their error grows like 1/cos; within gimbal lock (|cos| ≤ 4.5e-4) the decomposition takes
      // cos = 0, which misplaces the rotation by up to |cos|.
      // The matrix entry that is ± the middle angle's sine, per order.
      const sineEntry = { XYZ: 2, YXZ: 5, ZXY: 7, ZYX: 6, YZX: 3, XZY: 1 } as const;
      fc.assert(
        fc.property(unitQuaternion, (q) => {
          const e = toEuler(q, order);
          const sine = Math.min(1, Math.abs(toRotationMatrix(q)[sineEntry[order]]));
          const cosine = Math.sqrt((1 - sine) * (1 + sine));
          // At lock, the entry's own round-off (1e-16) hides a cosine up to √2e-16 ≈ 1.5e-8.
          const bound = sine >= 0.9999999 ? cosine + 3e-8 : 1e-15 / cosine + 1e-15;
          return rotationDifference(fromEuler(e), q) < bound;
        }),
      );
    });

    it(`where the order is ${order} and the middle angle is within ±90°, recovers the angles and equals three.js's`, () => {
      const e = new Euler(0.3, -1.1, 1.2, order);
      const q = fromThree(new ThreeQuaternion().setFromEuler(e));
      const back = toEuler(q, order);
      const peer = new Euler().setFromRotationMatrix(
        new Matrix4().makeRotationFromQuaternion(toThree(q)),
        order,
      );
      expect(Math.abs(back.x - peer.x)).toBeLessThan(1e-12);
      expect(Math.abs(back.y - peer.y)).toBeLessThan(1e-12);
      expect(Math.abs(back.z - peer.z)).toBeLessThan(1e-12);
      expect(back.x).toBeCloseTo(0.3, 12);
      expect(back.y).toBeCloseTo(-1.1, 12);
      expect(back.z).toBeCloseTo(1.2, 12);
    });
  }

  it('where the middle angle is ±90° (gimbal lock), zeroes the last angle like three.js and keeps the rotation', () => {
    const middle: Record<string, 'x' | 'y' | 'z'> = {
      XYZ: 'y',
      YXZ: 'x',
      ZXY: 'x',
      ZYX: 'y',
      YZX: 'z',
      XZY: 'z',
    };
    const last: Record<string, 'x' | 'y' | 'z'> = {
      XYZ: 'z',
      YXZ: 'z',
      ZXY: 'y',
      ZYX: 'x',
      YZX: 'x',
      XZY: 'y',
    };
    for (const order of EULER_ORDERS) {
      for (const sign of [1, -1]) {
        const angles = { x: 0.4, y: 0.7, z: -0.2 };
        angles[middle[order]!] = (sign * Math.PI) / 2;
        const q = fromEuler({
          x: radians(angles.x),
          y: radians(angles.y),
          z: radians(angles.z),
          order,
        });
        const e = toEuler(q, order);
        const peer = new Euler().setFromQuaternion(toThree(q), order);
        expect(e[last[order]!]).toBe(0);
        expect(
          Math.abs(e.x - peer.x) + Math.abs(e.y - peer.y) + Math.abs(e.z - peer.z),
        ).toBeLessThan(1e-12);
        // One degree of freedom is lost, the rotation is not: ±q back within 1e-7.
        expect(rotationDifference(fromEuler(e), q)).toBeLessThan(1e-7);
      }
    }
  });
});
