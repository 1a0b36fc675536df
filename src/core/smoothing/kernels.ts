/**
 * Convolution kernels g(u) on [−s, s] for the lecture's P(x) = ∫ f(x + u) g(u) du
 * ("Smoothing paths: convolution kernels"), each ∫g = 1, and their discrete weights, u in samples:
 * - box:      g = 1/(2s) on [−s, s];
 * - tent:     g = (s − |u|)/s² on [−s, s];
 * - Gaussian: g = e^(−u²/2σ²)/(σ√(2π)), truncated at s = truncation·σ (renormalized).
 *
 * Two ways to turn g into weights wₖ, k = −m … m:
 * - 'continuous': f is the step function holding each sample over its cell [k − ½, k + ½] (the
 *   sample spacing), so the integral is exactly Σ fₖ wₖ with wₖ = ∫_{k−½}^{k+½} g(u) du = G(k + ½) −
 *   G(k − ½) (G the kernel's cumulative integral, closed forms below; Gaussian via erf). Σw = 1
 *   exactly (up to rounding) and any real s is honoured, including s below a sample.
 * - 'discrete': wₖ = g(k)/Σⱼ g(j) for |k| ≤ s: the kernel sampled at the samples and
 *   renormalized (the usual "box filter of 2m + 1 taps", binomial-like tent, sampled Gaussian).
 * Both are symmetric with Σw = 1, so constants and straight lines are kept (lag 0).
 * Domain: s > 0 (box, tent), σ > 0 and truncation > 0 (Gaussian), in samples; else RangeError.
 */
import { erf } from './erf';
import { requirePositive } from './samples';

export type KernelShape = 'box' | 'tent' | 'gaussian';
export type KernelSampling = 'continuous' | 'discrete';

export type KernelSpec =
  | { readonly shape: 'box'; readonly halfWidth: number; readonly sampling?: KernelSampling }
  | { readonly shape: 'tent'; readonly halfWidth: number; readonly sampling?: KernelSampling }
  | {
      readonly shape: 'gaussian';
      readonly sigma: number;
      /** s = truncation·σ (default 3). */
      readonly truncation?: number;
      readonly sampling?: KernelSampling;
    };

/** The support half-width s in samples. */
export function kernelHalfWidth(spec: KernelSpec): number {
  return spec.shape === 'gaussian'
    ? requirePositive(spec.sigma, 'sigma') * requirePositive(spec.truncation ?? 3, 'truncation')
    : requirePositive(spec.halfWidth, 'halfWidth');
}

/** g(u) of the kernel (untruncated density for the Gaussian). */
export function kernelValue(spec: KernelSpec, u: number): number {
  const s = kernelHalfWidth(spec);
  const a = Math.abs(u);
  if (a > s) return 0;
  switch (spec.shape) {
    case 'box':
      return 1 / (2 * s);
    case 'tent':
      return (s - a) / (s * s);
    case 'gaussian':
      return (
        Math.exp((-u * u) / (2 * spec.sigma * spec.sigma)) / (spec.sigma * Math.sqrt(2 * Math.PI))
      );
  }
}

/** G(u) = ∫_{−s}^{u} g, clamped: 0 below −s, the kernel's whole mass above s. */
function cumulative(spec: KernelSpec, s: number, u: number): number {
  const v = Math.max(-s, Math.min(s, u));
  switch (spec.shape) {
    case 'box':
      return (v + s) / (2 * s);
    case 'tent':
      return v <= 0 ? ((s + v) * (s + v)) / (2 * s * s) : 1 - ((s - v) * (s - v)) / (2 * s * s);
    case 'gaussian': {
      const k = 1 / (spec.sigma * Math.SQRT2);
      return 0.5 * (erf(v * k) + erf(s * k));
    }
  }
}

/** The weights w₋ₘ … wₘ (m = ⌈s − ½⌉ continuous, ⌊s⌋ discrete, at least 0), Σw = 1. */
export function kernelWeights(spec: KernelSpec): number[] {
  const s = kernelHalfWidth(spec);
  const sampling = spec.sampling ?? 'continuous';
  if (sampling === 'discrete') {
    const m = Math.floor(s);
    const raw = Array.from({ length: 2 * m + 1 }, (_, i) => kernelValue(spec, i - m));
    const total = raw.reduce((a, b) => a + b, 0);
    // A tent with s < 1 has g = 0 beside the centre only: the centre alone (total > 0 always).
    return raw.map((w) => w / total);
  }
  const m = Math.max(0, Math.ceil(s - 0.5));
  const raw = Array.from(
    { length: 2 * m + 1 },
    (_, i) => cumulative(spec, s, i - m + 0.5) - cumulative(spec, s, i - m - 0.5),
  );
  const total = raw.reduce((a, b) => a + b, 0);
  return raw.map((w) => w / total);
}

export function kernelName(spec: KernelSpec): string {
  const sampling = spec.sampling ?? 'continuous';
  const what =
    spec.shape === 'gaussian'
      ? `Gaussian σ = ${spec.sigma}`
      : `${spec.shape} s = ${spec.halfWidth}`;
  return `${what} (${sampling})`;
}
