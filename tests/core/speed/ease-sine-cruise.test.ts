import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { easeSineCruise } from '../../../src/core/speed/ease-sine-cruise';

const splitTimes = fc
  .tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))
  .map(([a, b]) => (a <= b ? ([a, b] as const) : ([b, a] as const)));

describe('easeSineCruise', () => {
  it('cruises at v₀ = 1/f with f = 2t₁/π + (t₂ − t₁) + 2(1 − t₂)/π', () => {
    const ease = easeSineCruise(0.2, 0.7);
    const f = (2 * 0.2) / Math.PI + 0.5 + (2 * 0.3) / Math.PI;
    expect(ease.cruiseSpeed).toBeCloseTo(1 / f, 15);
    expect(ease.velocity(0.45)).toBeCloseTo(1 / f, 15);
    expect(ease.acceleration(0.45)).toBe(0);
    expect(ease.position(0.45)).toBeCloseTo(((2 * 0.2) / Math.PI + 0.25) / f, 15);
  });

  it('starts and ends at rest', () => {
    const ease = easeSineCruise(0.2, 0.7);
    expect(ease.velocity(0)).toBe(0);
    expect(Math.abs(ease.velocity(1))).toBeLessThan(1e-15);
  });

  it('joins the phases with continuous s and v at t₁ and t₂ (to 1e-12)', () => {
    const ease = easeSineCruise(0.3, 0.6);
    for (const t of [0.3, 0.6]) {
      expect(Math.abs(ease.position(t - 1e-14) - ease.position(t))).toBeLessThan(1e-12);
      expect(Math.abs(ease.velocity(t - 1e-14) - ease.velocity(t))).toBeLessThan(1e-12);
    }
  });

  it('is constant speed when t₁ = 0 and t₂ = 1', () => {
    const ease = easeSineCruise(0, 1);
    for (const t of [0, 0.25, 0.5, 1]) {
      expect(ease.position(t)).toBeCloseTo(t, 15);
      expect(ease.velocity(t)).toBe(1);
    }
  });

  it('property: for random 0 ≤ t₁ ≤ t₂ ≤ 1 it runs from 0 to 1, monotone, C¹ at the splits', () => {
    fc.assert(
      fc.property(splitTimes, ([t1, t2]) => {
        const ease = easeSineCruise(t1, t2);
        expect(ease.position(0)).toBe(0);
        expect(ease.position(1)).toBeCloseTo(1, 14);
        let previous = 0;
        let largestDrop = 0;
        let slowest = Infinity;
        for (let i = 0; i <= 50; i++) {
          const s = ease.position(i / 50);
          largestDrop = Math.max(largestDrop, previous - s);
          slowest = Math.min(slowest, ease.velocity(i / 50));
          previous = s;
        }
        expect(largestDrop).toBeLessThanOrEqual(1e-15);
        expect(slowest).toBeGreaterThanOrEqual(-1e-15);
        for (const t of [t1, t2]) {
          if (t <= 1e-9 || t >= 1) continue;
          const before = t - 1e-13;
          expect(Math.abs(ease.velocity(before) - ease.velocity(t))).toBeLessThan(1e-9);
        }
      }),
      { seed: 2016, numRuns: 200 },
    );
  });
});
