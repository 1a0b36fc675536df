import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { adaptiveGaussArcLength } from '../../../src/core/arc-length/adaptive-gauss';
import {
  arcLengthFromTable,
  forwardDifferenceTable,
  parameterFromTable,
} from '../../../src/core/arc-length/forward-differences';
import { createBezier } from '../../../src/core/curves/bezier';
import { createPolyline } from '../../../src/core/curves/polyline';
import type { ArcLength, Parameter } from '../../../src/core/units';
import { cuspCubic, gentleCubic } from './fixtures';

const u = (x: number) => x as Parameter;
const s = (x: number) => x as ArcLength;
const trueLength = (curve = gentleCubic()) => adaptiveGaussArcLength(curve, u(0), u(1)).value;

describe('forwardDifferenceTable', () => {
  it('is exact on a straight segment: G(u) = u·|P₁ − P₀|', () => {
    const line = createBezier([
      [0, 0, 0],
      [3, 4, 0],
    ]);
    const { value, evaluations } = forwardDifferenceTable(line, 10);
    expect(evaluations.points).toBe(11);
    value.lengths.forEach((g, i) => expect(g).toBeCloseTo(5 * value.parameters[i]!, 14));
  });

  it('falls short of the arc by O(N⁻²), and the Richardson estimate predicts the shortfall', () => {
    const exact = trueLength();
    const errors = [50, 100, 200].map((n) => {
      const table = forwardDifferenceTable(gentleCubic(), n);
      const length = table.value.lengths[n]!;
      expect(length).toBeLessThan(exact); // a chord is never longer than its arc
      expect(table.errorEstimate! / (exact - length)).toBeCloseTo(1, 1);
      return exact - length;
    });
    expect(errors[0]! / errors[1]!).toBeCloseTo(4, 0);
    expect(errors[1]! / errors[2]!).toBeCloseTo(4, 0);
  });

  it('rejects a non-integer or non-positive interval count', () => {
    expect(() => forwardDifferenceTable(gentleCubic(), 0)).toThrow(RangeError);
    expect(() => forwardDifferenceTable(gentleCubic(), 2.5)).toThrow(RangeError);
  });
});

describe('table lookups', () => {
  const table = forwardDifferenceTable(gentleCubic(), 64).value;

  it('returns the table entries themselves at the table points, both directions', () => {
    for (const interpolation of ['linear', 'cubic'] as const) {
      for (const i of [0, 7, 32, 64]) {
        const g = table.lengths[i]!;
        expect(arcLengthFromTable(table, u(table.parameters[i]!), interpolation).value).toBeCloseTo(
          g,
          14,
        );
        expect(parameterFromTable(table, s(g), interpolation).value).toBeCloseTo(
          table.parameters[i]!,
          14,
        );
      }
    }
  });

  it('inverts itself: u(s(u)) = u, exactly when linear, to the interpolation error when cubic', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (x) => {
        const linear = arcLengthFromTable(table, u(x), 'linear').value;
        expect(parameterFromTable(table, linear, 'linear').value).toBeCloseTo(x, 12);
        // The cubic through (G, u) is not exactly the inverse of the cubic through (u, G): they
        // agree to the interpolation error.
        const cubic = arcLengthFromTable(table, u(x), 'cubic').value;
        expect(Math.abs(parameterFromTable(table, cubic, 'cubic').value - x)).toBeLessThan(1e-6);
      }),
      { numRuns: 200, seed: 20261215 },
    );
  });

  it('is monotone in both directions', () => {
    for (const interpolation of ['linear', 'cubic'] as const) {
      let previousS = -1;
      let previousU = -1;
      for (let k = 0; k <= 500; k++) {
        const x = k / 500;
        const sx = arcLengthFromTable(table, u(x), interpolation).value;
        const ux = parameterFromTable(table, s(x * table.lengths[64]!), interpolation).value;
        expect(sx).toBeGreaterThanOrEqual(previousS);
        expect(ux).toBeGreaterThanOrEqual(previousU);
        previousS = sx;
        previousU = ux;
      }
    }
  });

  it('interpolates an exact table to second order linearly and third order with the cubic', () => {
    // Interpolating exact G between entries isolates the interpolation error from the chords'.
    const curve = gentleCubic();
    const maxError = (n: number, interpolation: 'linear' | 'cubic'): number => {
      const parameters = Array.from({ length: n + 1 }, (_, i) => i / n);
      const lengths = parameters.map((x) => adaptiveGaussArcLength(curve, u(0), u(x)).value);
      let worst = 0;
      for (let k = 0; k < 60; k++) {
        const x = (k + 0.5) / 60;
        const exact = adaptiveGaussArcLength(curve, u(0), u(x)).value;
        const value = arcLengthFromTable({ parameters, lengths }, u(x), interpolation).value;
        worst = Math.max(worst, Math.abs(value - exact));
      }
      return worst;
    };
    const linearRatio = maxError(32, 'linear') / maxError(64, 'linear');
    expect(linearRatio).toBeGreaterThan(3);
    expect(linearRatio).toBeLessThan(5);
    expect(maxError(32, 'cubic') / maxError(64, 'cubic')).toBeGreaterThan(7);
    expect(maxError(64, 'cubic')).toBeLessThan(maxError(64, 'linear') / 20);
  });

  it('clamps s outside [0, G(1)] and u outside [0, 1]', () => {
    expect(parameterFromTable(table, s(-3)).value).toBe(0);
    expect(parameterFromTable(table, s(1e9)).value).toBe(1);
    expect(arcLengthFromTable(table, u(2)).value).toBe(table.lengths[64]);
  });

  it('maps a stationary stretch (repeated polyline point) to its start', () => {
    const curve = createPolyline([
      [0, 0, 0],
      [1, 0, 0],
      [1, 0, 0],
      [2, 0, 0],
    ]);
    const stationary = forwardDifferenceTable(curve, 3).value;
    expect(parameterFromTable(stationary, s(1)).value).toBeCloseTo(1 / 3, 15);
  });

  it('rejects NaN with a RangeError', () => {
    expect(() => parameterFromTable(table, s(NaN))).toThrow(RangeError);
    expect(() => arcLengthFromTable(table, u(NaN))).toThrow(RangeError);
  });

  it('agrees with a cusp curve only to the table spacing (the method’s known limit)', () => {
    const cusp = forwardDifferenceTable(cuspCubic(), 200);
    expect(Math.abs(cusp.value.lengths[200]! - trueLength(cuspCubic()))).toBeLessThan(1e-4);
  });
});
