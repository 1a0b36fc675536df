import { describe, expect, it } from 'vitest';
import {
  lagInSamples,
  oneEuroAlpha,
  oneEuroFilter,
  oneEuroStep,
  type OneEuroState,
} from '../../../src/core/smoothing';
import type { Vec3 } from '../../../src/core/vector';

const RATE = 100;
const times = (n: number) => Array.from({ length: n }, (_, i) => i / RATE);

describe('oneEuroFilter', () => {
  it('α = 1/(1 + τ/Tₑ) with τ = 1/(2π f_c)', () => {
    const tau = 1 / (2 * Math.PI * 1.5);
    expect(oneEuroAlpha(1.5, 0.01)).toBeCloseTo(1 / (1 + tau / 0.01), 15);
  });

  it('follows the published recurrences step by step (hand-computed three samples)', () => {
    const parameters = { minCutoff: 1, beta: 0.5, derivativeCutoff: 1 };
    const x = [0, 1, 1.5];
    const out = oneEuroFilter(
      times(3),
      x.map((v) => [v, 0, 0] as Vec3),
      parameters,
    ).points;
    const a1 = oneEuroAlpha(1, 0.01);
    // Sample 1: Ẋ = (1 − 0)/0.01 = 100, Ẋ̂ = a1·100, f_c = 1 + 0.5·Ẋ̂, X̂ = α(f_c)·1.
    const d1 = a1 * 100;
    const x1 = oneEuroAlpha(1 + 0.5 * d1, 0.01) * 1;
    // Sample 2: Ẋ from the previous filtered value (the paper).
    const d2 = a1 * ((1.5 - x1) / 0.01) + (1 - a1) * d1;
    const alpha2 = oneEuroAlpha(1 + 0.5 * d2, 0.01);
    const x2 = alpha2 * 1.5 + (1 - alpha2) * x1;
    expect(out[0]![0]).toBe(0);
    expect(out[1]![0]).toBeCloseTo(x1, 15);
    expect(out[2]![0]).toBeCloseTo(x2, 15);
  });

  it('with β = 0 is the exponential average with α(min cutoff): lag (1 − α)/α on a ramp', () => {
    const n = 400;
    const ramp: Vec3[] = Array.from({ length: n }, (_, i) => [i, 0, 0]);
    const out = oneEuroFilter(times(n), ramp, { minCutoff: 2, beta: 0 }).points;
    const alpha = oneEuroAlpha(2, 1 / RATE);
    for (let i = 1; i < n; i++) {
      expect(out[i]![0]).toBeCloseTo(alpha * i + (1 - alpha) * out[i - 1]![0], 10);
    }
    // Steady state of the EMA on a ramp: x̂ = i − (1 − α)/α.
    expect(n - 1 - out[n - 1]![0]).toBeCloseTo((1 - alpha) / alpha, 8);
    expect(lagInSamples(out.slice(200), ramp.slice(200))).toBeCloseTo((1 - alpha) / alpha, 1);
  });

  it('a larger β cuts the lag on fast motion', () => {
    const n = 300;
    const ramp: Vec3[] = Array.from({ length: n }, (_, i) => [0.05 * i, 0, 0]);
    const slow = oneEuroFilter(times(n), ramp, { minCutoff: 1, beta: 0 }).points;
    const fast = oneEuroFilter(times(n), ramp, { minCutoff: 1, beta: 1 }).points;
    expect(n - 1 - fast[n - 1]![0] / 0.05).toBeLessThan(0.2 * (n - 1 - slow[n - 1]![0] / 0.05));
  });

  it('is causal: changing a later sample leaves every earlier output alone', () => {
    const base: Vec3[] = Array.from({ length: 50 }, (_, i) => [Math.sin(i), i % 3, 0]);
    const changed = base.map((p, i) => (i === 30 ? ([9, 9, 9] as Vec3) : p));
    const a = oneEuroFilter(times(50), base, { minCutoff: 1, beta: 0.1 }).points;
    const b = oneEuroFilter(times(50), changed, { minCutoff: 1, beta: 0.1 }).points;
    expect(b.slice(0, 30)).toEqual(a.slice(0, 30));
    expect(b[30]).not.toEqual(a[30]);
  });

  it("'raw' takes the derivative from the previous raw sample (later reference code)", () => {
    const x: Vec3[] = [
      [0, 0, 0],
      [1, 0, 0],
      [1.5, 0, 0],
    ];
    const raw = oneEuroFilter(times(3), x, { minCutoff: 1, beta: 0.5, derivativeOf: 'raw' }).points;
    const a1 = oneEuroAlpha(1, 0.01);
    const d1 = a1 * 100;
    const x1 = oneEuroAlpha(1 + 0.5 * d1, 0.01);
    const d2 = a1 * 50 + (1 - a1) * d1;
    const alpha2 = oneEuroAlpha(1 + 0.5 * d2, 0.01);
    expect(raw[2]![0]).toBeCloseTo(alpha2 * 1.5 + (1 - alpha2) * x1, 15);
  });

  it('live steps: a repeated timestamp leaves the state unchanged', () => {
    const parameters = { minCutoff: 1, beta: 0.2 };
    let state: OneEuroState | null = null;
    state = oneEuroStep(state, 0, [1, 2, 3], parameters);
    state = oneEuroStep(state, 0.01, [2, 2, 3], parameters);
    const again = oneEuroStep(state, 0.01, [50, 50, 50], parameters);
    expect(again).toBe(state);
  });

  it('refuses a zero cutoff, a negative β and NaN samples', () => {
    const p: Vec3[] = [[0, 0, 0]];
    expect(() => oneEuroFilter([0], p, { minCutoff: 0, beta: 0 })).toThrow(RangeError);
    expect(() => oneEuroFilter([0], p, { minCutoff: 1, beta: -1 })).toThrow(RangeError);
    expect(() => oneEuroFilter([0], [[Number.NaN, 0, 0]], { minCutoff: 1, beta: 0 })).toThrow(
      /points\[0\]/,
    );
  });
});
