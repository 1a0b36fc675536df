/**
 * The lecture's linear smoothing ("Smoothing paths: linear interpolation"): each point is
 * averaged with the average of its neighbours,
 *
 *   P′ᵢ = (Pᵢ + (Pᵢ₋₁ + Pᵢ₊₁)/2)/2 = ¼Pᵢ₋₁ + ½Pᵢ + ¼Pᵢ₊₁,
 *
 * weights (¼, ½, ¼): they sum to 1 (constants are kept) and are symmetric (Σ k wₖ = 0, so straight
 * lines are kept too); Σ k² wₖ = ½ ≠ 0, so a parabola is pulled inwards by P″/4 per pass. n passes
 * are, in the interior, one filter with the binomial weights C(2n, n + k)/4ⁿ, k = −n … n (the
 * kernel convolved with itself n times): noise gain Σw² = C(4n, 2n)/16ⁿ ≈ 1/√(2πn), frequency
 * response cos²ⁿ(ω/2). The lecture's remark "spikes are flattened, so applying this many times
 * makes little sense" is visible there: each pass halves a one-sample spike and spreads it.
 *
 * Ends (default 'fixed', the lecture's choice: P₀ and Pₙ keep their place, the path starts and
 * ends where it was captured) or any EndMode of fir.ts, applied on every pass.
 * Domain: any number of samples (fewer than 3 are returned unchanged by 'fixed'). O(N·n).
 */
import { binomialCoefficient } from './binomial';
import { filterChannelInto, scratchChannel, type EndMode } from './fir';
import { viaChannels, type ChannelSmoothing, type Smoothing } from './linear-smoothing';
import {
  createChannels,
  requireCount,
  requireOutputChannels,
  requireFiniteChannels,
  requireFiniteSamples,
  type Channels,
} from './samples';
import type { Vec3 } from '../vector';

export const THREE_POINT_WEIGHTS: readonly number[] = [0.25, 0.5, 0.25];

export interface ThreePointOptions {
  /** Number of passes n ≥ 1 (default 1). */
  readonly passes?: number;
  readonly ends?: EndMode;
}

/** The interior weights of n passes: C(2n, n + k)/4ⁿ, k = −n … n. */
export function threePointWeights(passes: number): number[] {
  requireCount(passes, 'passes', 1);
  const scale = 4 ** -passes;
  return Array.from(
    { length: 2 * passes + 1 },
    (_, j) => binomialCoefficient(2 * passes, j) * scale,
  );
}

export function threePointAverageChannels(
  channels: Channels,
  options: ThreePointOptions = {},
): ChannelSmoothing {
  return threePointAverageChannelsInto(createChannels(channels.x.length), channels, options);
}

/**
 * The channel form into `out` (returned as the result's `channels`; three arrays of the input's
 * length, none an input array). The passes alternate between `out` and one module-level work
 * array, arranged so that the last pass lands in `out`: no array per pass.
 */
export function threePointAverageChannelsInto(
  out: Channels,
  channels: Channels,
  options: ThreePointOptions = {},
): ChannelSmoothing {
  requireFiniteChannels(channels);
  requireOutputChannels(out, channels);
  const passes = requireCount(options.passes ?? 1, 'passes', 1);
  const ends = options.ends ?? 'fixed';
  const w = Float64Array.from(THREE_POINT_WEIGHTS);
  const work = passes > 1 ? scratchChannel(channels.x.length) : null;
  for (const axis of ['x', 'y', 'z'] as const) {
    let current = channels[axis];
    for (let pass = 0; pass < passes; pass++) {
      // Pass j writes to out when passes − 1 − j is even, so the last one (j = passes − 1) does.
      const target = (passes - 1 - pass) % 2 === 0 ? out[axis] : work!;
      current = filterChannelInto(target, current, w, ends);
    }
  }
  return {
    method: passes === 1 ? '3-point average' : `3-point average ×${passes}`,
    channels: out,
    weights: threePointWeights(passes),
    ends,
    fallback: null,
  };
}

export function threePointAverage(
  points: readonly Vec3[],
  options: ThreePointOptions = {},
): Smoothing {
  requireFiniteSamples(points);
  return viaChannels(points, options, threePointAverageChannels);
}
