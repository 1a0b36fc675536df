import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angularVelocity } from '../../../src/core/rotation/angular-velocity';
import { maxAbsDifference, type Quaternion } from '../../../src/core/rotation/quaternion';
import { maxAbsDifference as maxVectorDifference } from '../../../src/core/vector';
import { unitQuaternion } from './reference';

describe('angularVelocity', () => {
  it('where q(t) = [cos(ωt/2), 0, 0, sin(ωt/2)] (constant turn about z), returns [0, 0, ω]', () => {
    const omega = 2.5;
    const t = 0.7;
    const q: Quaternion = [Math.cos((omega * t) / 2), 0, 0, Math.sin((omega * t) / 2)];
    const derivative: Quaternion = [
      (-omega / 2) * Math.sin((omega * t) / 2),
      0,
      0,
      (omega / 2) * Math.cos((omega * t) / 2),
    ];
    expect(maxVectorDifference(angularVelocity(q, derivative), [0, 0, omega])).toBeLessThan(1e-15);
  });

  it('is independent of the length of q: a path k·q(t) has the same ω (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        unitQuaternion,
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        (q, d, k) => {
          // Keep only the part of d tangent to the sphere, a real unit-path derivative.
          const along = q[0] * d[0] + q[1] * d[1] + q[2] * d[2] + q[3] * d[3];
          const tangent = d.map((c, i) => c - along * q[i]!) as unknown as Quaternion;
          const scaled = q.map((c) => c * k) as unknown as Quaternion;
          const scaledRate = tangent.map((c) => c * k) as unknown as Quaternion;
          return (
            maxVectorDifference(angularVelocity(q, tangent), angularVelocity(scaled, scaledRate)) <
            1e-14
          );
        },
      ),
    );
  });

  it('where q = 0, falls back to ω = 0; where an input is NaN, raises a RangeError', () => {
    expect(angularVelocity([0, 0, 0, 0], [1, 0, 0, 0])).toEqual([0, 0, 0]);
    expect(() => angularVelocity([1, 0, 0, 0], [Number.NaN, 0, 0, 0])).toThrow(RangeError);
    expect(maxAbsDifference([0, 0, 0, 0], [0, 0, 0, 0])).toBe(0);
  });
});
