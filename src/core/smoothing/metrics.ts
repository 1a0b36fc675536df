/**
 * What a reader compares smoothers by (the readouts of the Capture panel):
 * - RMS error against the truth √(Σ|P′ᵢ − Tᵢ|²/N), when the data were generated;
 * - residual RMS against the input √(Σ|P′ᵢ − Pᵢ|²/N) (how much the smoother moved the samples);
 * - lag in samples: the shift τ minimizing the mean of |P′ᵢ − Rᵢ₋τ|² over the overlap, R the
 *   truth when known, else the input; integer search over |τ| ≤ maxLag, refined by the parabola
 *   through the three errors around the best integer (sub-sample, exact for a quadratic error
 *   curve). Symmetric FIR filters give 0; a causal filter a positive lag (it is late);
 * - noise gain Σwₖ²: the variance of white noise after the filter divided by before;
 * - frequency response |H(ω)| = |Σₖ wₖ e^(−iωk)| at ω = 2πf, f ∈ [0, ½] cycles per sample (closed
 *   form for FIR weights; a symmetric kernel gives the real Σ wₖ cos ωk). Filters that are no
 *   convolution (B-spline approximation) are probed by sinusoids (`measuredFrequencyResponse`).
 */
import type { Vec3 } from '../vector';
import { requireCount } from './samples';

export interface FrequencyResponse {
  /** Frequencies f in cycles per sample, 0 … ½ (multiply by the sample rate for Hz). */
  readonly frequencies: readonly number[];
  /** |H| at each frequency (1 = passed unchanged, 0 = removed). */
  readonly gains: readonly number[];
}

export interface SmootherReport {
  /** RMS distance to the truth; null when the truth is not known. */
  readonly rmsError: number | null;
  readonly residualRms: number;
  readonly lagSamples: number;
  /** Σw² for FIR smoothers, null otherwise. */
  readonly noiseGain: number | null;
  readonly frequencyResponse: FrequencyResponse;
}

export function rmsDistance(a: readonly Vec3[], b: readonly Vec3[]): number {
  const n = Math.min(a.length, b.length);
  if (n === 0) return 0;
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const p = a[i]!;
    const q = b[i]!;
    const dx = p[0] - q[0];
    const dy = p[1] - q[1];
    const dz = p[2] - q[2];
    sum += dx * dx + dy * dy + dz * dz;
  }
  return Math.sqrt(sum / n);
}

export const noiseGain = (weights: readonly number[]): number =>
  weights.reduce((sum, w) => sum + w * w, 0);

/** Evenly spaced frequencies 0 … ½ cycles per sample (count ≥ 2). */
export function responseFrequencies(count = 129): number[] {
  requireCount(count, 'count', 2);
  return Array.from({ length: count }, (_, i) => (0.5 * i) / (count - 1));
}

/** |Σₖ wₖ e^(−iωk)|, k = −m … m (weights centred), ω = 2πf. */
export function firFrequencyResponse(
  weights: readonly number[],
  frequencies: readonly number[] = responseFrequencies(),
): FrequencyResponse {
  const m = (weights.length - 1) / 2;
  const gains = frequencies.map((f) => {
    const omega = 2 * Math.PI * f;
    let re = 0;
    let im = 0;
    weights.forEach((w, j) => {
      const k = j - m;
      re += w * Math.cos(omega * k);
      im -= w * Math.sin(omega * k);
    });
    return Math.hypot(re, im);
  });
  return { frequencies, gains };
}

/** The exponential moving average x̂ᵢ = αxᵢ + (1 − α)x̂ᵢ₋₁: |α/(1 − (1 − α)e^(−iω))|. */
export function exponentialFrequencyResponse(
  alpha: number,
  frequencies: readonly number[] = responseFrequencies(),
): FrequencyResponse {
  const gains = frequencies.map((f) => {
    const omega = 2 * Math.PI * f;
    const re = 1 - (1 - alpha) * Math.cos(omega);
    const im = (1 - alpha) * Math.sin(omega);
    return alpha / Math.hypot(re, im);
  });
  return { frequencies, gains };
}

/**
 * The response of any linear smoother measured with sinusoids: x = cos(2πf i) on `count`
 * samples through `smooth` (x channel), then the amplitude of the output's least-squares fit by
 * a cos + b sin at f over the middle half (away from end effects): gain √(a² + b²). Exact for a
 * shift-invariant filter up to the leakage of the finite window (< 1e-3 at count 512 for
 * f ≥ 4/count; f = 0 uses the mean).
 */
export function measuredFrequencyResponse(
  smooth: (points: readonly Vec3[]) => readonly Vec3[],
  count = 512,
  frequencies: readonly number[] = responseFrequencies(33),
): FrequencyResponse {
  const from = Math.floor(count / 4);
  const to = Math.ceil((3 * count) / 4);
  const gains = frequencies.map((f) => {
    const omega = 2 * Math.PI * f;
    const input: Vec3[] = Array.from({ length: count }, (_, i) => [Math.cos(omega * i), 0, 0]);
    const output = smooth(input);
    if (f === 0) {
      let sum = 0;
      for (let i = from; i < to; i++) sum += output[i]![0];
      return Math.abs(sum / (to - from));
    }
    // 2 × 2 normal equations of a cos + b sin.
    let cc = 0;
    let ss = 0;
    let cs = 0;
    let yc = 0;
    let ys = 0;
    for (let i = from; i < to; i++) {
      const c = Math.cos(omega * i);
      const s = Math.sin(omega * i);
      const y = output[i]![0];
      cc += c * c;
      ss += s * s;
      cs += c * s;
      yc += y * c;
      ys += y * s;
    }
    // At f = ½ the sine vanishes on the samples: only the cosine is fitted.
    if (ss < 1e-9 * cc) return Math.abs(yc / cc);
    const det = cc * ss - cs * cs;
    const a = (yc * ss - ys * cs) / det;
    const b = (ys * cc - yc * cs) / det;
    return Math.hypot(a, b);
  });
  return { frequencies, gains };
}

/** Mean squared distance between output[i] and reference[i − shift] over their overlap. */
function shiftedError(output: readonly Vec3[], reference: readonly Vec3[], shift: number): number {
  const n = Math.min(output.length, reference.length);
  let sum = 0;
  let count = 0;
  for (let i = Math.max(0, shift); i < Math.min(n, n + shift); i++) {
    const p = output[i]!;
    const q = reference[i - shift]!;
    sum += (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 + (p[2] - q[2]) ** 2;
    count++;
  }
  return count > 0 ? sum / count : Infinity;
}

/** Lag in samples (see the file comment); 0 for fewer than 3 samples. */
export function lagInSamples(
  output: readonly Vec3[],
  reference: readonly Vec3[],
  maxLag = 20,
): number {
  const n = Math.min(output.length, reference.length);
  const limit = Math.min(maxLag, Math.floor(n / 3));
  if (limit < 1) return 0;
  const errors: number[] = [];
  for (let shift = -limit; shift <= limit; shift++)
    errors.push(shiftedError(output, reference, shift));
  let best = 0;
  errors.forEach((e, i) => {
    if (e < errors[best]!) best = i;
  });
  if (best === 0 || best === errors.length - 1) return best - limit;
  const a = errors[best - 1]!;
  const b = errors[best]!;
  const c = errors[best + 1]!;
  const curvature = a - 2 * b + c;
  const offset = curvature > 0 ? (0.5 * (a - c)) / curvature : 0;
  return best - limit + offset;
}

export interface ReportInput {
  readonly input: readonly Vec3[];
  readonly output: readonly Vec3[];
  readonly truth?: readonly Vec3[] | null;
  readonly weights?: readonly number[] | null;
  /** The response, when it is not the FIR closed form of `weights`. */
  readonly response?: FrequencyResponse;
  readonly maxLag?: number;
}

export function smootherReport(report: ReportInput): SmootherReport {
  const truth = report.truth ?? null;
  const weights = report.weights ?? null;
  const frequencyResponse =
    report.response ?? (weights ? firFrequencyResponse(weights) : { frequencies: [], gains: [] });
  return {
    rmsError: truth ? rmsDistance(report.output, truth) : null,
    residualRms: rmsDistance(report.output, report.input),
    lagSamples: lagInSamples(report.output, truth ?? report.input, report.maxLag),
    noiseGain: weights ? noiseGain(weights) : null,
    frequencyResponse,
  };
}
