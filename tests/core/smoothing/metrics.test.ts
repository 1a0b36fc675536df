import { describe, expect, it } from 'vitest';
import {
  FIVE_POINT_CUBIC_WEIGHTS,
  exponentialFrequencyResponse,
  filterPoints,
  firFrequencyResponse,
  lagInSamples,
  measuredFrequencyResponse,
  rmsDistance,
  smootherReport,
  threePointWeights,
} from '../../../src/core/smoothing';
import type { Vec3 } from '../../../src/core/vector';

describe('frequency response', () => {
  it('3-point average: cos²(πf), n passes cos²ⁿ(πf)', () => {
    const { frequencies, gains } = firFrequencyResponse(threePointWeights(1));
    frequencies.forEach((f, i) => expect(gains[i]).toBeCloseTo(Math.cos(Math.PI * f) ** 2, 14));
    const three = firFrequencyResponse(threePointWeights(3));
    three.frequencies.forEach((f, i) =>
      expect(three.gains[i]).toBeCloseTo(Math.cos(Math.PI * f) ** 6, 14),
    );
    expect(gains[gains.length - 1]).toBeCloseTo(0, 15);
  });

  it('5-point cubic: |(6 + 8 cos ω − 2 cos 2ω)/12|, 4/3 overshoot-free at 0, −1/3 at Nyquist', () => {
    const { frequencies, gains } = firFrequencyResponse(FIVE_POINT_CUBIC_WEIGHTS);
    frequencies.forEach((f, i) => {
      const w = 2 * Math.PI * f;
      expect(gains[i]).toBeCloseTo(Math.abs((6 + 8 * Math.cos(w) - 2 * Math.cos(2 * w)) / 12), 14);
    });
    expect(gains[0]).toBeCloseTo(1, 15);
    expect(gains[gains.length - 1]).toBeCloseTo(1 / 3, 14);
  });

  it('measured with sinusoids agrees with the closed form for an FIR filter (to 1e-3)', () => {
    const weights = threePointWeights(2);
    const measured = measuredFrequencyResponse((p) => filterPoints(p, weights, 'mirror'), 512);
    const closed = firFrequencyResponse(weights, measured.frequencies);
    measured.gains.forEach((g, i) => expect(Math.abs(g - closed.gains[i]!)).toBeLessThan(1e-3));
  });

  it('measured response at Nyquist fits the cosine alone (the sine vanishes on the samples)', () => {
    const measured = measuredFrequencyResponse(
      (p) => filterPoints(p, threePointWeights(1), 'mirror'),
      512,
      [0.5],
    );
    expect(measured.gains[0]).toBeLessThan(1e-12);
    const identity = measuredFrequencyResponse((p) => p, 512, [0.5]);
    expect(identity.gains[0]).toBeCloseTo(1, 12);
  });

  it('exponential average: 1 at f = 0 and α/(2 − α) at Nyquist', () => {
    const { gains } = exponentialFrequencyResponse(0.3);
    expect(gains[0]).toBeCloseTo(1, 15);
    expect(gains[gains.length - 1]).toBeCloseTo(0.3 / 1.7, 15);
  });
});

describe('lag and RMS', () => {
  const signal: Vec3[] = Array.from({ length: 200 }, (_, i) => [
    Math.sin(i / 9),
    Math.cos(i / 13),
    0,
  ]);

  it('finds an integer delay to 0.01 sample (the parabola refinement)', () => {
    const delayed = signal.map((_, i) => signal[Math.max(0, i - 4)]!);
    expect(Math.abs(lagInSamples(delayed, signal) - 4)).toBeLessThan(0.01);
  });

  it('a symmetric filter has no lag', () => {
    const smoothed = filterPoints(signal, threePointWeights(3), 'mirror');
    expect(Math.abs(lagInSamples(smoothed, signal))).toBeLessThan(1e-3);
  });

  it('RMS distance of a constant offset is the offset length', () => {
    expect(
      rmsDistance(
        signal,
        signal.map((p) => [p[0] + 3, p[1] + 4, p[2]]),
      ),
    ).toBeCloseTo(5, 14);
  });

  it('report: null error without truth, Σw² for weights', () => {
    const output = filterPoints(signal, threePointWeights(1), 'mirror');
    const report = smootherReport({ input: signal, output, weights: threePointWeights(1) });
    expect(report.rmsError).toBeNull();
    expect(report.noiseGain).toBeCloseTo(0.375, 15);
    expect(report.frequencyResponse.gains.length).toBe(129);
  });
});
