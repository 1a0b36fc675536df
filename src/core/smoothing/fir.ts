/**
 * Finite impulse response (FIR) filtering of equally spaced samples: the discrete form of the
 * lecture's convolution P(x) = ∫ f(x + u) g(u) du, P′ᵢ = Σₖ wₖ Pᵢ₊ₖ for k = −m … m. Every linear
 * smoother of this folder (3-point average, 5-point cubic, Savitzky–Golay, box, tent, Gaussian) is
 * one weight vector w plus a rule for the samples a window needs beyond the ends.
 *
 * End modes (how Pⱼ is found for j < 0 or j > N − 1, N samples), SciPy's names where it has one
 * (scipy.ndimage.convolve1d, used by scipy.signal.savgol_filter):
 * - 'mirror'   whole-sample reflection about the end sample: … P₂ P₁ | P₀ P₁ P₂ …
 *              (d c b | a b c d | c b a), repeated for windows wider than the data;
 * - 'nearest'  the end sample repeated: … P₀ P₀ | P₀ P₁ …;
 * - 'constant' a constant value (SciPy's cval, default 0) outside;
 * - 'wrap'     periodic: … Pₙ₋₂ Pₙ₋₁ | P₀ P₁ …;
 * - 'shrink'   no extension: only the taps inside the data are used and renormalized by their sum
 *              (for a kernel summing to 1; a sum below KERNEL_WEIGHT_SUM_FLOOR keeps the input);
 * - 'fixed'    the end samples P₀ and Pₙ₋₁ are kept, the others as 'shrink' (the lecture keeps the
 *              end points: its averages need neighbours on both sides).
 *
 * Cost: N·(2m + 1) multiply–adds per channel. Exact up to rounding (Σ|wₖ| ε relative).
 * @internal Unchecked: callers validate.
 */
import { KERNEL_WEIGHT_SUM_FLOOR } from '../tolerance';

export type ExtensionMode = 'mirror' | 'nearest' | 'constant' | 'wrap';
export type EndMode = ExtensionMode | 'shrink' | 'fixed';

export const END_MODES: readonly EndMode[] = [
  'mirror',
  'nearest',
  'constant',
  'wrap',
  'shrink',
  'fixed',
];

/** Index of the sample standing for position j (any integer) under an extension mode; −1 = constant. */
export function extendedIndex(j: number, count: number, mode: ExtensionMode): number {
  if (j >= 0 && j < count) return j;
  if (count === 1) return mode === 'constant' ? -1 : 0;
  switch (mode) {
    case 'nearest':
      return j < 0 ? 0 : count - 1;
    case 'constant':
      return -1;
    case 'wrap':
      return ((j % count) + count) % count;
    case 'mirror': {
      const period = 2 * (count - 1);
      const r = ((j % period) + period) % period;
      return r < count ? r : period - r;
    }
  }
}

/**
 * One channel filtered: out[i] = Σₖ weights[k + m] · value(i + k), weights of odd length 2m + 1
 * centred on the sample. `constant` is the value outside for 'constant'.
 */
export function filterChannel(
  values: Float64Array,
  weights: Float64Array,
  mode: EndMode,
  constant = 0,
  out: Float64Array = new Float64Array(values.length),
): Float64Array {
  return filterChannelInto(out, values, weights, mode, constant);
}

/**
 * `filterChannel` into `out` (length N, returned), which must not share memory with `values`.
 * The interior is computed four outputs at a time (register blocking: each sample loaded once
 * serves four sums); every output is still the sum Σₖ wₖ Pᵢ₊ₖ in the order k = −m … m from 0, so
 * the result is the same, bit for bit, as the one-output-at-a-time loop (tested). Three times
 * faster at 11 taps (bench/smoothing.ts); the output arrays passed in spare the page faults of
 * fresh 800 kB buffers on every call.
 */
export function filterChannelInto(
  out: Float64Array,
  values: Float64Array,
  weights: Float64Array,
  mode: EndMode,
  constant = 0,
): Float64Array {
  const count = values.length;
  const taps = weights.length;
  const m = (taps - 1) >> 1;
  const interiorStart = Math.min(m, count);
  const interiorEnd = Math.max(interiorStart, count - m);
  let i = interiorStart;
  for (; i + 3 < interiorEnd; i += 4) {
    const base = i - m;
    let s0 = 0;
    let s1 = 0;
    let s2 = 0;
    let s3 = 0;
    let a = values[base]!;
    let b = values[base + 1]!;
    let c = values[base + 2]!;
    for (let k = 0; k < taps; k++) {
      const w = weights[k]!;
      const d = values[base + k + 3]!;
      s0 += w * a;
      s1 += w * b;
      s2 += w * c;
      s3 += w * d;
      a = b;
      b = c;
      c = d;
    }
    out[i] = s0;
    out[i + 1] = s1;
    out[i + 2] = s2;
    out[i + 3] = s3;
  }
  for (; i < interiorEnd; i++) {
    let sum = 0;
    const base = i - m;
    for (let k = 0; k < taps; k++) sum += weights[k]! * values[base + k]!;
    out[i] = sum;
  }
  const edge = (i: number): void => {
    if (mode === 'shrink' || mode === 'fixed') {
      let sum = 0;
      let weight = 0;
      for (let k = -m; k <= m; k++) {
        const j = i + k;
        if (j < 0 || j >= count) continue;
        sum += weights[k + m]! * values[j]!;
        weight += weights[k + m]!;
      }
      out[i] = Math.abs(weight) > KERNEL_WEIGHT_SUM_FLOOR ? sum / weight : values[i]!;
      return;
    }
    let sum = 0;
    for (let k = -m; k <= m; k++) {
      const j = extendedIndex(i + k, count, mode);
      sum += weights[k + m]! * (j < 0 ? constant : values[j]!);
    }
    out[i] = sum;
  };
  for (let i = 0; i < interiorStart; i++) edge(i);
  for (let i = interiorEnd; i < count; i++) edge(i);
  if (mode === 'fixed' && count > 0) {
    out[0] = values[0]!;
    out[count - 1] = values[count - 1]!;
  }
  return out;
}

let scratch = new Float64Array(0);

/**
 * @internal A module-level work array of at least n entries (grown, never shrunk), for the
 * intermediate passes of a multi-pass filter: one buffer reused instead of one per pass and call.
 * Not reentrant: a caller must be done with it before calling anything else that uses it.
 */
export function scratchChannel(n: number): Float64Array {
  if (scratch.length < n) scratch = new Float64Array(n);
  return n === scratch.length ? scratch : scratch.subarray(0, n);
}
