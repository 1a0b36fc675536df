import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { maxAbsDifference, multiply, type Quaternion } from '../../../src/core/rotation/quaternion';
import { slerp } from '../../../src/core/rotation/slerp';
import { slerpWithDerivative } from '../../../src/core/rotation/slerp-derivative';
import { radians } from '../../../src/core/units';
import { unitQuaternion } from './reference';

const turn = (axis: readonly [number, number, number], rate: number) => (h: number) =>
  fromAxisAngle(axis, radians(rate * h));
/** Moving ends a(h) = A·R₁(h), b(h) = B·R₂(h) and their exact derivatives. */
const moving = (base: Quaternion, axis: readonly [number, number, number], rate: number) => {
  const r = turn(axis, rate);
  const length = Math.hypot(...axis);
  return {
    at: (h: number) => multiply(base, r(h)),
    rate: (h: number) =>
      multiply(multiply(base, r(h)), [
        0,
        (axis[0] * rate) / (2 * length),
        (axis[1] * rate) / (2 * length),
        (axis[2] * rate) / (2 * length),
      ]),
  };
};
const richardson = (f: (h: number) => Quaternion, h: number): Quaternion => {
  const central = (d: number) => f(h + d).map((v, k) => (v - f(h - d)[k]!) / (2 * d));
  const coarse = central(1e-3);
  const fine = central(5e-4);
  return fine.map((v, k) => (4 * v - coarse[k]!) / 3) as unknown as Quaternion;
};

describe('slerpWithDerivative', () => {
  it('where the ends are fixed, the value is the lecture slerp within 1e-15 (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        unitQuaternion,
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b, t) => {
          const aligned =
            a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0
              ? (b.map((c) => -c) as unknown as Quaternion)
              : b;
          const { value } = slerpWithDerivative(a, [0, 0, 0, 0], aligned, [0, 0, 0, 0], t, 1);
          return maxAbsDifference(value, slerp(a, aligned, t)) < 1e-15;
        },
      ),
    );
  });

  it('where both ends and t move, the derivative agrees with Richardson differences within 1e-10', () => {
    const a = moving(fromAxisAngle([1, 0, 0], radians(0.4)), [0, 1, 0], 0.7);
    const b = moving(fromAxisAngle([0, 1, 1], radians(1.3)), [1, 0, 1], -0.5);
    const t = (h: number) => 2 * h * (1 - h);
    const f = (h: number) =>
      slerpWithDerivative(a.at(h), a.rate(h), b.at(h), b.rate(h), t(h), 2 - 4 * h);
    for (const h of [0.1, 0.35, 0.6, 0.9]) {
      expect(
        maxAbsDifference(
          f(h).derivative,
          richardson((x) => f(x).value, h),
        ),
      ).toBeLessThan(1e-10);
    }
  });

  it('where the ends coincide (a = b, θ = 0) but move apart, the derivative is still exact (no 0/0)', () => {
    const base = fromAxisAngle([0.3, 0.4, 0.5], radians(0.9));
    const a = moving(base, [0, 0, 1], 0.8);
    const b = moving(base, [1, 0, 0], -0.6);
    const f = (h: number) => slerpWithDerivative(a.at(h), a.rate(h), b.at(h), b.rate(h), 0.3, 0);
    const atZero = f(0);
    expect(maxAbsDifference(atZero.value, base)).toBeLessThan(2e-16);
    // One-sided limit check: the derivative at 0 equals the lerp of the end rates (first order).
    const expected = a
      .rate(0)
      .map((c, k) => 0.7 * c + 0.3 * b.rate(0)[k]!) as unknown as Quaternion;
    expect(maxAbsDifference(atZero.derivative, expected)).toBeLessThan(1e-15);
    expect(
      maxAbsDifference(
        f(0.2).derivative,
        richardson((x) => f(x).value, 0.2),
      ),
    ).toBeLessThan(1e-10);
  });

  it('where t = 0 or 1, returns a or b exactly', () => {
    const a = fromAxisAngle([1, 0, 0], radians(0.4));
    const b = fromAxisAngle([0, 1, 0], radians(0.4));
    expect(slerpWithDerivative(a, [0, 0, 0, 0], b, [0, 0, 0, 0], 0, 1).value).toBe(a);
    expect(slerpWithDerivative(a, [0, 0, 0, 0], b, [0, 0, 0, 0], 1, 1).value).toBe(b);
  });

  it("where the ends are antipodal (b = −a), turns about a's own x axis like slerp", () => {
    const a = fromAxisAngle([0, 0, 1], radians(0.6));
    const b = a.map((c) => -c) as unknown as Quaternion;
    const { value } = slerpWithDerivative(a, [0, 0, 0, 0], b, [0, 0, 0, 0], 0.25, 1);
    expect(maxAbsDifference(value, slerp(a, a, 0.25, { longPath: true }))).toBeLessThan(1e-15);
  });
});
