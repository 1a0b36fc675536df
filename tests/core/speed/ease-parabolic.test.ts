import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { easeParabolic } from '../../../src/core/speed/ease-parabolic';
import { integrate } from './quadrature';

const splitTimes = fc
  .tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))
  .map(([a, b]) => (a <= b ? ([a, b] as const) : ([b, a] as const)));

describe('easeParabolic', () => {
  it('has v₀ = 2/(1 + t₂ − t₁): 1.6 for the lecture example (frames 20, 35, 60)', () => {
    const ease = easeParabolic(20 / 60, 35 / 60);
    expect(ease.cruiseSpeed).toBeCloseTo(1.6, 15);
    expect(ease.accelerationRate).toBeCloseTo(1.6 / (20 / 60), 13);
    expect(ease.decelerationRate).toBeCloseTo(1.6 / (25 / 60), 13);
  });

  it('matches the closed forms of the three phases', () => {
    const [t1, t2] = [0.2, 0.6];
    const ease = easeParabolic(t1, t2);
    const v0 = 2 / (1 + t2 - t1);
    const t = 0.1;
    expect(ease.position(t)).toBeCloseTo((v0 * t * t) / (2 * t1), 15);
    expect(ease.velocity(t)).toBeCloseTo((v0 * t) / t1, 15);
    expect(ease.acceleration(t)).toBeCloseTo(v0 / t1, 14);
    const m = 0.4;
    expect(ease.position(m)).toBeCloseTo((v0 * t1) / 2 + v0 * (m - t1), 15);
    expect(ease.velocity(m)).toBe(v0);
    expect(ease.acceleration(m)).toBe(0);
    const e = 0.8;
    const expected =
      (v0 * t1) / 2 + v0 * (t2 - t1) + (v0 - (0.5 * v0 * (e - t2)) / (1 - t2)) * (e - t2);
    expect(ease.position(e)).toBeCloseTo(expected, 15);
    expect(ease.velocity(e)).toBeCloseTo(v0 * (1 - (e - t2) / (1 - t2)), 15);
    expect(ease.acceleration(e)).toBeCloseTo(-v0 / (1 - t2), 14);
  });

  it('has a = ±a₀ only in the symmetric case t₁ = 1 − t₂', () => {
    const symmetric = easeParabolic(0.25, 0.75);
    expect(symmetric.acceleration(0.9)).toBeCloseTo(-symmetric.acceleration(0.1), 14);
    const lopsided = easeParabolic(0.1, 0.5);
    expect(lopsided.acceleration(0.9)).not.toBeCloseTo(-lopsided.acceleration(0.05), 3);
  });

  it('returns the right-hand acceleration at a split and the left-hand one at t = 1', () => {
    const ease = easeParabolic(0.25, 0.75);
    expect(ease.acceleration(0.25)).toBe(0);
    expect(ease.acceleration(0.75)).toBe(-ease.decelerationRate);
    expect(ease.acceleration(1)).toBe(-ease.decelerationRate);
    expect(ease.acceleration(0)).toBe(ease.accelerationRate);
  });

  it('is constant speed when t₁ = 0 and t₂ = 1', () => {
    const ease = easeParabolic(0, 1);
    expect(ease.cruiseSpeed).toBe(1);
    for (const t of [0, 0.3, 1]) expect(ease.position(t)).toBeCloseTo(t, 15);
  });

  it('has no cruise when t₁ = t₂: a triangle of speed peaking at 2', () => {
    const ease = easeParabolic(0.5, 0.5);
    expect(ease.cruiseSpeed).toBe(2);
    expect(ease.velocity(0.5)).toBe(2);
    expect(ease.position(0.5)).toBe(0.5);
  });

  it('property: for random t₁ ≤ t₂ it ends at 1, never runs back, and is C¹ at the splits', () => {
    fc.assert(
      fc.property(splitTimes, ([t1, t2]) => {
        const ease = easeParabolic(t1, t2);
        expect(ease.position(1)).toBeCloseTo(1, 14);
        let slowest = Infinity;
        for (let i = 0; i <= 40; i++) slowest = Math.min(slowest, ease.velocity(i / 40));
        expect(slowest).toBeGreaterThanOrEqual(0);
        if (t1 > 1e-9) {
          expect(Math.abs(ease.position(t1 - 1e-14) - ease.position(t1))).toBeLessThan(1e-12);
          expect(Math.abs(ease.velocity(t1 * (1 - 1e-15)) - ease.velocity(t1))).toBeLessThan(1e-12);
        }
        if (t2 < 1 - 1e-9 && t2 > t1) {
          expect(Math.abs(ease.position(t2 + 1e-14) - ease.position(t2))).toBeLessThan(1e-12);
          expect(Math.abs(ease.velocity(t2 + 1e-15) - ease.velocity(t2))).toBeLessThan(1e-12);
        }
      }),
      { seed: 2016, numRuns: 300 },
    );
  });

  it('property: the integral of v over [0, 1] is 1 (distance area of the speed trapezoid)', () => {
    fc.assert(
      fc.property(splitTimes, ([t1, t2]) => {
        const ease = easeParabolic(t1, t2);
        const pieces = [0, t1, t2, 1];
        let total = 0;
        for (let i = 0; i < 3; i++)
          total += integrate((t) => ease.velocity(t), pieces[i]!, pieces[i + 1]!, 2);
        expect(total).toBeCloseTo(1, 12);
      }),
      { seed: 2016, numRuns: 100 },
    );
  });
});
