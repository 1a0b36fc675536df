import { describe, expect, it } from 'vitest';
import { adaptiveForwardDifferenceTable } from '../../../src/core/arc-length/adaptive-forward-differences';
import { adaptiveGaussArcLength } from '../../../src/core/arc-length/adaptive-gauss';
import { forwardDifferenceTable } from '../../../src/core/arc-length/forward-differences';
import { createPolyline } from '../../../src/core/curves/polyline';
import type { Parameter } from '../../../src/core/units';
import { cuspCubic, gentleCubic, quadratic } from './fixtures';

const u = (x: number) => x as Parameter;

describe('adaptiveForwardDifferenceTable', () => {
  it('reaches the length within its own error estimate', () => {
    const curve = gentleCubic();
    const exact = adaptiveGaussArcLength(curve, u(0), u(1)).value;
    const result = adaptiveForwardDifferenceTable(curve, { tolerance: 1e-8 });
    const length = result.value.lengths.at(-1)!;
    expect(exact - length).toBeGreaterThan(0);
    expect(exact - length).toBeLessThan(3 * result.errorEstimate!);
    expect(exact - length).toBeGreaterThan(result.errorEstimate! / 3);
  });

  it('spends its points where the polyline is far from the curve', () => {
    // The quadratic's tight bend is at u ≈ 0.4; its ends are nearly straight.
    const { value } = adaptiveForwardDifferenceTable(quadratic(), { tolerance: 1e-8 });
    const gaps = value.parameters.slice(1).map((x, i) => x - value.parameters[i]!);
    const bend = gaps.filter((_, i) => Math.abs(value.parameters[i]! - 0.4) < 0.1);
    const ends = gaps.filter((_, i) => value.parameters[i]! > 0.9);
    expect(Math.max(...bend)).toBeLessThan(Math.min(...ends));
  });

  it('is more accurate than the uniform table for the same number of points', () => {
    const curve = cuspCubic();
    const exact = adaptiveGaussArcLength(curve, u(0), u(1)).value;
    const adaptive = adaptiveForwardDifferenceTable(curve, { tolerance: 1e-7 });
    const points = adaptive.evaluations.points;
    const uniform = forwardDifferenceTable(curve, points - 1).value;
    expect(exact - adaptive.value.lengths.at(-1)!).toBeLessThan(exact - uniform.lengths.at(-1)!);
  });

  it('adds nothing to a straight run: every midpoint lies on its chord', () => {
    const line = createPolyline([
      [0, 0, 0],
      [2, 0, 0],
    ]);
    const { value, evaluations, errorEstimate } = adaptiveForwardDifferenceTable(line);
    expect(value.lengths.at(-1)).toBeCloseTo(2, 15);
    expect(evaluations.points).toBe(9 + 8); // 8 starting intervals and their midpoints
    expect(errorEstimate).toBe(0);
  });

  it('keeps the table ascending in u and in s', () => {
    const { value } = adaptiveForwardDifferenceTable(cuspCubic(), { tolerance: 1e-6 });
    for (let i = 1; i < value.parameters.length; i++) {
      expect(value.parameters[i]!).toBeGreaterThan(value.parameters[i - 1]!);
      expect(value.lengths[i]!).toBeGreaterThanOrEqual(value.lengths[i - 1]!);
    }
  });

  it('rejects a NaN tolerance with a RangeError', () => {
    expect(() => adaptiveForwardDifferenceTable(gentleCubic(), { tolerance: NaN })).toThrow(
      RangeError,
    );
  });
});
