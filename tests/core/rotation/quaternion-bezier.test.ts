import { describe, expect, it } from 'vitest';
import { angularVelocity } from '../../../src/core/rotation/angular-velocity';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { fixKeySigns } from '../../../src/core/rotation/key-signs';
import { maxAbsDifference, type Quaternion } from '../../../src/core/rotation/quaternion';
import {
  bezierControls,
  quaternionBezier,
  quaternionBezierWithDerivative,
} from '../../../src/core/rotation/quaternion-bezier';
import { slerp } from '../../../src/core/rotation/slerp';
import { radians } from '../../../src/core/units';
import { maxAbsDifference as maxVectorDifference, type Vec3 } from '../../../src/core/vector';
import { normOf } from './reference';

const keys = fixKeySigns([
  [1, 0, 0, 0],
  fromAxisAngle([0, 1, 0], radians(1.2)),
  fromAxisAngle([1, 1, 0], radians(2.0)),
  fromAxisAngle([0, 0, 1], radians(0.5)),
  fromAxisAngle([1, -1, 1], radians(1.0)),
]);
const samples = Array.from({ length: 101 }, (_, i) => i / 100);

// Shoemake's construction written out literally, as an independent reference.
const dot4 = (p: Quaternion, q: Quaternion) =>
  p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
const double = (p: Quaternion, q: Quaternion): Quaternion =>
  q.map((c, i) => 2 * dot4(p, q) * c - p[i]!) as unknown as Quaternion;
const bisect = (p: Quaternion, q: Quaternion): Quaternion => {
  const sum = p.map((c, i) => c + q[i]!) as unknown as Quaternion;
  const length = normOf(sum);
  return sum.map((c) => c / length) as unknown as Quaternion;
};

describe('quaternion Bézier', () => {
  it("where the keys are equally spaced, the control points are Shoemake's double/bisect aᵢ and bᵢ", () => {
    const controls = bezierControls(keys, [0, 1, 2, 3, 4]);
    for (let i = 1; i + 1 < keys.length; i += 1) {
      const aBar = bisect(double(keys[i - 1]!, keys[i]!), keys[i + 1]!);
      const a = slerp(keys[i]!, aBar, 1 / 3);
      const b = double(a, keys[i]!);
      expect(maxAbsDifference(controls.after[i]!, a)).toBeLessThan(1e-15);
      expect(maxAbsDifference(controls.before[i]!, b)).toBeLessThan(1e-15);
    }
  });

  it('where h = 0 or 1, returns the end keys exactly; stays on the unit sphere within 1e-15', () => {
    const c = bezierControls(keys, [0, 1, 2, 3, 4]);
    expect(quaternionBezier(keys[1]!, c.after[1]!, c.before[2]!, keys[2]!, 0)).toEqual(keys[1]);
    expect(quaternionBezier(keys[1]!, c.after[1]!, c.before[2]!, keys[2]!, 1)).toEqual(keys[2]);
    for (const h of samples) {
      const q = quaternionBezier(keys[1]!, c.after[1]!, c.before[2]!, keys[2]!, h);
      expect(Math.abs(normOf(q) - 1)).toBeLessThan(1e-15);
    }
  });

  it('where the keys are unequally spaced in time, the angular velocity in time is continuous at every key (jump < 1e-14)', () => {
    const times = [0, 1, 3, 3.5, 6];
    const c = bezierControls(keys, times);
    const velocity = (i: number, h: number): Vec3 => {
      const { value, derivative } = quaternionBezierWithDerivative(
        keys[i]!,
        c.after[i]!,
        c.before[i + 1]!,
        keys[i + 1]!,
        h,
      );
      const span = times[i + 1]! - times[i]!;
      const w = angularVelocity(value, derivative);
      return [w[0] / span, w[1] / span, w[2] / span];
    };
    for (let i = 1; i + 1 < keys.length; i += 1) {
      expect(maxVectorDifference(velocity(i - 1, 1), velocity(i, 0))).toBeLessThan(1e-14);
    }
  });

  it('where the derivative is exact, it agrees with a Richardson-extrapolated central difference within 1e-10', () => {
    const c = bezierControls(keys, [0, 1, 3, 3.5, 6]);
    const at = (h: number) =>
      quaternionBezierWithDerivative(keys[2]!, c.after[2]!, c.before[3]!, keys[3]!, h);
    for (const h of [0.05, 0.3, 0.5, 0.77, 0.95]) {
      const central = (d: number) =>
        at(h + d).value.map((v, k) => (v - at(h - d).value[k]!) / (2 * d));
      const coarse = central(1e-3);
      const fine = central(5e-4);
      const extrapolated = fine.map((v, k) => (4 * v - coarse[k]!) / 3) as unknown as Quaternion;
      expect(maxAbsDifference(at(h).derivative, extrapolated)).toBeLessThan(1e-10);
    }
  });

  it('where there are only two keys, the control points sit at ⅓ and ⅔ of the arc and the curve is slerp', () => {
    const pair: [Quaternion, Quaternion] = [keys[0]!, keys[2]!];
    const c = bezierControls(pair, [0, 1]);
    expect(maxAbsDifference(c.after[0]!, slerp(pair[0], pair[1], 1 / 3))).toBeLessThan(1e-15);
    expect(maxAbsDifference(c.before[1]!, slerp(pair[0], pair[1], 2 / 3))).toBeLessThan(1e-15);
    for (const h of samples) {
      const q = quaternionBezier(pair[0], c.after[0]!, c.before[1]!, pair[1], h);
      expect(maxAbsDifference(q, slerp(pair[0], pair[1], h))).toBeLessThan(1e-15);
    }
  });

  it('where an input is NaN, raises a RangeError', () => {
    const q = keys[0]!;
    expect(() => quaternionBezier(q, q, q, q, Number.NaN)).toThrow(RangeError);
    expect(() => quaternionBezier(q, [Number.NaN, 0, 0, 0], q, q, 0.5)).toThrow(/p1/);
  });
});
