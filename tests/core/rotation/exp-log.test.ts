import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { exp, expPure, log, logUnit, power } from '../../../src/core/rotation/exp-log';
import { maxAbsDifference, multiply, type Quaternion } from '../../../src/core/rotation/quaternion';
import { radians } from '../../../src/core/units';
import { maxAbsDifference as maxVectorDifference } from '../../../src/core/vector';
import { DEGREE, unitQuaternion } from './reference';

const anyQuaternion = fc.tuple(
  fc.double({ min: -5, max: 5, noNaN: true }),
  fc.double({ min: -5, max: 5, noNaN: true }),
  fc.double({ min: -5, max: 5, noNaN: true }),
  fc.double({ min: -5, max: 5, noNaN: true }),
) as fc.Arbitrary<Quaternion>;

describe('exp and log', () => {
  it('exp(log q) = q within 1e-14·|q| for any non-zero q (property)', () => {
    fc.assert(
      fc.property(
        anyQuaternion.filter((q) => Math.hypot(...q) > 1e-3),
        (q) => {
          const l = log(q);
          return l !== null && maxAbsDifference(exp(l), q) < 1e-14 * Math.max(1, Math.hypot(...q));
        },
      ),
    );
  });

  it('where q is unit, log q = [0, (α/2)·n] for the rotation by α about n', () => {
    const q = fromAxisAngle([0, 0, 1], radians(120 * DEGREE));
    const l = log(q)!;
    expect(Math.abs(l[0])).toBeLessThan(1e-16);
    expect(maxVectorDifference([l[1], l[2], l[3]], [0, 0, 60 * DEGREE])).toBeLessThan(2e-16);
    expect(maxVectorDifference(logUnit(q), [0, 0, 60 * DEGREE])).toBeLessThan(2e-16);
  });

  it('where q = [e, 0, 0, 0], log is [1, 0, 0, 0]; exp([0, π/2, 0, 0]) = [0, 1, 0, 0], expPure([0, π/2, 0]) = [0, 0, 1, 0]', () => {
    expect(maxAbsDifference(log([Math.E, 0, 0, 0])!, [1, 0, 0, 0])).toBe(0);
    expect(maxAbsDifference(exp([0, Math.PI / 2, 0, 0]), [0, 1, 0, 0])).toBeLessThan(1e-16);
    expect(maxAbsDifference(expPure([0, Math.PI / 2, 0]), [0, 0, 1, 0])).toBeLessThan(1e-16);
  });

  it('log(exp v) = v for pure v with |v| < π (property)', () => {
    const component = fc.double({ min: -1.8, max: 1.8, noNaN: true });
    fc.assert(
      fc.property(component, component, component, (x, y, z) => {
        fc.pre(Math.hypot(x, y, z) < 3);
        return maxVectorDifference(logUnit(expPure([x, y, z])), [x, y, z]) < 1e-14;
      }),
    );
  });

  it('where the vector part is tiny (1e-200), exp and log stay exact (no 0/0)', () => {
    expect(maxAbsDifference(expPure([1e-200, 0, 0]), [1, 1e-200, 0, 0])).toBe(0);
    expect(logUnit([1, 1e-200, 0, 0])).toEqual([1e-200, 0, 0]);
  });

  it('where q = 0, log has no solution: null; where q is a negative real, the axis falls back to x', () => {
    expect(log([0, 0, 0, 0])).toBeNull();
    expect(log([-2, 0, 0, 0])).toEqual([Math.log(2), Math.PI, 0, 0]);
  });

  it('power: q^t turns t times as far about the same axis; q^½·q^½ = q (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const half = power(q, 0.5);
        return maxAbsDifference(multiply(half, half), q) < 1e-14;
      }),
    );
    const q = fromAxisAngle([1, 0, 0], radians(90 * DEGREE));
    expect(
      maxAbsDifference(power(q, 1 / 3), fromAxisAngle([1, 0, 0], radians(30 * DEGREE))),
    ).toBeLessThan(2e-16);
  });

  it('where an input is NaN, raises a RangeError', () => {
    expect(() => exp([Number.NaN, 0, 0, 0])).toThrow(RangeError);
    expect(() => log([1, Number.NaN, 0, 0])).toThrow(RangeError);
    expect(() => expPure([Infinity, 0, 0])).toThrow(RangeError);
    expect(() => power([1, 0, 0, 0], Number.NaN)).toThrow(RangeError);
  });
});
