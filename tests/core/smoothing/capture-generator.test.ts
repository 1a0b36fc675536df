import { describe, expect, it } from 'vitest';
import {
  createRandom,
  generateCapture,
  rmsDistance,
  type CaptureSettings,
} from '../../../src/core/smoothing';
import { distance, type Vec3 } from '../../../src/core/vector';

const circle = (t: number): Vec3 => [Math.cos(t), 0.2 * t, Math.sin(t)];
const settings: CaptureSettings = {
  path: circle,
  rate: 100,
  duration: 20,
  noiseSigma: 0.02,
  seed: 42,
};

describe('createRandom', () => {
  it('repeats its sequence for a seed and differs between seeds', () => {
    const a = createRandom(5);
    const b = createRandom(5);
    const c = createRandom(6);
    const first = [a.uniform(), a.uniform(), a.normal()];
    expect([b.uniform(), b.uniform(), b.normal()]).toEqual(first);
    expect(c.uniform()).not.toBe(first[0]);
  });

  it('mulberry32 regression: the first outputs of seed 1', () => {
    const r = createRandom(1);
    // Reference values of the published algorithm (t >>> 0 / 2³²) for seed 1.
    expect(r.uniform()).toBeCloseTo(0.6270739405881613, 15);
    expect(r.uniform()).toBeCloseTo(0.002735721180215478, 15);
  });

  it('normal deviates have mean 0 and variance 1 (10⁴ draws, 4σ bounds)', () => {
    const r = createRandom(11);
    const values = Array.from({ length: 10000 }, () => r.normal());
    const mean = values.reduce((s, v) => s + v, 0) / values.length;
    const variance = values.reduce((s, v) => s + (v - mean) ** 2, 0) / values.length;
    expect(Math.abs(mean)).toBeLessThan(0.04);
    expect(Math.abs(variance - 1)).toBeLessThan(0.06);
  });
});

describe('generateCapture', () => {
  it('reproduces a capture exactly from the same settings (what a link relies on)', () => {
    expect(generateCapture(settings)).toEqual(generateCapture(settings));
    expect(generateCapture({ ...settings, seed: 43 }).points).not.toEqual(
      generateCapture(settings).points,
    );
  });

  it('keeps the truth: σ = 0 gives the path itself at tᵢ = i/rate', () => {
    const clean = generateCapture({ ...settings, noiseSigma: 0 });
    expect(clean.points.length).toBe(2001);
    expect(clean.points).toEqual(clean.truth);
    expect(clean.times[150]).toBeCloseTo(1.5, 14);
    expect(clean.truth[150]).toEqual(circle(1.5));
  });

  it('adds noise of the asked σ per coordinate (RMS distance ≈ σ√3 within 5 %)', () => {
    const capture = generateCapture(settings);
    expect(rmsDistance(capture.points, capture.truth) / (0.02 * Math.sqrt(3))).toBeCloseTo(1, 1);
  });

  it('throws spiked samples off by the magnitude', () => {
    const capture = generateCapture({
      ...settings,
      noiseSigma: 0,
      spikes: { probability: 0.02, magnitude: 0.5 },
    });
    expect(capture.spikes.length).toBeGreaterThan(20);
    capture.spikes.forEach((i) =>
      expect(distance(capture.points[i]!, capture.truth[i]!)).toBeCloseTo(0.5, 12),
    );
  });

  it("'hold' dropouts repeat the last sample, 'remove' leaves gaps with increasing times", () => {
    const hold = generateCapture({
      ...settings,
      dropouts: { probability: 0.01, maxLength: 5, mode: 'hold' },
    });
    expect(hold.dropouts.length).toBeGreaterThan(10);
    hold.dropouts.forEach((i) => expect(hold.points[i]).toBe(hold.points[i - 1]));
    const remove = generateCapture({
      ...settings,
      dropouts: { probability: 0.01, maxLength: 5, mode: 'remove' },
    });
    expect(remove.points.length).toBeLessThan(2001);
    for (let i = 1; i < remove.times.length; i++)
      expect(remove.times[i]).toBeGreaterThan(remove.times[i - 1]!);
    remove.dropouts.forEach((i) =>
      expect(remove.times[i]! - remove.times[i - 1]!).toBeGreaterThan(0.015),
    );
  });

  it('refuses NaN from the path and settings out of range', () => {
    expect(() => generateCapture({ ...settings, path: () => [Number.NaN, 0, 0] })).toThrow(
      /path\(0\)/,
    );
    expect(() => generateCapture({ ...settings, rate: 0 })).toThrow(RangeError);
    expect(() =>
      generateCapture({ ...settings, spikes: { probability: 2, magnitude: 1 } }),
    ).toThrow(RangeError);
  });
});
