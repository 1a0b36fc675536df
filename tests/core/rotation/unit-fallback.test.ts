// The one fallback for a quaternion with no direction (issue 9, defect 3): two equal keys, the
// long way round, lerp's chord passes through [0, 0, 0, 0]; every routine must show one rotation.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import {
  INTERPOLATION_METHODS,
  interpolateKeys,
  rotationOfKeys,
  type QuaternionKey,
} from '../../../src/core/rotation/interpolate-keys';
import { nlerp } from '../../../src/core/rotation/nlerp';
import {
  IDENTITY,
  normalizeQuaternionOr,
  rotationDifference,
  type Quaternion,
} from '../../../src/core/rotation/quaternion';
import { slerp } from '../../../src/core/rotation/slerp';
import { radians } from '../../../src/core/units';
import { normOf } from './reference';

const q1 = fromAxisAngle([0, 0, 1], radians(0.8));
const equalKeys: readonly QuaternionKey[] = [
  { time: 0, q: q1 },
  { time: 2, q: q1 },
];

describe('normalizeQuaternionOr', () => {
  it('where q has a direction, returns q/|q| (unit to 1 ulp)', () => {
    const q = normalizeQuaternionOr([2, 0, 0, 2], IDENTITY);
    expect(q[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(q[3]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(q[1]).toBe(0);
  });

  it('where q is zero, returns the fallback as given', () => {
    expect(normalizeQuaternionOr([0, 0, 0, 0], q1)).toBe(q1);
    expect(normalizeQuaternionOr([0, -0, 0, 0], IDENTITY)).toBe(IDENTITY);
  });

  it('where a component is NaN or ±Infinity, returns the fallback (never NaN)', () => {
    expect(normalizeQuaternionOr([Number.NaN, 0, 0, 0], q1)).toBe(q1);
    expect(normalizeQuaternionOr([Infinity, 1, 0, 0], q1)).toBe(q1);
    expect(normalizeQuaternionOr([1, -Infinity, 0, 0], IDENTITY)).toBe(IDENTITY);
  });

  it('where |q|² overflows or underflows but q is finite and non-zero, still normalizes', () => {
    const huge = normalizeQuaternionOr([1e200, 0, 1e200, 0], IDENTITY);
    expect(huge[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(huge[2]).toBeCloseTo(Math.SQRT1_2, 15);
    const tiny = normalizeQuaternionOr([0, 3e-320, 0, -4e-320], IDENTITY);
    expect(tiny[1]).toBeCloseTo(0.6, 2); // denormal inputs carry ~3 digits
    expect(Math.abs(normOf(tiny) - 1)).toBeLessThan(1e-15);
  });

  it('property: any finite q gives a unit quaternion or the fallback', () => {
    const component = fc.double({ noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(fc.tuple(component, component, component, component), (q) => {
        const result = normalizeQuaternionOr(q, IDENTITY);
        return result === IDENTITY || Math.abs(normOf(result) - 1) < 4e-16;
      }),
    );
  });
});

describe('two equal keys, the long way round (the zero chord)', () => {
  const options = { longPath: true };

  it('lerp keeps its raw chord, [0, 0, 0, 0] at the middle (shown as such by the ghosts)', () => {
    const chord = interpolateKeys(equalKeys, 1, 'lerp', options);
    expect(normOf(chord)).toBe(0);
  });

  it('rotationOfKeys shows the first key there, for lerp and nlerp alike', () => {
    expect(rotationDifference(rotationOfKeys(equalKeys, 1, 'lerp', options), q1)).toBe(0);
    expect(rotationDifference(rotationOfKeys(equalKeys, 1, 'nlerp', options), q1)).toBe(0);
    expect(rotationDifference(nlerp(q1, q1, 0.5, options), q1)).toBe(0);
  });

  it('around the middle the chord is ±q₁, so the fallback keeps the rotation continuous', () => {
    // (1 − u)q₁ − u·q₁ rounds each term: relative error ε/|1 − 2u| beside the middle.
    for (const time of [0.5, 0.999, 1, 1.001, 1.5]) {
      expect(rotationDifference(rotationOfKeys(equalKeys, time, 'lerp', options), q1)).toBeLessThan(
        1e-12,
      );
    }
  });

  for (const method of INTERPOLATION_METHODS) {
    it(`where the method is ${method}, rotationOfKeys is a unit quaternion at every time`, () => {
      for (let i = 0; i <= 40; i++) {
        const q = rotationOfKeys(equalKeys, i / 20, method, options);
        expect(Math.abs(normOf(q) - 1)).toBeLessThan(1e-15);
      }
    });
  }

  it('slerp takes a full turn there and stays on the sphere', () => {
    expect(Math.abs(normOf(slerp(q1, q1, 0.5, options)) - 1)).toBeLessThan(1e-15);
  });
});

describe('rotationOfKeys', () => {
  const unit = fc
    .tuple(
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
    )
    .map((q) => normalizeQuaternionOr(q, IDENTITY));
  // Keys that repeat one rotation (±q) are the degenerate case; mix them with random ones.
  const keyList = fc
    .tuple(
      unit,
      fc.array(fc.tuple(fc.boolean(), fc.boolean(), unit), { minLength: 1, maxLength: 4 }),
    )
    .map(([first, rest]): QuaternionKey[] => [
      { time: 0, q: first },
      ...rest.map(([repeat, flip, q], i): QuaternionKey => {
        const chosen: Quaternion = repeat ? first : q;
        return { time: i + 1, q: flip ? [-chosen[0], -chosen[1], -chosen[2], -chosen[3]] : chosen };
      }),
    ]);

  it('property: a unit quaternion (to 1e-12) for every method, path and time, never NaN', () => {
    fc.assert(
      fc.property(
        keyList,
        fc.constantFrom(...INTERPOLATION_METHODS),
        fc.boolean(),
        fc.double({ min: -1, max: 6, noNaN: true }),
        (keys, method, longPath, time) => {
          const q = rotationOfKeys(keys, time, method, { longPath });
          return Math.abs(normOf(q) - 1) < 1e-12;
        },
      ),
      { numRuns: 300 },
    );
  });

  it('is interpolateKeys itself for every method but lerp, and nlerp for lerp', () => {
    const keys: readonly QuaternionKey[] = [
      { time: 0, q: IDENTITY },
      { time: 1, q: fromAxisAngle([0, 1, 0], radians(2)) },
      { time: 2, q: fromAxisAngle([1, 0, 0], radians(1)) },
    ];
    for (const method of INTERPOLATION_METHODS) {
      const expected = interpolateKeys(keys, 1.3, method === 'lerp' ? 'nlerp' : method);
      expect(rotationOfKeys(keys, 1.3, method)).toEqual(expected);
    }
  });
});
