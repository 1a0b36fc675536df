import { describe, expect, it } from 'vitest';
import {
  derivativePolynomial,
  evaluatePolynomial,
  rootsInUnitInterval,
} from '../../../src/core/speed/polynomial';

describe('polynomial helpers', () => {
  it('evaluates and differentiates 1 + 2u + 3u²', () => {
    expect(evaluatePolynomial([1, 2, 3], 0.5)).toBe(2.75);
    expect(derivativePolynomial([1, 2, 3])).toEqual([2, 6]);
    expect(derivativePolynomial([5])).toEqual([0]);
  });

  it('finds the roots of (u − 0.2)(u − 0.5)(u − 0.9) in (0, 1)', () => {
    // u³ − 1.6u² + 0.73u − 0.09
    const roots = rootsInUnitInterval([-0.09, 0.73, -1.6, 1]);
    expect(roots).toHaveLength(3);
    [0.2, 0.5, 0.9].forEach((r, i) => expect(roots[i]!).toBeCloseTo(r, 14));
  });

  it('ignores roots outside (0, 1) and polynomials that are identically zero', () => {
    expect(rootsInUnitInterval([2, -1])).toEqual([]); // root at u = 2
    expect(rootsInUnitInterval([0, 0, 0])).toEqual([]);
    expect(rootsInUnitInterval([1])).toEqual([]);
  });

  it('finds two close roots of a quartic (a narrow dip below zero)', () => {
    // (u − 0.5)² − 1e-8 times (u² + 1): roots 0.5 ± 1e-4.
    const quadratic = [0.25 - 1e-8, -1, 1];
    const quartic = [quadratic[0]!, quadratic[1]!, quadratic[2]! + quadratic[0]!, quadratic[1]!, 1];
    const roots = rootsInUnitInterval(quartic);
    expect(roots).toHaveLength(2);
    expect(roots[0]!).toBeCloseTo(0.5 - 1e-4, 12);
    expect(roots[1]!).toBeCloseTo(0.5 + 1e-4, 12);
  });
});
