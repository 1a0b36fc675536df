import { describe, expect, it } from 'vitest';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import {
  angleTable,
  timeAtAngle,
  withConstantAngularSpeed,
} from '../../../src/core/rotation/constant-angular-speed';
import { createKeyInterpolator } from '../../../src/core/rotation/interpolate-keys';
import { angleBetween } from '../../../src/core/rotation/angle-between';
import { angularVelocity } from '../../../src/core/rotation/angular-velocity';
import { maxAbsDifference, type Quaternion } from '../../../src/core/rotation/quaternion';
import { radians } from '../../../src/core/units';
import { vectorLength } from './reference';

const keys = [
  { time: 0, q: [1, 0, 0, 0] as const },
  { time: 1, q: fromAxisAngle([0, 1, 0], radians(1.2)) },
  { time: 3, q: fromAxisAngle([1, 1, 0], radians(2.0)) },
  { time: 4, q: fromAxisAngle([0, 0, 1], radians(0.5)) },
];

describe('angle table and its inverse', () => {
  it('where the curve is a slerp chain, the total angle is the sum of the key-to-key angles (1e-13)', () => {
    const chain = createKeyInterpolator(keys, 'slerp');
    let sum = 0;
    for (let i = 1; i < keys.length; i += 1) sum += angleBetween(keys[i - 1]!.q, keys[i]!.q);
    expect(Math.abs(angleTable(chain).totalAngle - sum)).toBeLessThan(1e-13 * sum);
  });

  it('where the curve is squad, A(timeAtAngle(a)) = a: the inverse is consistent within 1e-12', () => {
    const curve = createKeyInterpolator(keys, 'squad');
    const table = angleTable(curve);
    const coarse = angleTable({ ...curve, breakpoints: curve.breakpoints });
    expect(coarse.totalAngle).toBe(table.totalAngle);
    for (const fraction of [0.1, 0.25, 0.5, 0.8, 0.99]) {
      const angle = fraction * table.totalAngle;
      const time = timeAtAngle(curve, table, angle);
      // Re-integrate from the start to `time` with a fresh table of the curve cut there.
      const cut = angleTable({
        ...curve,
        breakpoints: [...curve.breakpoints.filter((t) => t < time), time],
      });
      expect(Math.abs(cut.totalAngle - angle)).toBeLessThan(1e-12);
    }
  });

  it('where the angle is outside [0, total], clamps to the ends', () => {
    const curve = createKeyInterpolator(keys, 'bezier');
    const table = angleTable(curve);
    expect(timeAtAngle(curve, table, -1)).toBe(0);
    expect(timeAtAngle(curve, table, table.totalAngle + 1)).toBeCloseTo(4, 12);
  });
});

describe('withConstantAngularSpeed', () => {
  for (const method of ['squad', 'bezier', 'slerp', 'nlerp'] as const) {
    it(`where the curve is ${method}, |ω| is the constant A/(t₁ − t₀) within 1e-12`, () => {
      const curve = createKeyInterpolator(keys, method);
      const total = angleTable(curve).totalAngle;
      const uniform = withConstantAngularSpeed(curve);
      for (const time of [0, 0.3, 1, 1.7, 2.2, 3, 3.6, 4]) {
        expect(Math.abs(vectorLength(uniform.angularVelocity(time)) - total / 4)).toBeLessThan(
          1e-12,
        );
      }
    });
  }

  it('where the curve is squad, the angle turned grows linearly in time (1e-13 rad over a 1e-4 step)', () => {
    // Over a step the geodesic between the ends is shorter than the path by O(step³·curvature):
    // measured 1.8e-8, 1.8e-11, 1.8e-14 for steps 1e-2, 1e-3, 1e-4 at t = 1.5 (cubic, geometric).
    const uniform = withConstantAngularSpeed(createKeyInterpolator(keys, 'squad'));
    const total = angleTable(uniform).totalAngle;
    for (const time of [0.5, 1.5, 2.5, 3.5]) {
      const step = angleBetween(uniform.at(time), uniform.at(time + 1e-4));
      expect(Math.abs(step - (total / 4) * 1e-4)).toBeLessThan(1e-13);
    }
  });

  it('where the curve is bezier, ω agrees with a central difference of the reparametrized orientation within 1e-7', () => {
    const uniform = withConstantAngularSpeed(createKeyInterpolator(keys, 'bezier'));
    const step = 1e-5;
    for (const time of [0.4, 1.3, 2.6, 3.4]) {
      const ahead = uniform.at(time + step);
      const behind = uniform.at(time - step);
      const q = uniform.at(time);
      const derivative = ahead.map(
        (c, i) => (c - behind[i]!) / (2 * step),
      ) as unknown as Quaternion;
      const numeric = angularVelocity(q, derivative);
      const w = uniform.angularVelocity(time);
      expect(Math.hypot(w[0] - numeric[0], w[1] - numeric[1], w[2] - numeric[2])).toBeLessThan(
        1e-7,
      );
    }
  });

  it('visits the same orientations: the ends are the first and last keys exactly', () => {
    const uniform = withConstantAngularSpeed(createKeyInterpolator(keys, 'bezier'));
    expect(maxAbsDifference(uniform.at(0), keys[0]!.q)).toBe(0);
    expect(maxAbsDifference(uniform.at(4), keys[3]!.q)).toBe(0);
    expect(uniform.breakpoints).toEqual([0, 4]);
  });

  it('where lerp passes through the zero quaternion (long path between equal keys), the noise in |ω| does not stall the table (regression)', () => {
    const q = keys[1]!.q;
    const curve = createKeyInterpolator(
      [
        { time: 0, q: [1, 0, 0, 0] },
        { time: 1, q },
        { time: 2, q },
      ],
      'lerp',
      { longPath: true },
    );
    const table = angleTable(curve);
    expect(table.leaves.length).toBeLessThan(5000);
    // The last segment turns by round-off only: the whole angle is the first segment's long way,
    // plus the integrated noise (measured 1.4e-9 rad, cut off by the leaf budget).
    expect(Math.abs(table.totalAngle - (2 * Math.PI - 1.2))).toBeLessThan(1e-8);
  });

  it('where the keys are all equal (no turn), returns the curve unchanged', () => {
    const q = keys[1]!.q;
    const still = createKeyInterpolator(
      [
        { time: 0, q },
        { time: 2, q },
      ],
      'squad',
    );
    expect(withConstantAngularSpeed(still)).toBe(still);
  });
});
