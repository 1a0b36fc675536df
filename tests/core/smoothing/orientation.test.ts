import { describe, expect, it } from 'vitest';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { angleBetween } from '../../../src/core/rotation/angle-between';
import { dot, norm, type Quaternion } from '../../../src/core/rotation/quaternion';
import {
  alignQuaternionSigns,
  createRandom,
  kernelWeights,
  smoothOrientations,
} from '../../../src/core/smoothing';
import { radians } from '../../../src/core/units';

const negate = (q: Quaternion): Quaternion => [-q[0], -q[1], -q[2], -q[3]];

describe('orientation smoothing', () => {
  const axis = [0.3, 1, -0.2] as const;
  const turn = (i: number) => fromAxisAngle(axis, radians(0.05 * i));

  it('aligns signs so that qᵢ·qᵢ₋₁ ≥ 0', () => {
    const samples = Array.from({ length: 20 }, (_, i) => (i % 3 === 1 ? negate(turn(i)) : turn(i)));
    const { orientations, flipped } = alignQuaternionSigns(samples);
    expect(flipped).toBe(7); // i = 1, 4, …, 19
    for (let i = 1; i < 20; i++)
      expect(dot(orientations[i]!, orientations[i - 1]!)).toBeGreaterThanOrEqual(0);
  });

  it('keeps a steady turn about one axis (sign flips in the input do not matter), unit length', () => {
    const samples = Array.from({ length: 30 }, (_, i) => (i % 2 ? negate(turn(i)) : turn(i)));
    const { orientations } = smoothOrientations(
      samples,
      kernelWeights({ shape: 'tent', halfWidth: 2 }),
      'mirror',
    );
    for (let i = 2; i < 28; i++) {
      expect(norm(orientations[i]!)).toBeCloseTo(1, 14);
      // A symmetric average of rotations about one axis at equal steps is the middle one.
      expect(angleBetween(orientations[i]!, turn(i))).toBeLessThan(1e-12);
    }
  });

  it('reduces angular noise around a steady turn', () => {
    const random = createRandom(3);
    const noisy = Array.from({ length: 200 }, (_, i) => {
      const q = turn(i);
      const e = fromAxisAngle([random.normal(), random.normal(), random.normal()], radians(0.03));
      return [
        q[0] * e[0] - q[1] * e[1] - q[2] * e[2] - q[3] * e[3],
        q[0] * e[1] + q[1] * e[0] + q[2] * e[3] - q[3] * e[2],
        q[0] * e[2] - q[1] * e[3] + q[2] * e[0] + q[3] * e[1],
        q[0] * e[3] + q[1] * e[2] - q[2] * e[1] + q[3] * e[0],
      ] as Quaternion;
    });
    const { orientations } = smoothOrientations(
      noisy,
      kernelWeights({ shape: 'gaussian', sigma: 3 }),
    );
    const rms = (list: readonly Quaternion[]) =>
      Math.sqrt(
        list.slice(20, 180).reduce((s, q, i) => s + angleBetween(q, turn(i + 20)) ** 2, 0) / 160,
      );
    expect(rms(orientations)).toBeLessThan(0.35 * rms(noisy));
  });

  it('falls back to the aligned input where the filtered sum vanishes', () => {
    // q₀·q₁ = q₁·q₂ = 0 (no flip), but q₀ = −q₂: the (½, 0, ½) average at 1 is the zero quaternion.
    const q0: Quaternion = [1, 0, 0, 0];
    const q1: Quaternion = [0, 1, 0, 0];
    const q2: Quaternion = [-1, 0, 0, 0];
    const result = smoothOrientations([q0, q1, q2], [0.5, 0, 0.5], 'nearest');
    expect(result.fallbacks).toBe(1);
    expect(result.orientations[1]).toEqual(q1);
  });

  it('refuses NaN', () => {
    expect(() => smoothOrientations([[Number.NaN, 0, 0, 0]], [1])).toThrow(RangeError);
  });
});
