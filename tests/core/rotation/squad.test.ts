import { describe, expect, it } from 'vitest';
import { angleBetween } from '../../../src/core/rotation/angle-between';
import { angularVelocity } from '../../../src/core/rotation/angular-velocity';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { fixKeySigns } from '../../../src/core/rotation/key-signs';
import { maxAbsDifference, multiply, type Quaternion } from '../../../src/core/rotation/quaternion';
import { slerp } from '../../../src/core/rotation/slerp';
import {
  squad,
  squadControls,
  squadIntermediate,
  squadWithDerivative,
} from '../../../src/core/rotation/squad';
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

/** ω per unit h of segment i of squad through `keys` with the given controls. */
const velocityAt = (
  controls: { incoming: readonly Quaternion[]; outgoing: readonly Quaternion[] },
  i: number,
  h: number,
): Vec3 => {
  const { value, derivative } = squadWithDerivative(
    keys[i]!,
    keys[i + 1]!,
    controls.outgoing[i]!,
    controls.incoming[i + 1]!,
    h,
  );
  return angularVelocity(value, derivative);
};

describe('squad', () => {
  it('where h = 0 or 1, returns the keys exactly', () => {
    const s0 = squadIntermediate(keys[0]!, keys[1]!, keys[2]!);
    const s1 = squadIntermediate(keys[1]!, keys[2]!, keys[3]!);
    expect(squad(keys[1]!, keys[2]!, s0, s1, 0)).toEqual(keys[1]);
    expect(squad(keys[1]!, keys[2]!, s0, s1, 1)).toEqual(keys[2]);
  });

  it('stays on the unit sphere within 1e-15', () => {
    const controls = squadControls(keys, [0, 1, 2, 3, 4]);
    for (const h of samples) {
      const q = squad(keys[1]!, keys[2]!, controls.outgoing[1]!, controls.incoming[2]!, h);
      expect(Math.abs(normOf(q) - 1)).toBeLessThan(1e-15);
    }
  });

  it("where the keys are equally spaced, the controls are Shoemake's sᵢ = qᵢ exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4)", () => {
    const controls = squadControls(keys, [0, 2, 4, 6, 8]);
    for (let i = 1; i + 1 < keys.length; i += 1) {
      const standard = squadIntermediate(keys[i - 1]!, keys[i]!, keys[i + 1]!);
      expect(maxAbsDifference(controls.incoming[i]!, standard)).toBeLessThan(1e-15);
      expect(maxAbsDifference(controls.outgoing[i]!, standard)).toBeLessThan(1e-15);
    }
  });

  it('where the keys are unequally spaced in time, the angular velocity in time is continuous at every key (jump < 1e-14)', () => {
    const times = [0, 1, 3, 3.5, 6];
    const controls = squadControls(keys, times);
    for (let i = 1; i + 1 < keys.length; i += 1) {
      const before = velocityAt(controls, i - 1, 1).map((w) => w / (times[i]! - times[i - 1]!));
      const after = velocityAt(controls, i, 0).map((w) => w / (times[i + 1]! - times[i]!));
      expect(maxVectorDifference(before as unknown as Vec3, after as unknown as Vec3)).toBeLessThan(
        1e-14,
      );
    }
  });

  it('where the derivative is exact, it agrees with a Richardson-extrapolated central difference within 1e-10', () => {
    const controls = squadControls(keys, [0, 1, 3, 3.5, 6]);
    const valueAt = (h: number) =>
      squadWithDerivative(keys[1]!, keys[2]!, controls.outgoing[1]!, controls.incoming[2]!, h);
    for (const h of [0.05, 0.3, 0.5, 0.77, 0.95]) {
      const step = 1e-3;
      const central = (d: number) => {
        const ahead = valueAt(h + d).value;
        const behind = valueAt(h - d).value;
        return ahead.map((c, k) => (c - behind[k]!) / (2 * d));
      };
      const coarse = central(step);
      const fine = central(step / 2);
      const extrapolated = fine.map((c, k) => (4 * c - coarse[k]!) / 3) as unknown as Quaternion;
      expect(maxAbsDifference(valueAt(h).derivative, extrapolated)).toBeLessThan(1e-10);
    }
  });

  it('where there are only two keys, the reflected end neighbours make squad equal to slerp (constant speed)', () => {
    const pair: [Quaternion, Quaternion] = [keys[0]!, keys[2]!];
    const controls = squadControls(pair, [0, 1]);
    expect(maxAbsDifference(controls.outgoing[0]!, pair[0])).toBeLessThan(1e-16);
    expect(maxAbsDifference(controls.incoming[1]!, pair[1])).toBeLessThan(1e-16);
    for (const h of samples) {
      const q = squad(pair[0], pair[1], controls.outgoing[0]!, controls.incoming[1]!, h);
      expect(maxAbsDifference(q, slerp(pair[0], pair[1], h))).toBeLessThan(1e-15);
    }
  });

  it('where the keys are all equal, stays at the key with zero angular velocity', () => {
    const q = keys[3]!;
    const same = [q, q, q];
    const controls = squadControls(same, [0, 1, 2]);
    for (const h of [0, 0.25, 0.5, 1]) {
      const { value, derivative } = squadWithDerivative(
        q,
        q,
        controls.outgoing[0]!,
        controls.incoming[1]!,
        h,
      );
      expect(maxAbsDifference(value, q)).toBeLessThan(2e-16);
      expect(maxVectorDifference(angularVelocity(value, derivative), [0, 0, 0])).toBeLessThan(
        1e-15,
      );
    }
  });

  it('where the keys lie on one great circle at equal steps, squad is the uniform turn', () => {
    const axis: Vec3 = [0.2, 0.9, -0.3];
    const step = fromAxisAngle(axis, radians(0.6));
    const circle = [keys[1]!];
    for (let i = 1; i < 4; i += 1) circle.push(multiply(step, circle[i - 1]!));
    const controls = squadControls(circle, [0, 1, 2, 3]);
    for (const h of samples) {
      const q = squad(circle[1]!, circle[2]!, controls.outgoing[1]!, controls.incoming[2]!, h);
      expect(Math.abs(angleBetween(circle[1]!, q) - 0.6 * h)).toBeLessThan(1e-14);
    }
  });

  it('where an input is NaN, raises a RangeError', () => {
    const q = keys[0]!;
    expect(() => squad(q, q, q, q, Number.NaN)).toThrow(RangeError);
    expect(() => squad(q, q, [Number.NaN, 0, 0, 0], q, 0.5)).toThrow(/si/);
    expect(() => squadIntermediate(q, q, [Number.NaN, 0, 0, 0])).toThrow(RangeError);
  });
});
