import { describe, expect, it } from 'vitest';
import { angleBetween } from '../../../src/core/rotation/angle-between';
import { fromAxisAngle, toAxisAngle } from '../../../src/core/rotation/axis-angle';
import { logUnit } from '../../../src/core/rotation/exp-log';
import {
  angularVelocityOfKeys,
  createKeyInterpolator,
  INTERPOLATION_METHODS,
  interpolateKeys,
  type QuaternionKey,
} from '../../../src/core/rotation/interpolate-keys';
import {
  maxAbsDifference,
  multiply,
  negate,
  rotationDifference,
} from '../../../src/core/rotation/quaternion';
import { rotateVector } from '../../../src/core/rotation/rotate-vector';
import { radians } from '../../../src/core/units';
import { maxAbsDifference as maxVectorDifference, type Vec3 } from '../../../src/core/vector';
import { DEGREE, normOf, vectorLength } from './reference';

const keys: readonly QuaternionKey[] = [
  { time: 0, q: [1, 0, 0, 0] },
  { time: 1, q: fromAxisAngle([0, 1, 0], radians(1.2)) },
  { time: 3, q: negate(fromAxisAngle([1, 1, 0], radians(2.0))) }, // a sign flip the chain must undo
  { time: 4, q: fromAxisAngle([0, 0, 1], radians(0.5)) },
];
const difference = (a: Vec3, b: Vec3): number =>
  vectorLength([a[0] - b[0], a[1] - b[1], a[2] - b[2]]);

describe('interpolateKeys', () => {
  for (const method of INTERPOLATION_METHODS) {
    it(`where the method is ${method}, passes through every key at its time (the same rotation, 1e-15)`, () => {
      for (const key of keys) {
        expect(rotationDifference(interpolateKeys(keys, key.time, method), key.q)).toBeLessThan(
          1e-15,
        );
      }
    });
  }

  it('where time is before the first or after the last key, clamps to them', () => {
    expect(interpolateKeys(keys, -5, 'squad')).toEqual(keys[0]!.q);
    expect(rotationDifference(interpolateKeys(keys, 99, 'bezier'), keys[3]!.q)).toBe(0);
  });

  it('where the method is lerp, the result leaves the sphere between keys; nlerp and slerp stay on it', () => {
    // Halfway between keys a rotation angle α apart the chord's midpoint has norm cos(α/4).
    const alpha = angleBetween(keys[1]!.q, keys[2]!.q);
    expect(normOf(interpolateKeys(keys, 2, 'lerp'))).toBeCloseTo(Math.cos(alpha / 4), 15);
    expect(normOf(interpolateKeys(keys, 2, 'lerp'))).toBeLessThan(0.95);
    for (const method of ['nlerp', 'slerp', 'squad', 'bezier'] as const) {
      expect(Math.abs(normOf(interpolateKeys(keys, 2, method)) - 1)).toBeLessThan(1e-15);
    }
  });

  it('where the method is slerp, the angular velocity is piecewise constant: 2·log(qᵢ₊₁qᵢ*)/Δt on each segment', () => {
    const chain = createKeyInterpolator(keys, 'slerp');
    const fixed = chain.keys;
    for (let i = 0; i + 1 < fixed.length; i += 1) {
      const span = fixed[i + 1]!.time - fixed[i]!.time;
      const body = logUnit(
        multiply(
          [fixed[i]!.q[0], -fixed[i]!.q[1], -fixed[i]!.q[2], -fixed[i]!.q[3]],
          fixed[i + 1]!.q,
        ),
      );
      const expected = rotateVector(fixed[i]!.q, [
        (2 * body[0]) / span,
        (2 * body[1]) / span,
        (2 * body[2]) / span,
      ]);
      for (const h of [0, 0.3, 0.9]) {
        const w = chain.angularVelocity(fixed[i]!.time + h * span);
        expect(maxVectorDifference(w, expected)).toBeLessThan(1e-14);
      }
    }
  });

  it("squad's angular velocity is continuous at the keys while the slerp chain's jumps (measured: 1.19 and 2.58 rad/s)", () => {
    const chain = createKeyInterpolator(keys, 'slerp');
    const smooth = createKeyInterpolator(keys, 'squad');
    const bezier = createKeyInterpolator(keys, 'bezier');
    const jumps = [1, 3].map((t) =>
      difference(chain.angularVelocity(t, 'before'), chain.angularVelocity(t, 'after')),
    );
    expect(jumps[0]).toBeCloseTo(1.1879, 3);
    expect(jumps[1]).toBeCloseTo(2.5751, 3);
    for (const t of [1, 3]) {
      expect(
        difference(smooth.angularVelocity(t, 'before'), smooth.angularVelocity(t, 'after')),
      ).toBeLessThan(1e-14);
      expect(
        difference(bezier.angularVelocity(t, 'before'), bezier.angularVelocity(t, 'after')),
      ).toBeLessThan(1e-14);
    }
  });

  it('where lerp and nlerp are compared, they stand for the same rotation and so have the same ω', () => {
    for (const t of [0.2, 1.5, 3.7]) {
      expect(
        rotationDifference(
          interpolateKeys(keys, t, 'nlerp'),
          interpolateKeys(keys, t, 'lerp').map(
            (c) => c / normOf(interpolateKeys(keys, t, 'lerp')),
          ) as unknown as (typeof keys)[0]['q'],
        ),
      ).toBeLessThan(2e-16);
      expect(
        maxVectorDifference(
          angularVelocityOfKeys(keys, t, 'lerp'),
          angularVelocityOfKeys(keys, t, 'nlerp'),
        ),
      ).toBe(0);
    }
  });

  it('where two keys are 170° apart, slerp turns at constant speed and the long path turns 190° the other way', () => {
    const pair: readonly QuaternionKey[] = [
      { time: 0, q: [1, 0, 0, 0] },
      { time: 2, q: fromAxisAngle([0, 0, 1], radians(170 * DEGREE)) },
    ];
    for (const t of [0.25, 0.5, 1, 1.5]) {
      expect(
        Math.abs(angleBetween(pair[0]!.q, interpolateKeys(pair, t, 'slerp')) - 85 * DEGREE * t),
      ).toBeLessThan(1e-14);
      const long = toAxisAngle(interpolateKeys(pair, t, 'slerp', { longPath: true }));
      const turned = 95 * DEGREE * t; // 190° over 2 s
      expect(Math.abs(long.angle - Math.min(turned, 2 * Math.PI - turned))).toBeLessThan(1e-14);
      if (turned < Math.PI) expect(maxVectorDifference(long.axis, [0, 0, -1])).toBeLessThan(1e-15);
    }
    const w = angularVelocityOfKeys(pair, 1, 'slerp', { longPath: true });
    expect(maxVectorDifference(w, [0, 0, -95 * DEGREE])).toBeLessThan(1e-14);
  });

  it('where keys are unsorted or share a time, sorts them and lets the last one given at a time win', () => {
    const a = fromAxisAngle([1, 0, 0], radians(0.3));
    const b = fromAxisAngle([1, 0, 0], radians(0.9));
    const interpolator = createKeyInterpolator(
      [
        { time: 2, q: b },
        { time: 0, q: [1, 0, 0, 0] },
        { time: 2, q: a },
      ],
      'slerp',
    );
    expect(interpolator.keys.map((key) => key.time)).toEqual([0, 2]);
    expect(rotationDifference(interpolator.at(2), a)).toBe(0);
  });

  it('where a key is off the unit sphere (a hand-edited link), normalizes it; a zero key is the identity', () => {
    const interpolator = createKeyInterpolator(
      [
        { time: 0, q: [2, 0, 0, 0] },
        { time: 1, q: [0, 0, 3, 0] },
        { time: 2, q: [0, 0, 0, 0] },
      ],
      'slerp',
    );
    expect(interpolator.at(0)).toEqual([1, 0, 0, 0]);
    expect(interpolator.at(1)).toEqual([0, 0, 1, 0]);
    expect(rotationDifference(interpolator.at(2), [1, 0, 0, 0])).toBe(0);
    expect(Math.abs(normOf(interpolator.at(0.5)) - 1)).toBeLessThan(4e-16);
  });

  it('where there is one key, holds it with zero angular velocity; where there are none, the identity', () => {
    const q = fromAxisAngle([0, 1, 1], radians(1));
    expect(interpolateKeys([{ time: 5, q }], 0, 'squad')).toEqual(q);
    expect(angularVelocityOfKeys([{ time: 5, q }], 7, 'bezier')).toEqual([0, 0, 0]);
    expect(interpolateKeys([], 3, 'slerp')).toEqual([1, 0, 0, 0]);
  });

  it('where constantAngularSpeed is set, squad turns at one rate through the whole span', () => {
    const uniform = createKeyInterpolator(keys, 'squad', { constantAngularSpeed: true });
    const speeds = [0.2, 1, 2.5, 3.9].map((t) => vectorLength(uniform.angularVelocity(t)));
    for (const speed of speeds) expect(Math.abs(speed - speeds[0]!)).toBeLessThan(1e-12);
    expect(rotationDifference(uniform.at(4), keys[3]!.q)).toBe(0);
  });

  it('where the same keys array is asked again, reuses the interpolator (same values)', () => {
    const first = interpolateKeys(keys, 2.5, 'bezier', { constantAngularSpeed: true });
    const second = interpolateKeys(keys, 2.5, 'bezier', { constantAngularSpeed: true });
    expect(maxAbsDifference(first, second)).toBe(0);
  });

  it('where a time or a key is NaN or the method unknown, raises a RangeError', () => {
    expect(() => interpolateKeys(keys, Number.NaN, 'slerp')).toThrow(/time/);
    expect(() => createKeyInterpolator([{ time: Number.NaN, q: [1, 0, 0, 0] }], 'slerp')).toThrow(
      /keys\[0\]\.time/,
    );
    expect(() => createKeyInterpolator([{ time: 0, q: [1, 0, Number.NaN, 0] }], 'slerp')).toThrow(
      /keys\[0\]\.q/,
    );
    expect(() => createKeyInterpolator(keys, 'cubic' as never)).toThrow(RangeError);
    expect(() => angularVelocityOfKeys(keys, Infinity, 'squad')).toThrow(RangeError);
  });
});
