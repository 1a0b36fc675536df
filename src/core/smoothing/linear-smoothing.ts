/**
 * The result every smoother of this folder returns: the smoothed samples and, for the FIR
 * smoothers, the weights that produced the interior, so the panel can show the kernel, its noise
 * gain Σw² and its frequency response (metrics.ts) next to the path. `weights` is null for the
 * smoothers that are no convolution (B-spline approximation, One Euro).
 */
import type { Vec3 } from '../vector';
import { filterChannelInto, type EndMode } from './fir';
import { channelsOf, createChannels, pointsOf, type Channels } from './samples';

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

/** The channel form of a smoother's result: the same fields with `channels` for `points`. */
export interface ChannelSmoothing extends Omit<Smoothing, 'points'> {
  readonly channels: Channels;
}

/** @internal All three channels through one FIR filter, into `out` (new channels by default). */
export function filterChannels(
  channels: Channels,
  weights: readonly number[],
  mode: EndMode,
  constant: Vec3 = [0, 0, 0],
  out: Channels = createChannels(channels.x.length),
): Channels {
  const w = Float64Array.from(weights);
  filterChannelInto(out.x, channels.x, w, mode, constant[0]);
  filterChannelInto(out.y, channels.y, w, mode, constant[1]);
  filterChannelInto(out.z, channels.z, w, mode, constant[2]);
  return out;
}

/** @internal All three coordinates of Vec3 samples through one FIR filter. */
export const filterPoints = (
  points: readonly Vec3[],
  weights: readonly number[],
  mode: EndMode,
  constant: Vec3 = [0, 0, 0],
): Vec3[] => pointsOf(filterChannels(channelsOf(points), weights, mode, constant));

/** @internal A Vec3 smoother from its channel form. */
export function viaChannels<O>(
  points: readonly Vec3[],
  options: O,
  smoother: (channels: Channels, options: O) => ChannelSmoothing,
): Smoothing {
  const { channels, ...rest } = smoother(channelsOf(points), options);
  return { ...rest, points: pointsOf(channels) };
}
