/**
 * The result every smoother of this folder returns: the smoothed samples and, for the FIR
 * smoothers, the weights that produced the interior, so the panel can show the kernel, its noise
 * gain Σw² and its frequency response (metrics.ts) next to the path. `weights` is null for the
 * smoothers that are no convolution (B-spline approximation, One Euro).
 */
import type { Vec3 } from '../vector';
import { filterChannel, type EndMode } from './fir';
import { mapChannels } from './samples';

export interface Smoothing {
  /** A short name for tables ("3-point average ×2", "Savitzky–Golay 7/2"). */
  readonly method: string;
  readonly points: readonly Vec3[];
  /**
   * The interior filter w₋ₘ … wₘ: P′ᵢ = Σₖ wₖ Pᵢ₊ₖ wherever the whole window lies inside the
   * data (ends follow `ends`); null for a smoother that is no convolution.
   */
  readonly weights: readonly number[] | null;
  /** How the ends were handled (an EndMode, 'interp', 'lecture', 'lecture-averaged', 'causal', …). */
  readonly ends: string;
  /** What the routine changed because the input was too short for the request, or null. */
  readonly fallback: string | null;
}

/** @internal All three channels through one FIR filter. */
export function filterPoints(
  points: readonly Vec3[],
  weights: readonly number[],
  mode: EndMode,
  constant: Vec3 = [0, 0, 0],
): Vec3[] {
  const w = Float64Array.from(weights);
  let axis = 0;
  return mapChannels(points, (channel) => filterChannel(channel, w, mode, constant[axis++]!));
}
