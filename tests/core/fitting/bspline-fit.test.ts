import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { basisRow } from '../../../src/core/curves/bspline-basis';
import {
  designMatrix,
  fitBSpline,
  fitKnots,
  fitParameterAt,
  fittedCurve,
  fittedPosition,
  type BSplineFitSuccess,
  type FitSolver,
  type TimedSample,
} from '../../../src/core/fitting/bspline-fit';
import {
  LECTURE_FIT_DEFAULTS,
  LECTURE_FIT_SAMPLES,
} from '../../../src/core/fitting/lecture-example';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';

/** Samples of the B-spline with these control points at these times (mapped onto [0, 1]). */
function samplesOf(
  controlPoints: readonly Vec3[],
  order: number,
  times: readonly number[],
  clamped = true,
): TimedSample[] {
  const knots = fitKnots(order, controlPoints.length, clamped);
  const start = Math.min(...times);
  const end = Math.max(...times);
  return times.map((t) => {
    const row = basisRow(knots, order, (t - start) / (end - start));
    const p = [0, 0, 0];
    row.forEach((w, i) => {
      for (let c = 0; c < 3; c++) p[c]! += w * controlPoints[i]![c]!;
    });
    return { t, p: [p[0]!, p[1]!, p[2]!] };
  });
}

const controlPointsOf = (n: number): Vec3[] =>
  Array.from({ length: n }, (_, i) => [Math.sin(i), Math.cos(2 * i), 0.3 * i]);

const expectSuccess = (fit: ReturnType<typeof fitBSpline>): BSplineFitSuccess => {
  if (!fit.ok) throw new Error(`fit failed: ${fit.reason}: ${fit.message}`);
  return fit;
};

const maxCoefficientError = (fit: BSplineFitSuccess, truth: readonly Vec3[]) =>
  Math.max(...fit.controlPoints.map((b, i) => maxAbsDifference(b, truth[i]!)));

/**
 * Samples that starve one control point: order 4, 12 clamped control points (9 knot spans of
 * width h), no sample inside the support (τ₅, τ₉) of N₅,₄ except one at τ₅ + d·h, where
 * N₅,₄ ≈ d³/6. κ(N) grows like d⁻³.
 */
function starvedSamples(d: number): { samples: TimedSample[]; truth: Vec3[] } {
  const h = 1 / 9;
  const [low, high] = [2 * h, 6 * h];
  const times = Array.from({ length: 91 }, (_, j) => j / 90).filter((t) => t <= low || t >= high);
  times.push(low + d * h);
  times.sort((a, b) => a - b);
  const truth = controlPointsOf(12);
  return { samples: samplesOf(truth, 4, times), truth };
}

describe('fitBSpline', () => {
  describe.each<[FitSolver, boolean]>([
    ['qr', true],
    ['qr', false],
    ['normal-equations', true],
    ['normal-equations', false],
  ])('with the %s solver (clamped: %s)', (solver, clamped) => {
    it('recovers a B-spline exactly from its own samples (to 1e-10)', () => {
      const truth = controlPointsOf(7);
      const times = Array.from({ length: 30 }, (_, j) => 2 + 3 * (j / 29) ** 1.5);
      const fit = expectSuccess(
        fitBSpline(samplesOf(truth, 4, times, clamped), {
          order: 4,
          controlPoints: 7,
          solver,
          clamped,
        }),
      );
      expect(maxCoefficientError(fit, truth)).toBeLessThan(1e-10);
      expect(fit.rmsResidual).toBeLessThan(1e-12);
      expect(fit.timeRange).toEqual([2, 5]);
      expect(fit.clamped).toBe(clamped);
    });
  });

  it('interpolates when n = m and the Schoenberg–Whitney condition holds', () => {
    const fit = expectSuccess(
      fitBSpline(LECTURE_FIT_SAMPLES, { order: 4, controlPoints: 7, solver: 'qr' }),
    );
    expect(fit.maxResidual).toBeLessThan(1e-12);
  });

  it('has residuals orthogonal to the columns of N (Nᵀr = 0, the optimality condition)', () => {
    const fit = expectSuccess(
      fitBSpline(LECTURE_FIT_SAMPLES, { ...LECTURE_FIT_DEFAULTS, solver: 'qr' }),
    );
    const matrix = designMatrix(fit.knots, fit.order, fit.parameters);
    for (let i = 0; i < LECTURE_FIT_DEFAULTS.controlPoints; i++) {
      for (let c = 0; c < 3; c++) {
        const projection = matrix.reduce((sum, row, j) => sum + row[i]! * fit.residuals[j]![c]!, 0);
        expect(Math.abs(projection)).toBeLessThan(1e-13);
      }
    }
    expect(fit.sumOfSquares).toBeGreaterThan(0.01);
  });

  it('property: perturbing the fitted control points never lowers the sum of squares', () => {
    const fit = expectSuccess(
      fitBSpline(LECTURE_FIT_SAMPLES, { ...LECTURE_FIT_DEFAULTS, solver: 'qr' }),
    );
    const matrix = designMatrix(fit.knots, fit.order, fit.parameters);
    const sumOfSquares = (points: readonly Vec3[]) =>
      LECTURE_FIT_SAMPLES.reduce((sum, sample, j) => {
        let d2 = 0;
        for (let c = 0; c < 3; c++) {
          const p = matrix[j]!.reduce((acc, w, i) => acc + w * points[i]![c]!, 0);
          d2 += (sample.p[c]! - p) ** 2;
        }
        return sum + d2;
      }, 0);
    const delta = fc.double({ min: -0.1, max: 0.1, noNaN: true });
    const perturbation = fc.array(fc.tuple(delta, delta, delta), { minLength: 5, maxLength: 5 });
    fc.assert(
      fc.property(perturbation, (offsets) => {
        const perturbed = fit.controlPoints.map((b, i): Vec3 => [
          b[0] + offsets[i]![0],
          b[1] + offsets[i]![1],
          b[2] + offsets[i]![2],
        ]);
        expect(sumOfSquares(perturbed)).toBeGreaterThanOrEqual(fit.sumOfSquares * (1 - 1e-12));
      }),
      { seed: 2016, numRuns: 200 },
    );
  });

  it('does not depend on the order the samples come in (residuals follow the input order)', () => {
    const order = [3, 0, 6, 2, 5, 1, 4];
    const shuffled = order.map((j) => LECTURE_FIT_SAMPLES[j]!);
    const sorted = expectSuccess(
      fitBSpline(LECTURE_FIT_SAMPLES, { ...LECTURE_FIT_DEFAULTS, solver: 'qr' }),
    );
    const mixed = expectSuccess(fitBSpline(shuffled, { ...LECTURE_FIT_DEFAULTS, solver: 'qr' }));
    sorted.controlPoints.forEach((b, i) =>
      expect(maxAbsDifference(b, mixed.controlPoints[i]!)).toBeLessThan(1e-13),
    );
    order.forEach((j, position) =>
      expect(mixed.residualLengths[position]!).toBeCloseTo(sorted.residualLengths[j]!, 13),
    );
  });

  it('agrees between the two solvers on well-conditioned data (the lecture example)', () => {
    const qr = expectSuccess(
      fitBSpline(LECTURE_FIT_SAMPLES, { ...LECTURE_FIT_DEFAULTS, solver: 'qr' }),
    );
    const normal = expectSuccess(
      fitBSpline(LECTURE_FIT_SAMPLES, { ...LECTURE_FIT_DEFAULTS, solver: 'normal-equations' }),
    );
    qr.controlPoints.forEach((b, i) =>
      expect(maxAbsDifference(b, normal.controlPoints[i]!)).toBeLessThan(1e-12),
    );
    expect(qr.conditionNumber).toBeLessThan(100);
  });

  it('evaluates the fitted curve like the curves module’s B-spline at the mapped parameter', () => {
    const fit = expectSuccess(
      fitBSpline(LECTURE_FIT_SAMPLES, { ...LECTURE_FIT_DEFAULTS, solver: 'qr' }),
    );
    const curve = fittedCurve(fit);
    for (const t of [0, 0.7, 2.6, 4.1, 6]) {
      expect(
        maxAbsDifference(fittedPosition(fit, t), curve.point(fitParameterAt(fit, t))),
      ).toBeLessThan(1e-14);
    }
    expect(maxAbsDifference(fittedPosition(fit, 0), fit.controlPoints[0]!)).toBeLessThan(1e-15);
  });

  describe('on ill-conditioned input (one control point starved of samples)', () => {
    it('QR keeps 1e-10 accuracy where the normal equations lose over 10× more (κ ≈ 2.8e6)', () => {
      const { samples, truth } = starvedSamples(0.02);
      const qr = expectSuccess(fitBSpline(samples, { order: 4, controlPoints: 12, solver: 'qr' }));
      const normal = expectSuccess(
        fitBSpline(samples, { order: 4, controlPoints: 12, solver: 'normal-equations' }),
      );
      expect(qr.conditionNumber).toBeGreaterThan(1e6);
      const qrError = maxCoefficientError(qr, truth);
      const normalError = maxCoefficientError(normal, truth);
      expect(qrError).toBeLessThan(1e-9);
      expect(normalError).toBeGreaterThan(10 * qrError);
    });

    it('QR recovers the control points to 1e-7 where NᵀN breaks down (κ ≈ 8e8)', () => {
      const { samples, truth } = starvedSamples(0.003);
      const qr = expectSuccess(fitBSpline(samples, { order: 4, controlPoints: 12, solver: 'qr' }));
      expect(maxCoefficientError(qr, truth)).toBeLessThan(1e-7);
      const normal = fitBSpline(samples, {
        order: 4,
        controlPoints: 12,
        solver: 'normal-equations',
      });
      expect(normal.ok).toBe(false);
      if (normal.ok) return;
      expect(normal.reason).toBe('numerically-singular');
      if (normal.reason !== 'numerically-singular') return;
      expect(normal.conditionNumber).toBeGreaterThan(1e8);
      expect(normal.message).toMatch(/QR/);
    });
  });

  it('refuses with numerically-singular when even QR has no digit left (κ ≈ 2e16)', () => {
    const { samples } = starvedSamples(1e-5);
    const fit = fitBSpline(samples, { order: 4, controlPoints: 12, solver: 'qr' });
    expect(fit.ok).toBe(false);
    if (fit.ok || fit.reason !== 'numerically-singular') throw new Error('expected singular');
    expect(fit.conditionNumber).toBeGreaterThan(1e13);
  });

  describe('duplicate times', () => {
    it('averages samples that share a time and lists them', () => {
      // A straight line sampled twice at t = 1, once above and once below it.
      const samples: TimedSample[] = [
        { t: 0, p: [0, 0, 0] },
        { t: 1, p: [1, 1, 0] },
        { t: 1, p: [1, -1, 0] },
        { t: 2, p: [2, 0, 0] },
      ];
      const fit = expectSuccess(fitBSpline(samples, { order: 2, controlPoints: 3, solver: 'qr' }));
      expect(fit.duplicateTimes).toEqual([[1, 2]]);
      expect(maxAbsDifference(fittedPosition(fit, 1), [1, 0, 0])).toBeLessThan(1e-14);
      expect(fit.residualLengths[1]).toBeCloseTo(1, 14);
      expect(fit.residualLengths[2]).toBeCloseTo(1, 14);
    });

    it('counts a repeated time once for the rank', () => {
      const samples: TimedSample[] = [
        { t: 0, p: [0, 0, 0] },
        { t: 0, p: [0, 0, 1] },
        { t: 1, p: [1, 0, 0] },
        { t: 1, p: [1, 0, 1] },
      ];
      const fit = fitBSpline(samples, { order: 2, controlPoints: 3, solver: 'qr' });
      expect(fit).toMatchObject({
        ok: false,
        reason: 'too-few-distinct-times',
        required: 3,
        distinct: 2,
      });
    });

    it('fails clearly when every sample has the same time', () => {
      const samples: TimedSample[] = [0, 1, 2].map((x) => ({ t: 5, p: [x, 0, 0] }));
      const fit = fitBSpline(samples, { order: 2, controlPoints: 2, solver: 'qr' });
      expect(fit).toMatchObject({ ok: false, reason: 'too-few-distinct-times', distinct: 1 });
    });
  });

  it('fails with too-few-samples when m < n', () => {
    const fit = fitBSpline(LECTURE_FIT_SAMPLES.slice(0, 3), {
      order: 3,
      controlPoints: 4,
      solver: 'normal-equations',
    });
    expect(fit).toMatchObject({ ok: false, reason: 'too-few-samples', required: 4, given: 3 });
  });

  it('fails with invalid-order for k > n, k < 2 and non-integers', () => {
    for (const [order, controlPoints] of [
      [6, 5],
      [1, 5],
      [2.5, 5],
      [3, 4.5],
    ] as const) {
      const fit = fitBSpline(LECTURE_FIT_SAMPLES, { order, controlPoints, solver: 'qr' });
      expect(fit).toMatchObject({ ok: false, reason: 'invalid-order' });
    }
  });

  it('names the control point and time span that lack samples (Schoenberg–Whitney)', () => {
    // 10 samples, all in the first 40% of [0, 10] except the last: the control points acting
    // only on the empty stretch cannot be determined.
    const times = [0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 10];
    const samples = times.map((t): TimedSample => ({ t, p: [t, 0, 0] }));
    const fit = fitBSpline(samples, { order: 3, controlPoints: 8, solver: 'qr' });
    expect(fit.ok).toBe(false);
    if (fit.ok || fit.reason !== 'schoenberg-whitney')
      throw new Error('expected Schoenberg–Whitney');
    // Clamped knots for k = 3, n = 8: 0,0,0, 1/6 … 5/6, 1,1,1. N₀ … N₄ find samples in [0, 0.4];
    // N₅ lives on (τ₅, τ₈) = (1/2, 1), i.e. t ∈ (5, 10), whose only sample t = 10 sits at the end
    // where N₅ = 0 (there only N₇ is non-zero).
    expect(fit.controlPoint).toBe(5);
    expect(fit.span[0]).toBeCloseTo(5, 12);
    expect(fit.span[1]).toBeCloseTo(10, 12);
    expect(fit.samplesInSpan).toBe(1);
    expect(fit.message).toMatch(/control point 5/);
  });

  it('rejects NaN and Infinity in the samples with a RangeError naming the sample', () => {
    const bad: TimedSample[] = [...LECTURE_FIT_SAMPLES, { t: NaN, p: [0, 0, 0] }];
    expect(() => fitBSpline(bad, { ...LECTURE_FIT_DEFAULTS, solver: 'qr' })).toThrow(
      /samples\[7\]\.t/,
    );
    const worse: TimedSample[] = [...LECTURE_FIT_SAMPLES, { t: 7, p: [0, Infinity, 0] }];
    expect(() => fitBSpline(worse, { ...LECTURE_FIT_DEFAULTS, solver: 'qr' })).toThrow(RangeError);
  });

  it('shows the lecture’s trade-off: higher order at n = m wiggles more between the samples', () => {
    const wiggle = (order: number) => {
      const fit = expectSuccess(
        fitBSpline(LECTURE_FIT_SAMPLES, { order, controlPoints: 7, solver: 'qr' }),
      );
      // Length of the control polygon relative to the polyline through the samples.
      let polygon = 0;
      for (let i = 1; i < fit.controlPoints.length; i++) {
        const a = fit.controlPoints[i - 1]!;
        const b = fit.controlPoints[i]!;
        polygon += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      }
      return polygon;
    };
    expect(wiggle(7)).toBeGreaterThan(wiggle(2));
  });
});

describe('fitBSpline progress', () => {
  it('reports one rising fraction per QR column, ending at exactly 1, and the same fit', () => {
    const samples = Array.from({ length: 60 }, (_, j) => ({
      t: j,
      p: [Math.cos(j / 9), Math.sin(j / 7), j / 60] as const,
    }));
    const options = { order: 4, controlPoints: 12, solver: 'qr' } as const;
    const fractions: number[] = [];
    const fit = fitBSpline(samples, { ...options, onProgress: (f) => fractions.push(f) });
    expect(fractions).toHaveLength(12);
    // Column j of 12 done: 1 − ((12 − j)/12)², the share of the (n − j)² cost.
    expect(fractions[0]).toBeCloseTo(1 - (11 / 12) ** 2, 15);
    expect(fractions.at(-1)).toBe(1);
    for (let i = 1; i < fractions.length; i++) {
      expect(fractions[i]!).toBeGreaterThan(fractions[i - 1]!);
    }
    expect(fit).toEqual(fitBSpline(samples, options));
  });
});
