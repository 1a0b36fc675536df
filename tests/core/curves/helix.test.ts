import { describe, expect, it } from 'vitest';
import { createHelix, helixArcLength } from '../../../src/core/curves/helix';
import { length, maxAbsDifference } from '../../../src/core/vector';
import { interiorSamples, relativeDifference, richardsonDerivative } from './numeric-reference';

describe('helix', () => {
  it('where u runs over [0, 1], P(u) = (r cos θ, r sin θ, c θ) with θ = 2π·turns·u', () => {
    const helix = createHelix(2, 0.5, 3);
    for (const u of interiorSamples(0, 1, 13)) {
      const theta = 2 * Math.PI * 3 * u;
      expect(
        maxAbsDifference(helix.point(u), [2 * Math.cos(theta), 2 * Math.sin(theta), 0.5 * theta]),
      ).toBeLessThan(1e-14);
    }
    expect(maxAbsDifference(helix.point(0), [2, 0, 0])).toBe(0);
  });

  it('where the speed is measured, it is the constant 2π·turns·√(r² + c²)', () => {
    const helix = createHelix(2, 0.5, 3);
    const expected = 2 * Math.PI * 3 * Math.sqrt(4 + 0.25);
    for (const u of interiorSamples(0, 1, 13)) {
      expect(length(helix.firstDerivative(u))).toBeCloseTo(expected, 12);
    }
    expect(helixArcLength(helix, 0.5)).toBeCloseTo(expected / 2, 12);
    expect(helixArcLength(helix)).toBeCloseTo(expected, 12);
  });

  it('where P′ and P″ are compared with Richardson differences, they agree', () => {
    const helix = createHelix(1.5, -0.3, 1.25);
    for (const u of interiorSamples(0.02, 0.98, 11)) {
      const first = richardsonDerivative((v) => helix.point(v), u, 0.01);
      const second = richardsonDerivative((v) => helix.firstDerivative(v), u, 0.01);
      expect(relativeDifference(helix.firstDerivative(u), first)).toBeLessThan(1e-9);
      expect(relativeDifference(helix.secondDerivative(u), second)).toBeLessThan(1e-9);
    }
  });

  it('where turns = 0 the helix is the constant point, and NaN raises a RangeError', () => {
    const still = createHelix(1, 1, 0);
    expect(still.point(0.7)).toEqual([1, 0, 0]);
    expect(length(still.firstDerivative(0.7))).toBe(0);
    expect(() => createHelix(NaN, 1, 1)).toThrow(RangeError);
    expect(() => createHelix(1, Infinity, 1)).toThrow(RangeError);
  });
});
