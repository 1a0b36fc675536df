/**
 * Savitzky–Golay smoothing (Savitzky & Golay, Anal. Chem. 36 (1964) 1627): the least-squares
 * polynomial of degree p through the 2m + 1 samples of a window, read at the window's centre.
 * Because the fit is linear in the data, it is one FIR filter: with the Vandermonde matrix
 * Aₖⱼ = (k/m)ʲ (k = −m … m, j = 0 … p; scaled by 1/m for conditioning) the fitted coefficients
 * are c = A⁺P, A⁺ = (AᵀA)⁻¹Aᵀ (here by Householder QR, core/fitting), and the value at offset e
 * is Σⱼ (e/m)ʲ cⱼ, so the weights are w(e) = Σⱼ (e/m)ʲ A⁺ⱼ,·. At e = 0 they are row 0 of A⁺.
 * Polynomials of degree ≤ p are reproduced exactly; odd p gives the weights of p − 1 at the centre
 * (the odd basis terms vanish there), e.g. 5/2 = 5/3 = (−3, 12, 17, 12, −3)/35 — the least-noise
 * member of the cubic-exact 5-tap family that also holds the lecture's 5-point cubic
 * (five-point-cubic.ts).
 *
 * End modes as in SciPy's `scipy.signal.savgol_filter(x, window_length, polyorder, mode, cval)`:
 * - 'interp' (SciPy's default): the first and last m outputs are the degree-p fit to the first
 *   (last) whole window, read at those samples' offsets (needs window ≤ N);
 * - 'mirror', 'nearest', 'constant' (with `constant`, SciPy's cval), 'wrap': the data extended
 *   by that rule (fir.ts) and filtered with the centre weights.
 *
 * Domain: window = 2m + 1 odd ≥ 1, 0 ≤ p < window (else RangeError, as SciPy's ValueError).
 * Fallback: 'interp' with fewer samples N than the window (SciPy refuses) fits the degree
 * min(p, N − 1) polynomial to all N samples and reads it at each, reported in `fallback`.
 * Accuracy: QR is backward stable; the scaled Vandermonde keeps κ(A) below 10³ for p ≤ 6, so
 * weights are good to ~1e-13. Cost O(m p²) to build, N(2m + 1) per channel to apply.
 */
import { householderLeastSquares } from '../fitting/householder-qr';
import type { Vec3 } from '../vector';
import { filterChannelInto, type ExtensionMode } from './fir';
import { viaChannels, type ChannelSmoothing, type Smoothing } from './linear-smoothing';
import {
  createChannels,
  requireCount,
  requireOutputChannels,
  requireFiniteChannels,
  requireFiniteSamples,
  type Channels,
} from './samples';
import { requireFiniteVec3 } from '../errors';

export type SavitzkyGolayMode = 'interp' | ExtensionMode;

export const SAVITZKY_GOLAY_MODES: readonly SavitzkyGolayMode[] = [
  'interp',
  'mirror',
  'nearest',
  'constant',
  'wrap',
];

export interface SavitzkyGolayOptions {
  /** Odd window length 2m + 1. */
  readonly window: number;
  /** Polynomial degree p, 0 ≤ p < the window length */
  readonly order: number;
  /** Default 'interp', like SciPy. */
  readonly mode?: SavitzkyGolayMode;
  /** The value outside the data for 'constant' (SciPy's cval), per coordinate; default 0. */
  readonly constant?: Vec3;
}

/**
 * Weights that read the least-squares polynomial of degree `order` through samples at the
 * integer offsets `nodes` at offset `at`: value = Σᵢ weightᵢ · P(nodesᵢ). The nodes are scaled by
 * their largest magnitude for conditioning.
 */
export function leastSquaresReadWeights(
  nodes: readonly number[],
  order: number,
  at: number,
): number[] {
  return leastSquaresReader(nodes, order)(at);
}

/**
 * @internal The pseudoinverse of the scaled Vandermonde matrix of `nodes`, computed once, and a
 * function reading its polynomial at any offset: the same weights as `leastSquaresReadWeights`
 * (bit for bit), one QR for every offset of a window instead of one per offset.
 */
export function leastSquaresReader(
  nodes: readonly number[],
  order: number,
): (at: number) => number[] {
  const scale = Math.max(1, ...nodes.map(Math.abs));
  const design = nodes.map((k) => Array.from({ length: order + 1 }, (_, j) => (k / scale) ** j));
  const identity = nodes.map((_, i) => nodes.map((__, j) => (i === j ? 1 : 0)));
  const pseudoInverse = householderLeastSquares(design, identity).solution;
  return (at) => {
    const x = at / scale;
    const weights = new Array<number>(nodes.length).fill(0);
    for (let j = 0, power = 1; j <= order; j++, power *= x) {
      const row = pseudoInverse[j]!;
      for (let i = 0; i < nodes.length; i++) weights[i]! += power * row[i]!;
    }
    return weights;
  };
}

function checkWindow(window: number, order: number): number {
  requireCount(window, 'window', 1);
  if (window % 2 !== 1) throw new RangeError(`window must be odd, got ${window}`);
  requireCount(order, 'order', 0);
  if (order >= window) {
    throw new RangeError(`order must be less than window, got order ${order}, window ${window}`);
  }
  return (window - 1) / 2;
}

/** The centre weights w₋ₘ … wₘ of a window and order (SciPy's savgol_coeffs, use='dot'). */
export function savitzkyGolayWeights(window: number, order: number): number[] {
  const m = checkWindow(window, order);
  const nodes = Array.from({ length: window }, (_, i) => i - m);
  return leastSquaresReadWeights(nodes, order, 0);
}

export function savitzkyGolayChannels(
  channels: Channels,
  options: SavitzkyGolayOptions,
): ChannelSmoothing {
  return savitzkyGolayChannelsInto(createChannels(channels.x.length), channels, options);
}

/**
 * The channel form into `out` (three arrays of the input's length, none an input array). For
 * 'interp' the end fit is one pseudoinverse of the window (both ends use the same nodes
 * 0 … 2m), read at the 2m end offsets once per call, not per channel or sample.
 */
export function savitzkyGolayChannelsInto(
  out: Channels,
  channels: Channels,
  options: SavitzkyGolayOptions,
): ChannelSmoothing {
  requireFiniteChannels(channels);
  requireOutputChannels(out, channels);
  const { window, order } = options;
  const m = checkWindow(window, order);
  const mode = options.mode ?? 'interp';
  const constant = requireFiniteVec3(options.constant ?? [0, 0, 0], 'constant');
  const weights = savitzkyGolayWeights(window, order);
  const base = { method: `Savitzky–Golay ${window}/${order}`, weights, ends: mode };
  const n = channels.x.length;
  const w = Float64Array.from(weights);
  const axes = ['x', 'y', 'z'] as const;
  if (mode !== 'interp') {
    axes.forEach((axis, a) => filterChannelInto(out[axis], channels[axis], w, mode, constant[a]!));
    return { ...base, channels: out, fallback: null };
  }
  if (n < window) {
    const degree = Math.max(0, Math.min(order, n - 1));
    const nodes = Array.from({ length: n }, (_, i) => i);
    const reader = n === 0 ? null : leastSquaresReader(nodes, degree);
    const rows = reader === null ? [] : nodes.map((i) => reader(i));
    for (const axis of axes) applyRowsInto(out[axis], 0, channels[axis], rows, 0);
    return {
      ...base,
      channels: out,
      fallback:
        n === 0
          ? null
          : `${n} samples are fewer than the window ${window}: one degree-${degree} least-squares polynomial through all of them`,
    };
  }
  const reader = leastSquaresReader(
    Array.from({ length: window }, (_, i) => i),
    order,
  );
  const headRows = Array.from({ length: m }, (_, i) => reader(i));
  const tailRows = Array.from({ length: m }, (_, i) => reader(window - m + i));
  for (const axis of axes) {
    const c = channels[axis];
    const o = out[axis];
    filterChannelInto(o, c, w, 'constant');
    applyRowsInto(o, 0, c, headRows, 0);
    applyRowsInto(o, n - m, c, tailRows, n - window);
  }
  return { ...base, channels: out, fallback: null };
}

export function savitzkyGolay(points: readonly Vec3[], options: SavitzkyGolayOptions): Smoothing {
  requireFiniteSamples(points);
  return viaChannels(points, options, savitzkyGolayChannels);
}

/** out[at + r] = Σᵢ rows[r][i] · channel[start + i]. */
function applyRowsInto(
  out: Float64Array,
  at: number,
  channel: Float64Array,
  rows: readonly number[][],
  start: number,
): void {
  for (let r = 0; r < rows.length; r++) {
    const row = rows[r]!;
    let sum = 0;
    for (let i = 0; i < row.length; i++) sum += row[i]! * channel[start + i]!;
    out[at + r] = sum;
  }
}
