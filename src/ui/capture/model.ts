/**
 * The Capture panel's view model (plain TypeScript, tested in Node): what the panel shows for a
 * scene — the source, each smoother's name, parameters and readouts (RMS vs truth, residual RMS,
 * lag, noise gain Σw²), the frequency-response series, and the link-size message. The DOM part
 * (panel.ts) only draws this and sends edits.
 */
import type { SmootherSpec } from '../../core/smoothing/smoother';
import { captureData, DEFAULT_CAPTURE, smootherResults } from '../../sim/capture/edits';
import { captureFitsInLink } from '../../sim/capture/csv-import';
import type { CaptureSpec, Scene } from '../../sim/scene';
import { formatValue } from '../plot/ticks';

export const METHOD_NAMES: Readonly<Record<SmootherSpec['method'], string>> = {
  'three-point': '3-point average',
  'five-point-cubic': '5-point cubic',
  'savitzky-golay': 'Savitzky–Golay',
  convolution: 'convolution kernel',
  bspline: 'B-spline approximation',
  'one-euro': 'One Euro filter',
};

/** A short name with the parameters that tell two of a kind apart ("Gaussian σ = 2"). */
export function smootherLabel(spec: SmootherSpec): string {
  switch (spec.method) {
    case 'three-point':
      return `3-point average ×${spec.passes ?? 1}`;
    case 'five-point-cubic':
      return '5-point cubic';
    case 'savitzky-golay':
      return `Savitzky–Golay ${spec.window}/${spec.order}`;
    case 'convolution': {
      const k = spec.kernel;
      return k.shape === 'gaussian' ? `Gaussian σ = ${k.sigma}` : `${k.shape} s = ${k.halfWidth}`;
    }
    case 'bspline':
      return `B-spline n = ${spec.controlPoints}`;
    case 'one-euro':
      return `One Euro ${spec.minCutoff} Hz, β = ${spec.beta}`;
  }
}

/** One editable number of a smoother: its key, label, value and limits. */
export interface ParameterField {
  readonly key: string;
  readonly label: string;
  readonly value: number;
  readonly min: number;
  readonly max: number;
  readonly integer: boolean;
}

export function parameterFields(spec: SmootherSpec): ParameterField[] {
  const field = (
    key: string,
    label: string,
    value: number,
    min: number,
    max: number,
    integer = false,
  ) => ({ key, label, value, min, max, integer });
  switch (spec.method) {
    case 'three-point':
      return [field('passes', 'passes', spec.passes ?? 1, 1, 50, true)];
    case 'five-point-cubic':
      return [];
    case 'savitzky-golay':
      return [
        field('window', 'window', spec.window, 3, 101, true),
        field('order', 'order', spec.order, 0, 10, true),
      ];
    case 'convolution':
      return spec.kernel.shape === 'gaussian'
        ? [field('sigma', 'σ (samples)', spec.kernel.sigma, 0.1, 20)]
        : [field('halfWidth', 's (samples)', spec.kernel.halfWidth, 0.5, 50)];
    case 'bspline':
      return [field('controlPoints', 'control points', spec.controlPoints, 4, 200, true)];
    case 'one-euro':
      return [
        field('minCutoff', 'min cutoff (Hz)', spec.minCutoff, 0.01, 1000),
        field('beta', 'β', spec.beta, 0, 1000),
      ];
  }
}

/** The spec with one parameter changed (Savitzky–Golay's window kept odd and above the order). */
export function withParameter(spec: SmootherSpec, key: string, value: number): SmootherSpec {
  switch (spec.method) {
    case 'convolution':
      return spec.kernel.shape === 'gaussian'
        ? { ...spec, kernel: { ...spec.kernel, sigma: value } }
        : { ...spec, kernel: { ...spec.kernel, halfWidth: value } };
    case 'savitzky-golay': {
      const next = { ...spec, [key]: value };
      const window = next.window % 2 === 1 ? next.window : next.window + 1;
      return { ...next, window, order: Math.min(next.order, window - 1) };
    }
    default:
      return { ...spec, [key]: value } as SmootherSpec;
  }
}

export interface SmootherRow {
  readonly id: string;
  readonly color: string;
  readonly label: string;
  readonly spec: SmootherSpec;
  /** Readout cells (RMS vs truth, residual RMS, lag, noise gain), '—' where not defined. */
  readonly cells: readonly string[];
  readonly message: string | null;
  /** The frequency response as plot points (f in cycles per sample, |H|). */
  readonly response: readonly (readonly [number, number])[];
}

export interface CaptureView {
  readonly capture: CaptureSpec;
  readonly sourceKind: 'generator' | 'samples';
  readonly summary: string;
  readonly samples: number;
  readonly rows: readonly SmootherRow[];
  /** Said when the samples are more than a link carries (the panel offers a file instead). */
  readonly linkMessage: string | null;
}

export const READOUT_HEADERS = [
  'smoother',
  'RMS vs truth',
  'residual RMS',
  'lag (samples)',
  'noise gain Σw²',
];

const show = (value: number | null): string => (value === null ? '—' : formatValue(value));

export function captureView(scene: Scene): CaptureView {
  const capture = scene.capture ?? DEFAULT_CAPTURE;
  const data = captureData(capture);
  const source = capture.source;
  const samples = data.times.length;
  const summary =
    source.kind === 'generator'
      ? `Generated: ${source.generator.path.kind}, ${samples} samples at ${source.generator.rate} Hz, σ = ${source.generator.noiseSigma}, seed ${source.generator.seed}`
      : `${source.name === 'recorded' ? 'Recorded with the pointer' : `Imported ${source.name}`}: ${samples} samples (no truth: RMS is against the input only)`;
  const rows = smootherResults(capture).map(({ smoother, outcome }): SmootherRow => {
    const base = {
      id: smoother.id,
      color: smoother.color,
      label: smootherLabel(smoother.smoother),
      spec: smoother.smoother,
    };
    if (!outcome.ok)
      return { ...base, cells: ['—', '—', '—', '—'], message: outcome.message, response: [] };
    const r = outcome.report;
    return {
      ...base,
      cells: [show(r.rmsError), show(r.residualRms), show(r.lagSamples), show(r.noiseGain)],
      message: null,
      response: r.frequencyResponse.frequencies.map(
        (f, i) => [f, r.frequencyResponse.gains[i]!] as const,
      ),
    };
  });
  return {
    capture,
    sourceKind: source.kind,
    summary,
    samples,
    rows,
    linkMessage: source.kind === 'samples' ? captureFitsInLink(samples).message : null,
  };
}
