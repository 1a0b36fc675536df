/**
 * Start-point and winding alignment of two closed shapes resampled to the same count n: of the
 * 2n correspondences aᵢ ↔ b₍ₒ₊ᵢ₎ (same winding) and aᵢ ↔ b₍ₒ₋ᵢ₎ (reversed), o = 0 … n − 1
 * (indices mod n), the one of least squared distance E = Σᵢ |aᵢ − b|² is chosen. This is what
 * a user expects of "morph this square into that star": no vertex sweeps across the shape, and a
 * shape drawn clockwise meets one drawn counter-clockwise without turning inside out.
 *
 * Algorithm: E(o) = Σ|aᵢ|² + Σ|bⱼ|² − 2 Σᵢ aᵢ·b₍ₒ±ᵢ₎, and the last sum over all o is a cyclic
 * cross-correlation, computed for both windings by FFT (points as complex numbers z = x + iy:
 * a·b = Re(a b̄)), zero-padded to a power of two ≥ 2n and folded back to length n. O(n log n)
 * instead of the direct O(n²); the costs agree with the direct sums to round-off (≈ 1e-12 of
 * Σ|a|² + Σ|b|², tested). With `centroids: 'subtract'` each shape is compared about its own
 * centroid, so shapes drawn in different places still align by form.
 *
 * The result is shown and overridable: `alignClosedShapes` returns the chosen offset and winding
 * with the cost of every candidate, and `applyAlignment` takes any { offset, reversed } a user
 * picks instead.
 *
 * Ties (a regular polygon against a circle): the first least cost in the order (same winding
 * before reversed, smaller offset first) within `ALIGNMENT_TIE_RELATIVE` of the scale is taken,
 * so the choice is deterministic.
 */
import { ALIGNMENT_TIE_RELATIVE } from '../tolerance';
import type { Point2 } from './shape';

export interface Alignment {
  /** Index of b that meets a₀. */
  readonly offset: number;
  /** true: b is walked backwards (b₍ₒ₋ᵢ₎ meets aᵢ). */
  readonly reversed: boolean;
}

export interface AlignmentResult extends Alignment {
  /** E of the chosen correspondence. */
  readonly cost: number;
  /** E(o) for the same winding, o = 0 … n − 1. */
  readonly costs: Float64Array;
  /** E(o) for the reversed winding. */
  readonly reversedCosts: Float64Array;
}

export interface AlignmentOptions {
  /** 'keep' (default): compare positions as drawn; 'subtract': about each shape's centroid. */
  readonly centroids?: 'keep' | 'subtract';
}

/** b re-indexed so that result[i] = b₍ₒ₊ᵢ₎ (or b₍ₒ₋ᵢ₎ when reversed). */
export function applyAlignment(b: readonly Point2[], alignment: Alignment): Point2[] {
  const n = b.length;
  if (n === 0) return [];
  const offset = ((Math.round(alignment.offset) % n) + n) % n;
  const out: Point2[] = [];
  for (let i = 0; i < n; i++) {
    const j = alignment.reversed ? (((offset - i) % n) + n) % n : (offset + i) % n;
    out.push(b[j] as Point2);
  }
  return out;
}

/** E of one correspondence, summed directly (the reference the FFT path is tested against). */
export function alignmentCost(
  a: readonly Point2[],
  b: readonly Point2[],
  alignment: Alignment,
): number {
  const aligned = applyAlignment(b, alignment);
  let sum = 0;
  for (let i = 0; i < a.length; i++) {
    const dx = (a[i] as Point2)[0] - (aligned[i] as Point2)[0];
    const dy = (a[i] as Point2)[1] - (aligned[i] as Point2)[1];
    sum += dx * dx + dy * dy;
  }
  return sum;
}

/**
 * The least-squares alignment of two closed point lists of equal length n ≥ 1 (RangeError for
 * unequal lengths or non-finite coordinates).
 */
export function alignClosedShapes(
  a: readonly Point2[],
  b: readonly Point2[],
  options: AlignmentOptions = {},
): AlignmentResult {
  const n = a.length;
  if (b.length !== n || n === 0) {
    throw new RangeError(`alignment needs two lists of equal length ≥ 1, got ${n} and ${b.length}`);
  }
  const ax = new Float64Array(n);
  const ay = new Float64Array(n);
  const bx = new Float64Array(n);
  const by = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const p = a[i] as Point2;
    const q = b[i] as Point2;
    if (!(
      Number.isFinite(p[0]) &&
      Number.isFinite(p[1]) &&
      Number.isFinite(q[0]) &&
      Number.isFinite(q[1])
    )) {
      throw new RangeError(`alignment: point ${i} is not finite`);
    }
    ax[i] = p[0];
    ay[i] = p[1];
    bx[i] = q[0];
    by[i] = q[1];
  }
  if (options.centroids === 'subtract') {
    subtractMean(ax);
    subtractMean(ay);
    subtractMean(bx);
    subtractMean(by);
  }
  let norms = 0;
  for (let i = 0; i < n; i++)
    norms += ax[i]! * ax[i]! + ay[i]! * ay[i]! + bx[i]! * bx[i]! + by[i]! * by[i]!;

  // Same winding: c(o) = Σᵢ aᵢ·b₍ᵢ₊ₒ₎. Reversed: r(o) = Σᵢ aᵢ·b₍ₒ₋ᵢ₎, a cyclic convolution.
  const same = correlate(ax, ay, bx, by, false);
  const reversed = correlate(ax, ay, bx, by, true);
  const costs = new Float64Array(n);
  const reversedCosts = new Float64Array(n);
  for (let o = 0; o < n; o++) {
    costs[o] = Math.max(norms - 2 * same[o]!, 0);
    reversedCosts[o] = Math.max(norms - 2 * reversed[o]!, 0);
  }
  const tie = ALIGNMENT_TIE_RELATIVE * norms;
  let best = { offset: 0, reversed: false, cost: costs[0]! };
  for (let o = 1; o < n; o++) {
    if (costs[o]! < best.cost - tie) best = { offset: o, reversed: false, cost: costs[o]! };
  }
  for (let o = 0; o < n; o++) {
    if (reversedCosts[o]! < best.cost - tie)
      best = { offset: o, reversed: true, cost: reversedCosts[o]! };
  }
  return { ...best, costs, reversedCosts };
}

function subtractMean(values: Float64Array): void {
  let mean = 0;
  for (let i = 0; i < values.length; i++) mean += values[i]!;
  mean /= values.length;
  for (let i = 0; i < values.length; i++) values[i]! -= mean;
}

/**
 * Σᵢ aᵢ·b₍ᵢ₊ₒ₎ (convolve = false) or Σᵢ aᵢ·b₍ₒ₋ᵢ₎ (convolve = true) for o = 0 … n − 1, indices
 * mod n. Small n is summed directly (the FFT's set-up costs more there); larger n by FFT of the
 * zero-padded sequences, folding the linear result of length 2n − 1 back onto n.
 */
function correlate(
  ax: Float64Array,
  ay: Float64Array,
  bx: Float64Array,
  by: Float64Array,
  convolve: boolean,
): Float64Array {
  const n = ax.length;
  const out = new Float64Array(n);
  if (n <= 32) {
    for (let o = 0; o < n; o++) {
      let sum = 0;
      for (let i = 0; i < n; i++) {
        const j = convolve ? (o - i + n) % n : (i + o) % n;
        sum += ax[i]! * bx[j]! + ay[i]! * by[j]!;
      }
      out[o] = sum;
    }
    return out;
  }
  let size = 1;
  while (size < 2 * n) size <<= 1;
  // z = x + iy; a·b = Re(za · conj(zb)). Correlation Σ za_i conj(zb_{i+o}) = conj(Σ conj(za_i) zb_{i+o}):
  // with A = FFT(za), B = FFT(zb), Σᵢ conj(zaᵢ) zb₍ᵢ₊ₒ₎ = IFFT(conj(A)·B)(o) (linear, o ≥ 0) and
  // the negative lags land at size + o. Convolution Σ zaᵢ conj(zb₍ₒ₋ᵢ₎) = IFFT(A · FFT(conj zb)).
  const aRe = new Float64Array(size);
  const aIm = new Float64Array(size);
  const bRe = new Float64Array(size);
  const bIm = new Float64Array(size);
  for (let i = 0; i < n; i++) {
    aRe[i] = ax[i]!;
    aIm[i] = ay[i]!;
    bRe[i] = bx[i]!;
    bIm[i] = convolve ? -by[i]! : by[i]!;
  }
  fft(aRe, aIm, false);
  fft(bRe, bIm, false);
  for (let k = 0; k < size; k++) {
    const ar = aRe[k]!;
    const ai = convolve ? aIm[k]! : -aIm[k]!; // conj(A) for the correlation
    const br = bRe[k]!;
    const bi = bIm[k]!;
    aRe[k] = ar * br - ai * bi;
    aIm[k] = ar * bi + ai * br;
  }
  fft(aRe, aIm, true);
  for (let o = 0; o < n; o++) {
    // Linear lag o plus the wrapped lag o − n (correlation) or o + n (convolution).
    const wrapped = convolve ? o + n : size + o - n;
    out[o] = aRe[o]! + (o === 0 && !convolve ? 0 : aRe[wrapped]!);
  }
  return out;
}

/**
 * In-place iterative radix-2 Cooley–Tukey FFT of length 2^k (inverse scaled by 1/size).
 * Twiddles by direct cos/sin per stage index (error ≈ ε log₂ size relative to the input norm).
 */
function fft(re: Float64Array, im: Float64Array, inverse: boolean): void {
  const size = re.length;
  for (let i = 1, j = 0; i < size; i++) {
    let bit = size >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      let t = re[i]!;
      re[i] = re[j]!;
      re[j] = t;
      t = im[i]!;
      im[i] = im[j]!;
      im[j] = t;
    }
  }
  const sign = inverse ? 1 : -1;
  for (let length = 2; length <= size; length <<= 1) {
    const half = length >> 1;
    const step = (sign * 2 * Math.PI) / length;
    for (let k = 0; k < half; k++) {
      const wr = Math.cos(step * k);
      const wi = Math.sin(step * k);
      for (let start = 0; start < size; start += length) {
        const p = start + k;
        const q = p + half;
        const xr = re[q]! * wr - im[q]! * wi;
        const xi = re[q]! * wi + im[q]! * wr;
        re[q] = re[p]! - xr;
        im[q] = im[p]! - xi;
        re[p] = re[p]! + xr;
        im[p] = im[p]! + xi;
      }
    }
  }
  if (inverse) {
    for (let i = 0; i < size; i++) {
      re[i] = re[i]! / size;
      im[i] = im[i]! / size;
    }
  }
}
