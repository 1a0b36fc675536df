// Newton–Raphson, bisection and safeguarded Newton for u given s (one file: the point is the
// comparison, the seed's two failure modes of plain Newton and the safeguarded version's cure).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { adaptiveGaussArcLength } from '../../../src/core/arc-length/adaptive-gauss';
import { bisectionParameter } from '../../../src/core/arc-length/bisection';
import { newtonRaphsonParameter } from '../../../src/core/arc-length/newton-raphson';
import { safeguardedNewtonParameter } from '../../../src/core/arc-length/safeguarded-newton';
import { createCubicBezier } from '../../../src/core/curves/bezier';
import type { ArcLength, Parameter } from '../../../src/core/units';
import { CUSP_LENGTH, cuspCubic, gentleCubic } from './fixtures';

const s = (x: number) => x as ArcLength;
const u = (x: number) => x as Parameter;
const lengthTo = (x: number, curve = gentleCubic()) =>
  adaptiveGaussArcLength(curve, u(0), u(x)).value;

describe('newtonRaphsonParameter', () => {
  it('converges quadratically on a smooth curve', () => {
    const target = lengthTo(0.37);
    const result = newtonRaphsonParameter(gentleCubic(), s(target));
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.value).toBeCloseTo(0.37, 13);
    expect(result.iterations).toBeLessThanOrEqual(6);
  });

  it('fails as the seed warns: an iterate leaves [0, 1] (a step from a slow stretch overshoots)', () => {
    // Start next to the cusp, where |P′| is tiny, aiming far along: the step is huge.
    const result = newtonRaphsonParameter(cuspCubic(), s(0.95 * CUSP_LENGTH), {
      initialGuess: 0.45,
    });
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.reason).toBe('left-domain');
    expect(result.lastIterate).toBeGreaterThan(1);
  });

  it('fails as the seed warns: the derivative vanishes at the cusp (division by ~0)', () => {
    const result = newtonRaphsonParameter(cuspCubic(), s(0.3), { initialGuess: 0.5 });
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.reason).toBe('zero-derivative');
    expect(result.lastIterate).toBe(0.5);
  });

  it('reaches u = 1 at exactly s = L on a collinear cubic with uneven control points', () => {
    // Length 3; the step from the proportional guess lands at 1 + 2e-16 by rounding alone.
    const line = createCubicBezier([0, 0, 0], [2, 0, 0], [2.5, 0, 0], [3, 0, 0]);
    for (const target of [3, 3.5]) {
      const result = newtonRaphsonParameter(line, s(target));
      expect(result.ok && result.value).toBe(1);
    }
    const start = newtonRaphsonParameter(line, s(-1));
    expect(start.ok && start.value).toBe(0);
  });

  it('measures s from u₁ when a start is given', () => {
    const target = lengthTo(0.8) - lengthTo(0.3);
    const result = newtonRaphsonParameter(gentleCubic(), s(target), { start: 0.3 });
    expect(result.ok && result.value).toBeCloseTo(0.8, 12);
  });
});

describe('safeguardedNewtonParameter', () => {
  it('survives both of plain Newton’s failures and agrees with bisection', () => {
    const curve = cuspCubic();
    for (const [target, guess] of [
      [0.95 * CUSP_LENGTH, 0.45],
      [0.3, 0.5],
      [CUSP_LENGTH, 0.499],
    ] as const) {
      const safe = safeguardedNewtonParameter(curve, s(target), { initialGuess: guess });
      const bisected = bisectionParameter(curve, s(target));
      expect(safe.ok && bisected.ok).toBe(true);
      if (!safe.ok || !bisected.ok) return;
      expect(safe.value).toBeGreaterThanOrEqual(0);
      expect(safe.value).toBeLessThanOrEqual(1);
      expect(safe.value).toBeCloseTo(bisected.value, 12);
    }
  });

  it('finds the cusp itself: s = LEN(0, ½) gives u = ½', () => {
    const curve = cuspCubic();
    const result = safeguardedNewtonParameter(curve, s(lengthTo(0.5, curve)));
    // Near a cusp s − s_c ≈ ½|P″|(u − ½)², so an s rounding error δ moves u by √(2δ/|P″|).
    expect(result.ok && Math.abs(result.value - 0.5)).toBeLessThan(1e-7);
  });

  it('inverts LEN on a smooth curve to the parameter tolerance (fast-check)', () => {
    const curve = gentleCubic();
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (x) => {
        const result = safeguardedNewtonParameter(curve, s(lengthTo(x, curve)));
        expect(result.ok && Math.abs(result.value - x)).toBeLessThan(1e-12);
      }),
      { numRuns: 40, seed: 20261215 },
    );
  });

  it('clamps s outside [0, LEN(u₁, 1)]', () => {
    const curve = gentleCubic();
    const below = safeguardedNewtonParameter(curve, s(-1));
    const above = safeguardedNewtonParameter(curve, s(1e6));
    expect(below.ok && below.value).toBeCloseTo(0, 14);
    expect(above.ok && above.value).toBeCloseTo(1, 14);
  });

  it('reports no-convergence when given too few iterations', () => {
    const result = safeguardedNewtonParameter(cuspCubic(), s(0.3), {
      initialGuess: 0.5,
      maxIterations: 2,
    });
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.reason).toBe('no-convergence');
  });

  it('rejects NaN with a RangeError', () => {
    expect(() => safeguardedNewtonParameter(gentleCubic(), s(NaN))).toThrow(RangeError);
    expect(() => newtonRaphsonParameter(gentleCubic(), s(1), { initialGuess: NaN })).toThrow(
      RangeError,
    );
  });
});

describe('bisectionParameter', () => {
  it('converges linearly (one bit per step) with the bracket as its error estimate', () => {
    const target = lengthTo(0.61);
    const result = bisectionParameter(gentleCubic(), s(target));
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(Math.abs(result.value - 0.61)).toBeLessThanOrEqual(result.errorEstimate! + 1e-15);
    expect(result.iterations).toBeGreaterThan(40);
    expect(result.iterations).toBeLessThanOrEqual(60);
  });

  it('is indifferent to the cusp', () => {
    const curve = cuspCubic();
    const target = lengthTo(0.52, curve);
    const result = bisectionParameter(curve, s(target));
    expect(result.ok && result.value).toBeCloseTo(0.52, 10);
  });
});
