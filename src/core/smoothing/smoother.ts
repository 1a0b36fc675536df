/**
 * One entry point for the Capture panel: a smoother described as plain data (it travels in a
 * link), run on a capture, with the readouts of metrics.ts. Every method of this folder is here;
 * compare several by calling `runSmoother` once per spec on the same capture.
 *
 * The frequency response is the closed form |Σ wₖ e^(−iωk)| for the FIR smoothers, the
 * exponential average's at min cutoff for One Euro (its response at rest, β = 0: the filter is
 * not linear), and measured with sinusoids on 512 equally spaced samples for the B-spline
 * approximation (a linear but not shift-invariant operator: its control-point spacing relative to
 * the samples is kept, n/N of the capture).
 */
import type { Vec3 } from '../vector';
import { bsplineApproximation, bsplineApproximationChannelsInto } from './bspline-approximation';
import { convolve, convolveChannelsInto, type ConvolutionEnds } from './convolution';
import type { EndMode } from './fir';
import { fivePointCubic, fivePointCubicChannelsInto, type FivePointEnds } from './five-point-cubic';
import type { KernelSpec } from './kernels';
import type { ChannelSmoothing, Smoothing } from './linear-smoothing';
import {
  exponentialFrequencyResponse,
  measuredFrequencyResponse,
  responseFrequencies,
  smootherReport,
  type SmootherReport,
} from './metrics';
import {
  oneEuroAlpha,
  oneEuroFilter,
  oneEuroFilterChannelsInto,
  type OneEuroParameters,
} from './one-euro';
import { createChannels, type Channels } from './samples';
import { savitzkyGolay, savitzkyGolayChannelsInto, type SavitzkyGolayMode } from './savitzky-golay';
import { threePointAverage, threePointAverageChannelsInto } from './three-point-average';

export type SmootherSpec =
  | { readonly method: 'three-point'; readonly passes?: number; readonly ends?: EndMode }
  | { readonly method: 'five-point-cubic'; readonly ends?: FivePointEnds }
  | {
      readonly method: 'savitzky-golay';
      readonly window: number;
      readonly order: number;
      readonly mode?: SavitzkyGolayMode;
    }
  | { readonly method: 'convolution'; readonly kernel: KernelSpec; readonly ends?: ConvolutionEnds }
  | {
      readonly method: 'bspline';
      readonly controlPoints: number;
      readonly order?: number;
    }
  | ({ readonly method: 'one-euro' } & OneEuroParameters);

export type SmootherMethod = SmootherSpec['method'];

export interface Capture {
  /** Sample times in seconds, increasing (equally spaced for the FIR smoothers). */
  readonly times: readonly number[];
  readonly points: readonly Vec3[];
  /** The truth, for generated captures. */
  readonly truth?: readonly Vec3[] | null;
}

export type SmootherOutcome =
  | { readonly ok: true; readonly smoothing: Smoothing; readonly report: SmootherReport }
  | { readonly ok: false; readonly message: string };

/** The smoothed samples of a spec (without the readouts). */
export function applySmoother(spec: SmootherSpec, capture: Capture): Smoothing | string {
  const points = capture.points;
  switch (spec.method) {
    case 'three-point':
      return threePointAverage(points, spec);
    case 'five-point-cubic':
      return fivePointCubic(points, spec);
    case 'savitzky-golay':
      return savitzkyGolay(points, spec);
    case 'convolution':
      return convolve(points, spec);
    case 'bspline': {
      const fit = bsplineApproximation(points, { ...spec, times: capture.times });
      return fit.ok ? fit : fit.message;
    }
    case 'one-euro':
      return oneEuroFilter(capture.times, points, spec);
  }
}

/**
 * The same smoothing on channels (three Float64Arrays): no tuple per sample in or out, the form
 * for 10⁵-sample captures (bench/smoothing.ts measures both).
 */
export function applySmootherToChannels(
  spec: SmootherSpec,
  times: ArrayLike<number>,
  channels: Channels,
): ChannelSmoothing | string {
  return applySmootherToChannelsInto(createChannels(channels.x.length), spec, times, channels);
}

/**
 * The channel form into `out` (three arrays of the input's length, none of them an input array;
 * RangeError otherwise), which is the result's `channels`. For a panel that smooths the same
 * capture again on every change of a setting: the output arrays are kept, and a fresh 800 kB
 * array per coordinate and call (page faults on first touch) was a third to half of a 3-tap
 * filter's time at 10⁵ samples (bench/smoothing.ts).
 */
export function applySmootherToChannelsInto(
  out: Channels,
  spec: SmootherSpec,
  times: ArrayLike<number>,
  channels: Channels,
): ChannelSmoothing | string {
  switch (spec.method) {
    case 'three-point':
      return threePointAverageChannelsInto(out, channels, spec);
    case 'five-point-cubic':
      return fivePointCubicChannelsInto(out, channels, spec);
    case 'savitzky-golay':
      return savitzkyGolayChannelsInto(out, channels, spec);
    case 'convolution':
      return convolveChannelsInto(out, channels, spec);
    case 'bspline': {
      const fit = bsplineApproximationChannelsInto(out, channels, { ...spec, times });
      return fit.ok ? fit : fit.message;
    }
    case 'one-euro':
      return oneEuroFilterChannelsInto(out, times, channels, spec);
  }
}

/** Mean sample rate (Hz) of increasing times; 1 for fewer than two samples. */
export function meanSampleRate(times: readonly number[]): number {
  const n = times.length;
  return n >= 2 && times[n - 1]! > times[0]! ? (n - 1) / (times[n - 1]! - times[0]!) : 1;
}

export function runSmoother(spec: SmootherSpec, capture: Capture): SmootherOutcome {
  const smoothing = applySmoother(spec, capture);
  if (typeof smoothing === 'string') return { ok: false, message: smoothing };
  let response;
  if (spec.method === 'one-euro') {
    response = exponentialFrequencyResponse(
      oneEuroAlpha(spec.minCutoff, 1 / meanSampleRate(capture.times)),
      responseFrequencies(),
    );
  } else if (spec.method === 'bspline') {
    const probe = 512;
    const controlPoints = Math.max(
      spec.order ?? 4,
      Math.round((spec.controlPoints * probe) / Math.max(1, capture.points.length)),
    );
    response = measuredFrequencyResponse((p) => {
      const fit = bsplineApproximation(p, { ...spec, controlPoints });
      return fit.ok ? fit.points : p;
    }, probe);
  }
  return {
    ok: true,
    smoothing,
    report: smootherReport({
      input: capture.points,
      output: smoothing.points,
      truth: capture.truth ?? null,
      weights: smoothing.weights,
      ...(response ? { response } : {}),
    }),
  };
}
