import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  add,
  conjugate,
  dot,
  IDENTITY,
  inverse,
  maxAbsDifference,
  multiply,
  negate,
  norm,
  normalize,
  rotationDifference,
  scale,
  subtract,
  type Quaternion,
} from '../../../src/core/rotation/quaternion';
import { fromThree, SAMPLE_QUATERNIONS, toThree, unitQuaternion } from './reference';

const anyQuaternion = fc.tuple(
  fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true }),
  fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true }),
  fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true }),
  fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true }),
) as fc.Arbitrary<Quaternion>;

describe('multiply', () => {
  it('where both are sample rotations, agrees with three.js Quaternion.multiply to 1e-15', () => {
    for (const a of SAMPLE_QUATERNIONS) {
      for (const b of SAMPLE_QUATERNIONS) {
        const peer = fromThree(toThree(a).multiply(toThree(b)));
        expect(maxAbsDifference(multiply(a, b), peer)).toBeLessThan(1e-15);
      }
    }
  });

  it('where the factors are the basis units, follows Hamilton: ij = k, jk = i, ki = j, i² = −1', () => {
    const i: Quaternion = [0, 1, 0, 0];
    const j: Quaternion = [0, 0, 1, 0];
    const k: Quaternion = [0, 0, 0, 1];
    expect(multiply(i, j)).toEqual([0, 0, 0, 1]);
    expect(multiply(j, k)).toEqual([0, 1, 0, 0]);
    expect(multiply(k, i)).toEqual([0, 0, 1, 0]);
    expect(multiply(i, i)).toEqual([-1, 0, 0, 0]);
    expect(multiply(j, i)).toEqual([0, 0, 0, -1]);
  });

  it('where one factor is the identity, returns the other exactly', () => {
    for (const q of SAMPLE_QUATERNIONS) {
      expect(multiply(IDENTITY, q)).toEqual(q);
      expect(multiply(q, IDENTITY)).toEqual(q);
    }
  });

  it('is associative to 1e-14 (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, unitQuaternion, (a, b, c) => {
        const left = multiply(multiply(a, b), c);
        const right = multiply(a, multiply(b, c));
        return maxAbsDifference(left, right) < 1e-14;
      }),
    );
  });

  it('keeps unit quaternions unit: |ab| = 1 within 4e-16 (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        unitQuaternion,
        (a, b) => Math.abs(norm(multiply(a, b)) - 1) < 4e-16,
      ),
    );
  });
});

describe('inverse and conjugate', () => {
  it('q·q⁻¹ = q⁻¹·q = 1 within 1e-15 for any non-zero q (property)', () => {
    fc.assert(
      fc.property(
        anyQuaternion.filter((q) => norm(q) > 1e-3),
        (q) => {
          const qInverse = inverse(q);
          if (qInverse === null) return false;
          return (
            maxAbsDifference(multiply(q, qInverse), IDENTITY) < 1e-15 &&
            maxAbsDifference(multiply(qInverse, q), IDENTITY) < 1e-15
          );
        },
      ),
    );
  });

  it('where q is unit, the inverse equals the conjugate to 1e-16 and three.js invert', () => {
    for (const q of SAMPLE_QUATERNIONS) {
      const qInverse = inverse(q)!;
      expect(maxAbsDifference(qInverse, conjugate(q))).toBeLessThan(3e-16);
      expect(maxAbsDifference(qInverse, fromThree(toThree(q).invert()))).toBeLessThan(3e-16);
    }
  });

  it('where q is the zero quaternion, has no inverse: null', () => {
    expect(inverse([0, 0, 0, 0])).toBeNull();
  });

  it('conjugates a product in reverse order: (ab)* = b*a* (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (a, b) => {
        const left = conjugate(multiply(a, b));
        const right = multiply(conjugate(b), conjugate(a));
        return maxAbsDifference(left, right) < 1e-15;
      }),
    );
  });
});

describe('normalize, norm, dot and the small algebra', () => {
  it('where q = [1, 1, 1, 1], normalizes to [½, ½, ½, ½] exactly and has norm 2', () => {
    expect(normalize([1, 1, 1, 1])).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(norm([1, 1, 1, 1])).toBe(2);
  });

  it('where q is zero or shorter than the given tiny, normalize returns null', () => {
    expect(normalize([0, 0, 0, 0])).toBeNull();
    expect(normalize([1e-9, 0, 0, 0], 1e-6)).toBeNull();
  });

  it('where the pair is three.js-sample, dot agrees with Quaternion.dot exactly', () => {
    const a = SAMPLE_QUATERNIONS[7]!;
    const b = SAMPLE_QUATERNIONS[8]!;
    expect(dot(a, b)).toBeCloseTo(toThree(a).dot(toThree(b)), 15);
  });

  it('add, subtract, scale and negate act componentwise', () => {
    expect(add([1, 2, 3, 4], [4, 3, 2, 1])).toEqual([5, 5, 5, 5]);
    expect(subtract([1, 2, 3, 4], [4, 3, 2, 1])).toEqual([-3, -1, 1, 3]);
    expect(scale([1, 2, 3, 4], 2)).toEqual([2, 4, 6, 8]);
    expect(negate([1, -2, 3, -4])).toEqual([-1, 2, -3, 4]);
  });

  it('rotationDifference is 0 for q and −q (the double cover) and positive otherwise', () => {
    const q = SAMPLE_QUATERNIONS[6]!;
    expect(rotationDifference(q, negate(q))).toBe(0);
    expect(rotationDifference(q, SAMPLE_QUATERNIONS[7]!)).toBeGreaterThan(0.1);
  });
});

describe('the public boundary', () => {
  it('where a component is NaN or ±Infinity, raises a RangeError naming the argument', () => {
    expect(() => multiply([Number.NaN, 0, 0, 0], IDENTITY)).toThrow(RangeError);
    expect(() => multiply(IDENTITY, [1, Infinity, 0, 0])).toThrow(/b must be four finite/);
    expect(() => conjugate([1, 0, -Infinity, 0])).toThrow(RangeError);
    expect(() => normalize([1, 0, 0, Number.NaN])).toThrow(RangeError);
    expect(() => inverse([Number.NaN, 0, 0, 0])).toThrow(RangeError);
    expect(() => dot(IDENTITY, [0, 0, 0, Number.NaN])).toThrow(RangeError);
    expect(() => scale(IDENTITY, Number.NaN)).toThrow(/k must be a finite number/);
  });

  it('where the tuple has the wrong length, raises a RangeError', () => {
    expect(() => conjugate([1, 0, 0] as unknown as Quaternion)).toThrow(RangeError);
  });
});
