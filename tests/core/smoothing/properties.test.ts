import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  applySmoother,
  applySmootherToChannels,
  channelsOf,
  generateCapture,
  pointsOf,
  rmsDistance,
  runSmoother,
  type SmootherSpec,
} from '../../../src/core/smoothing';
import type { Vec3 } from '../../../src/core/vector';

const SPECS: readonly SmootherSpec[] = [
  { method: 'three-point', passes: 2 },
  { method: 'five-point-cubic' },
  { method: 'five-point-cubic', ends: 'lecture-averaged' },
  { method: 'savitzky-golay', window: 7, order: 3 },
  { method: 'savitzky-golay', window: 9, order: 2, mode: 'mirror' },
  { method: 'convolution', kernel: { shape: 'gaussian', sigma: 2 } },
  {
    method: 'convolution',
    kernel: { shape: 'box', halfWidth: 3, sampling: 'discrete' },
    ends: 'mirror',
  },
  { method: 'convolution', kernel: { shape: 'tent', halfWidth: 4 }, ends: 'lecture' },
  { method: 'bspline', controlPoints: 4 },
  { method: 'one-euro', minCutoff: 1, beta: 0.1 },
];

const coordinate = fc.double({ min: -1e3, max: 1e3, noNaN: true, noDefaultInfinity: true });
const point = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;
const finite = (points: readonly Vec3[]) => points.every((p) => p.every(Number.isFinite));
const capture = (points: readonly Vec3[]) => ({ times: points.map((_, i) => i / 60), points });

describe.each(SPECS.map((spec) => [JSON.stringify(spec), spec] as const))('%s', (_, spec) => {
  it('gives finite output of the same length on random input', () => {
    fc.assert(
      fc.property(fc.array(point, { minLength: 0, maxLength: 40 }), (points) => {
        const outcome = runSmoother(spec, capture(points));
        if (!outcome.ok) return; // B-spline: too few samples, typed
        expect(outcome.smoothing.points.length).toBe(points.length);
        expect(finite(outcome.smoothing.points)).toBe(true);
        expect(Number.isFinite(outcome.report.residualRms)).toBe(true);
      }),
      { numRuns: 25 },
    );
  });

  it('keeps a constant input constant', () => {
    fc.assert(
      fc.property(point, fc.integer({ min: 1, max: 30 }), (p, n) => {
        const outcome = runSmoother(spec, capture(new Array<Vec3>(n).fill(p)));
        if (!outcome.ok) return;
        outcome.smoothing.points.forEach((q) =>
          q.forEach((v, axis) =>
            expect(Math.abs(v - p[axis]!)).toBeLessThan(1e-9 * (1 + Math.abs(p[axis]!))),
          ),
        );
      }),
      { numRuns: 15 },
    );
  });

  it('the channel form gives the same samples as the Vec3 form', () => {
    fc.assert(
      fc.property(fc.array(point, { minLength: 0, maxLength: 30 }), (points) => {
        const times = points.map((_, i) => i / 60);
        const tuples = applySmoother(spec, { times, points });
        const channels = applySmootherToChannels(spec, times, channelsOf(points));
        if (typeof tuples === 'string' || typeof channels === 'string') {
          expect(typeof channels).toBe(typeof tuples);
          return;
        }
        pointsOf(channels.channels).forEach((p, i) =>
          p.forEach((v, axis) => expect(v).toBeCloseTo(tuples.points[i]![axis]!, 9)),
        );
      }),
      { numRuns: 15 },
    );
  });

  it('gives finite output for two samples', () => {
    const outcome = runSmoother(
      spec,
      capture([
        [0, 0, 0],
        [1, 2, 3],
      ]),
    );
    if (outcome.ok) expect(finite(outcome.smoothing.points)).toBe(true);
    else expect(outcome.message).toMatch(/samples/);
  });

  it('raises a RangeError naming the sample for NaN', () => {
    expect(() =>
      runSmoother(
        spec,
        capture([
          [0, 0, 0],
          [Number.NaN, 0, 0],
          [1, 1, 1],
        ]),
      ),
    ).toThrow(/points\[1\]/);
  });
});

describe('runSmoother on the lecture-style noisy capture', () => {
  const generated = generateCapture({
    path: (t) => [Math.cos(t), Math.sin(2 * t), 0.3 * t],
    rate: 60,
    duration: 10,
    noiseSigma: 0.03,
    seed: 1,
  });
  const input = { times: generated.times, points: generated.points, truth: generated.truth };
  const raw = rmsDistance(generated.points, generated.truth);

  it.each(SPECS.map((spec) => [JSON.stringify(spec), spec] as const))(
    '%s lowers the RMS error against the truth',
    (_, spec) => {
      const outcome = runSmoother(spec, input);
      if (!outcome.ok) throw new Error(outcome.message);
      // 4 control points cannot follow 10 s of motion; One Euro at 1 Hz trails this motion by
      // several samples, so its error is mostly lag (next test).
      if (spec.method === 'bspline' || spec.method === 'one-euro') return;
      expect(outcome.report.rmsError).toBeLessThan(raw);
    },
  );

  it('reports lag ≈ 0 for a symmetric kernel and > 0 for One Euro', () => {
    const gaussian = runSmoother(
      { method: 'convolution', kernel: { shape: 'gaussian', sigma: 2 } },
      input,
    );
    const euro = runSmoother({ method: 'one-euro', minCutoff: 1, beta: 0 }, input);
    if (!gaussian.ok || !euro.ok) throw new Error('failed');
    expect(Math.abs(gaussian.report.lagSamples)).toBeLessThan(0.2);
    expect(euro.report.lagSamples).toBeGreaterThan(3);
    expect(euro.report.noiseGain).toBeNull();
    expect(euro.report.frequencyResponse.gains[0]).toBeCloseTo(1, 12);
  });

  it('B-spline approximation with enough control points follows the path (RMS below noise)', () => {
    const outcome = runSmoother({ method: 'bspline', controlPoints: 40 }, input);
    if (!outcome.ok) throw new Error(outcome.message);
    expect(outcome.report.rmsError).toBeLessThan(0.5 * raw);
    expect(outcome.report.frequencyResponse.gains[0]).toBeCloseTo(1, 6);
  });
});
