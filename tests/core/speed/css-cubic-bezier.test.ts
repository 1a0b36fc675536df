import { describe, expect, it } from 'vitest';
import { cssCubicBezier } from '../../../src/core/speed/css-cubic-bezier';
import { integrate } from './quadrature';

/** Reference: bisection on x(u) = t to the last bit, independent of the Newton solver. */
function referenceProgress(x1: number, y1: number, x2: number, y2: number, t: number): number {
  const bezier = (p1: number, p2: number, u: number) =>
    3 * u * (1 - u) ** 2 * p1 + 3 * u * u * (1 - u) * p2 + u ** 3;
  let low = 0;
  let high = 1;
  for (let i = 0; i < 200; i++) {
    const middle = 0.5 * (low + high);
    if (middle === low || middle === high) break;
    if (bezier(x1, x2, middle) < t) low = middle;
    else high = middle;
  }
  return bezier(y1, y2, 0.5 * (low + high));
}

describe('cssCubicBezier', () => {
  const ease = cssCubicBezier(0.25, 0.1, 0.25, 1);

  it.each([0.25, 0.5, 0.75])(
    'gives ease(%s) as the bisection reference (1e-6 browser, 1e-12 exact)',
    (t) => {
      const reference = referenceProgress(0.25, 0.1, 0.25, 1, t);
      expect(Math.abs(ease.progress(t) - reference)).toBeLessThan(1e-6);
      expect(Math.abs(ease.position(t) - reference)).toBeLessThan(1e-12);
    },
  );

  it('keeps the recorded values of ease at ¼, ½, ¾: 0.408511, 0.802403, 0.960459 (regression)', () => {
    expect(ease.progress(0.25)).toBeCloseTo(0.408511, 6);
    expect(ease.progress(0.5)).toBeCloseTo(0.802403, 6);
    expect(ease.progress(0.75)).toBeCloseTo(0.960459, 6);
  });

  it('agrees with the reference on a grid for all keywords', () => {
    const keywords = [
      [0.25, 0.1, 0.25, 1],
      [0.42, 0, 1, 1],
      [0, 0, 0.58, 1],
      [0.42, 0, 0.58, 1],
    ] as const;
    for (const [x1, y1, x2, y2] of keywords) {
      const curve = cssCubicBezier(x1, y1, x2, y2);
      for (let i = 0; i <= 50; i++) {
        const t = i / 50;
        const reference = referenceProgress(x1, y1, x2, y2, t);
        expect(Math.abs(curve.progress(t) - reference)).toBeLessThan(1e-6);
        expect(Math.abs(curve.position(t) - reference)).toBeLessThan(1e-12);
      }
    }
  });

  it('is the identity for linear, cubic-bezier(0, 0, 1, 1)', () => {
    const linear = cssCubicBezier(0, 0, 1, 1);
    for (const t of [0, 0.1, 0.5, 0.9, 1]) {
      expect(linear.position(t)).toBeCloseTo(t, 15);
      expect(linear.velocity(t)).toBeCloseTo(1, 12);
    }
  });

  it('falls back to bisection where Newton stalls (x′ = 0 at the middle of cubic-bezier(1, 0, 0, 1))', () => {
    const curve = cssCubicBezier(1, 0, 0, 1);
    expect(curve.progress(0.5)).toBeCloseTo(0.5, 5);
    for (const t of [0.3, 0.49, 0.51, 0.7]) {
      expect(Math.abs(curve.progress(t) - referenceProgress(1, 0, 0, 1, t))).toBeLessThan(1e-5);
    }
  });

  it('stops where the browser stops: |x(u) − t| < 1e-7, so beside a vertical tangent y is off by 1.2e-4', () => {
    // cubic-bezier(0, 1, 0, 1) is x = u³, y = 1 − (1 − u)³: the u behind a progress is exact.
    const curve = cssCubicBezier(0, 1, 0, 1);
    for (const t of [1e-5, 5e-5, 1e-4, 1e-3, 0.1, 0.5]) {
      const u = 1 - Math.cbrt(1 - curve.progress(t));
      expect(Math.abs(u ** 3 - t)).toBeLessThan(1.01e-7);
    }
    const error = Math.abs(curve.progress(1e-5) - curve.position(1e-5));
    expect(error).toBeGreaterThan(1.1e-4);
    expect(error).toBeLessThan(1.3e-4);
  });

  it('solves to the last bits of u at tiny times beside a vertical tangent (not only |x − t| < 4e-16)', () => {
    // x = u³, y = 1 − (1 − u)³: s(t) = 1 − (1 − ∛t)³ ≈ 3∛t. An absolute test on x accepted any
    // u < 7e-6 for t < 4e-16, an error of up to 2e-5 in s.
    const curve = cssCubicBezier(0, 1, 0, 1);
    for (const t of [1e-30, 1e-18, 1e-12, 1e-6]) {
      const c = Math.cbrt(t);
      const exact = 3 * c - 3 * c * c + c * c * c; // 1 − (1 − c)³ without the cancellation
      expect(Math.abs(curve.position(t) - exact)).toBeLessThan(1e-14 * exact);
    }
  });

  it('extrapolates outside [0, 1] with Chromium’s end gradients', () => {
    expect(ease.progress(-0.5)).toBeCloseTo(-0.2, 15); // y1/x1 = 0.4
    expect(ease.progress(1.5)).toBe(1); // (y2 − 1)/(x2 − 1) = 0
    const back = cssCubicBezier(0.5, -0.5, 0.5, 1.5);
    expect(back.progress(1.2)).toBeCloseTo(1 + ((1.5 - 1) / (0.5 - 1)) * 0.2, 15);
  });

  it('allows y outside [0, 1] (overshoot) and the speed then goes negative', () => {
    const back = cssCubicBezier(0.6, -0.3, 0.4, 1.3);
    expect(back.position(0.1)).toBeLessThan(0);
    expect(back.velocity(0.05)).toBeLessThan(0);
  });

  it('has velocity y′/x′ that integrates to the change of position', () => {
    const curve = cssCubicBezier(0.3, 0.8, 0.6, 0.2);
    expect(integrate((t) => curve.velocity(t), 0.1, 0.9)).toBeCloseTo(
      curve.position(0.9) - curve.position(0.1),
      11,
    );
    expect(integrate((t) => curve.acceleration(t), 0.1, 0.9)).toBeCloseTo(
      curve.velocity(0.9) - curve.velocity(0.1),
      9,
    );
  });

  it('gives the limit slopes at vertical tangents: finite by L’Hôpital, else +Infinity', () => {
    // ease-out starts with x′ = y′ = 0: dy/dx → y″/x″ = y2/x2.
    expect(cssCubicBezier(0, 0, 0.58, 1).velocity(0)).toBeCloseTo(1 / 0.58, 14);
    const vertical = cssCubicBezier(0, 0.5, 1, 0.5);
    expect(vertical.velocity(0)).toBe(Infinity);
    expect(vertical.velocity(1)).toBe(Infinity);
    expect(vertical.acceleration(0)).toBe(-Infinity);
    // Just inside, the velocity is finite and large.
    expect(vertical.velocity(1e-6)).toBeGreaterThan(100);
  });

  it('rejects x1 or x2 outside [0, 1] and non-finite numbers', () => {
    expect(() => cssCubicBezier(1.2, 0, 0.5, 1)).toThrow(RangeError);
    expect(() => cssCubicBezier(0.2, 0, -0.1, 1)).toThrow(/x2/);
    expect(() => cssCubicBezier(0.2, NaN, 0.5, 1)).toThrow(/y1/);
    expect(() => ease.position(NaN)).toThrow(RangeError);
  });
});
