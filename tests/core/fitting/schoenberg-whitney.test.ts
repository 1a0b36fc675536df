import { describe, expect, it } from 'vitest';
import { clampedKnots, uniformKnots } from '../../../src/core/curves/bspline-basis';
import { designMatrix } from '../../../src/core/fitting/bspline-fit';
import { checkSchoenbergWhitney } from '../../../src/core/fitting/schoenberg-whitney';
import { conditionNumber } from '../../../src/core/fitting/singular-values';

describe('checkSchoenbergWhitney', () => {
  it('accepts n equally spaced parameters for a clamped cubic with n control points', () => {
    const knots = clampedKnots(4, 6);
    const parameters = Array.from({ length: 6 }, (_, j) => j / 5);
    expect(checkSchoenbergWhitney(knots, 4, parameters)).toEqual({ ok: true });
    expect(conditionNumber(designMatrix(knots, 4, parameters))).toBeLessThan(1e3);
  });

  it('rejects parameters crowded into one span and names the first control point without one', () => {
    const knots = clampedKnots(2, 4); // 0, 0, 1/3, 2/3, 1, 1: hat functions on thirds.
    const parameters = [0, 0.1, 0.2, 0.3];
    const result = checkSchoenbergWhitney(knots, 2, parameters);
    expect(result).toEqual({ ok: false, controlPoint: 2, support: [1 / 3, 1] });
    // The matrix is indeed rank deficient: columns 2 and 3 are zero.
    expect(conditionNumber(designMatrix(knots, 2, parameters))).toBe(Infinity);
  });

  it('agrees with the rank of N on uniform knots when a parameter sits on a support’s edge', () => {
    // Knots −1, −½, 0, ½, 1, 3/2, 2: N₀ lives on (−1, ½), N₃ on (½, 2).
    const knots = uniformKnots(3, 4);
    expect(checkSchoenbergWhitney(knots, 3, [0, 0.25, 0.75, 1]).ok).toBe(true);
    // u = ½ is on N₀'s edge (N₀(½) = 0), so N₀ has no sample: rank 3, not 4.
    const edge = [0.5, 0.6, 0.75, 1];
    expect(checkSchoenbergWhitney(knots, 3, edge)).toEqual({
      ok: false,
      controlPoint: 0,
      support: [-1, 0.5],
    });
    expect(conditionNumber(designMatrix(knots, 3, edge))).toBe(Infinity);
  });
});
