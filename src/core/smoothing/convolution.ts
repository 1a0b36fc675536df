/**
 * The lecture's convolution smoothing P′ᵢ = Σₖ wₖ Pᵢ₊ₖ with the weights of a box, tent or
 * Gaussian kernel (kernels.ts). Ends (default 'shrink'): 'shrink', 'mirror', 'nearest' (fir.ts)
 * or 'lecture' — the lecture's treatment of its own averages, which keeps the first and last
 * sample where they were captured ('fixed' in fir.ts: the end points kept, the samples in
 * between with the kernel shrunk to the data and renormalized). 'constant' and 'wrap' are there
 * too, for SciPy parity. Exact to rounding; O(N(2m + 1)).
 */
import type { Vec3 } from '../vector';
import type { EndMode } from './fir';
import { kernelName, kernelWeights, type KernelSpec } from './kernels';
import {
  filterChannels,
  viaChannels,
  type ChannelSmoothing,
  type Smoothing,
} from './linear-smoothing';
import {
  createChannels,
  requireFiniteChannels,
  requireFiniteSamples,
  requireOutputChannels,
  type Channels,
} from './samples';

export type ConvolutionEnds = 'lecture' | EndMode;

export interface ConvolutionOptions {
  readonly kernel: KernelSpec;
  readonly ends?: ConvolutionEnds;
}

export function convolveChannels(
  channels: Channels,
  options: ConvolutionOptions,
): ChannelSmoothing {
  return convolveChannelsInto(createChannels(channels.x.length), channels, options);
}

/** The channel form into `out` (three arrays of the input's length, none an input array). */
export function convolveChannelsInto(
  out: Channels,
  channels: Channels,
  options: ConvolutionOptions,
): ChannelSmoothing {
  requireFiniteChannels(channels);
  requireOutputChannels(out, channels);
  const ends = options.ends ?? 'shrink';
  const weights = kernelWeights(options.kernel);
  return {
    method: kernelName(options.kernel),
    channels: filterChannels(
      channels,
      weights,
      ends === 'lecture' ? 'fixed' : ends,
      [0, 0, 0],
      out,
    ),
    weights,
    ends,
    fallback: null,
  };
}

export function convolve(points: readonly Vec3[], options: ConvolutionOptions): Smoothing {
  requireFiniteSamples(points);
  return viaChannels(points, options, convolveChannels);
}
