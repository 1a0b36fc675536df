import { describe, expect, it } from 'vitest';
import { adaptiveGaussArcLength } from '../../../src/core/arc-length/adaptive-gauss';
import { createCatmullRom } from '../../../src/core/curves/catmull-rom';
import { createHelix } from '../../../src/core/curves/helix';
import type { Parameter } from '../../../src/core/units';
import { CUSP_LENGTH, SHARP_TURN_POINTS, cuspCubic, cuspThirdCubic, gentleCubic } from './fixtures';

const u = (x: number) => x as Parameter;

describe('adaptiveGaussArcLength', () => {
  it('measures a helix to its closed form t·√(r² + c²)', () => {
    const helix = createHelix(1.5, 0.3, 2);
    const result = adaptiveGaussArcLength(helix, u(0), u(0.7));
    expect(result.value).toBeCloseTo(2 * Math.PI * 2 * 0.7 * Math.hypot(1.5, 0.3), 12);
  });

  it('measures the cusp cubic to 2√2 − 1 with an honest error estimate', () => {
    const result = adaptiveGaussArcLength(cuspCubic(), u(0), u(1));
    expect(Math.abs(result.value - CUSP_LENGTH)).toBeLessThan(1e-14);
    expect(result.errorEstimate).not.toBeNull();
    expect(result.errorEstimate!).toBeLessThan(1e-13 * CUSP_LENGTH);
    expect(result.evaluations.firstDerivatives).toBeGreaterThan(0);
  });

  // Regression: with the cusp at ½ just inside [0.5, 0.998], the whole and its left half missed
  // the kink alike, agreed, and the length came out 7e-6 short.
  it('is not fooled by a cusp close to the end of an interval', () => {
    const curve = cuspCubic();
    const b = 0.9978381761618138;
    const split =
      adaptiveGaussArcLength(curve, u(0), u(0.5)).value +
      adaptiveGaussArcLength(curve, u(0.5), u(b)).value;
    expect(adaptiveGaussArcLength(curve, u(0), u(b)).value).toBeCloseTo(split, 13);
  });

  it('is additive over a split at any point, including a cusp at ⅓', () => {
    const curve = cuspThirdCubic();
    const whole = adaptiveGaussArcLength(curve, u(0), u(1)).value;
    for (const m of [0.2, 1 / 3, 0.61]) {
      const parts =
        adaptiveGaussArcLength(curve, u(0), u(m)).value +
        adaptiveGaussArcLength(curve, u(m), u(1)).value;
      expect(parts).toBeCloseTo(whole, 13);
    }
  });

  it('gives the negated length for b < a and 0 for an empty interval', () => {
    const curve = gentleCubic();
    const forward = adaptiveGaussArcLength(curve, u(0.2), u(0.8)).value;
    expect(adaptiveGaussArcLength(curve, u(0.8), u(0.2)).value).toBeCloseTo(-forward, 15);
    expect(adaptiveGaussArcLength(curve, u(0.4), u(0.4)).value).toBe(0);
  });

  // Regression: near a sharp turn one ulp of u moves |P′| by ~1e-13 of itself, so a 1e-15
  // tolerance was never met and the refinement grew exponentially.
  it('finishes on a sharp Catmull-Rom turn at a tolerance below rounding', () => {
    const curve = createCatmullRom(SHARP_TURN_POINTS);
    const result = adaptiveGaussArcLength(curve, u(0.5625), u(0.578125), {
      tolerance: 1e-15,
      points: 10,
    });
    expect(result.evaluations.firstDerivatives).toBeLessThan(20_000);
    const coarse = adaptiveGaussArcLength(curve, u(0.5625), u(0.578125)).value;
    expect(result.value).toBeCloseTo(coarse, 13);
  });

  it('rejects NaN or infinite input with a RangeError', () => {
    expect(() => adaptiveGaussArcLength(gentleCubic(), u(NaN), u(1))).toThrow(RangeError);
    expect(() => adaptiveGaussArcLength(gentleCubic(), u(0), u(Infinity))).toThrow(RangeError);
  });
});
