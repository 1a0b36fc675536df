/**
 * The lecture's cubic smoothing ("Smoothing paths: cubic interpolation"): the cubic
 * P(u) = au³ + bu² + cu + d through Pᵢ₋₂, Pᵢ₋₁, Pᵢ₊₁, Pᵢ₊₂ at u = 0, ¼, ¾, 1 is evaluated at the
 * midpoint u = ½ (where Pᵢ would sit) and averaged with Pᵢ.
 *
 * Weights. The Lagrange basis of the nodes 0, ¼, ¾, 1 at u = ½:
 *   L₀(½) = (½−¼)(½−¾)(½−1) / ((0−¼)(0−¾)(0−1)) = (1/32)/(−3/16) = −1/6,
 *   L₁(½) = (½)(½−¾)(½−1) / ((¼)(¼−¾)(¼−1)) = (1/16)/(3/32) = 2/3, and by symmetry L₂ = 2/3,
 *   L₃ = −1/6. So P(½) = (−Pᵢ₋₂ + 4Pᵢ₋₁ + 4Pᵢ₊₁ − Pᵢ₊₂)/6, and
 *   P′ᵢ = (P(½) + Pᵢ)/2 = (−Pᵢ₋₂ + 4Pᵢ₋₁ + 6Pᵢ + 4Pᵢ₊₁ − Pᵢ₊₂)/12.
 * Both halves are exact for cubics, so every cubic (in i) is reproduced exactly in the interior.
 * Noise gain Σw² = (1 + 16 + 36 + 16 + 1)/144 = 35/72; response (6 + 8 cos ω − 2 cos 2ω)/12.
 *
 * Relation to Savitzky–Golay: every symmetric 5-tap filter exact for cubics has weights
 * (a, −4a, 1 + 6a, −4a, a) (Σw = 1, Σk²w = 0; odd moments vanish by symmetry) and noise gain
 * 70a² + 12a + 1. Savitzky–Golay 5/3 (= 5/2) is the least-squares member, a = −3/35
 * (Σw² = 17/35 ≈ 0.4857, the minimum); the lecture's is a = −1/12 (Σw² = 35/72 ≈ 0.4861), 0.1 %
 * more noise for weights one can derive on a blackboard.
 *
 * Ends ('lecture', the default): the lecture fits a parabola au² + bu + c to the points P₀, P₂, P₃
 * and reads it at P₁'s place: with the points at 0, 2, 3 the Lagrange weights at 1 are
 * (1/3, 1, −1/3), i.e. the printed P′₁ = P₂ + (P₀ − P₃)/3, and symmetrically
 * P′ₙ₋₁ = Pₙ₋₂ + (Pₙ − Pₙ₋₃)/3; P₀ and Pₙ are kept. As printed the end rule is not averaged with
 * P₁ (unlike the interior rule): it ignores P₁ altogether and its noise gain is
 * 1/9 + 1 + 1/9 = 11/9 > 1, so it amplifies noise at the second point. 'lecture-averaged' applies
 * the interior's averaging, P′₁ = (P₁ + P₂ + (P₀ − P₃)/3)/2, weights (1/6, 1/2, 1/2, −1/6), gain
 * 5/9. Both are exact for parabolas. Any EndMode of fir.ts may be chosen instead.
 *
 * Degenerate input: fewer than 4 samples (no parabola through P₀, P₂, P₃) are returned unchanged
 * with `fallback` saying so when a lecture end rule was asked for; with 4 samples only the two
 * end rules apply. O(N).
 */
import type { Vec3 } from '../vector';
import { filterChannelInto, type EndMode } from './fir';
import {
  filterChannels,
  viaChannels,
  type ChannelSmoothing,
  type Smoothing,
} from './linear-smoothing';
import {
  createChannels,
  requireFiniteChannels,
  requireOutputChannels,
  requireFiniteSamples,
  type Channels,
} from './samples';

export const FIVE_POINT_CUBIC_WEIGHTS: readonly number[] = [-1 / 12, 1 / 3, 1 / 2, 1 / 3, -1 / 12];

export type FivePointEnds = 'lecture' | 'lecture-averaged' | EndMode;

export interface FivePointCubicOptions {
  readonly ends?: FivePointEnds;
}

export function fivePointCubicChannels(
  channels: Channels,
  options: FivePointCubicOptions = {},
): ChannelSmoothing {
  return fivePointCubicChannelsInto(createChannels(channels.x.length), channels, options);
}

/** The channel form into `out` (three arrays of the input's length, none an input array). */
export function fivePointCubicChannelsInto(
  out: Channels,
  channels: Channels,
  options: FivePointCubicOptions = {},
): ChannelSmoothing {
  requireFiniteChannels(channels);
  requireOutputChannels(out, channels);
  const ends = options.ends ?? 'lecture';
  const base = { method: '5-point cubic', weights: FIVE_POINT_CUBIC_WEIGHTS, ends };
  if (ends !== 'lecture' && ends !== 'lecture-averaged') {
    return {
      ...base,
      channels: filterChannels(channels, FIVE_POINT_CUBIC_WEIGHTS, ends, [0, 0, 0], out),
      fallback: null,
    };
  }
  const n = channels.x.length;
  if (n < 4) {
    return {
      ...base,
      channels: copyChannels(channels, out),
      fallback: `${n} samples: the end rule needs at least 4, samples returned unchanged`,
    };
  }
  const w = Float64Array.from(FIVE_POINT_CUBIC_WEIGHTS);
  return {
    ...base,
    channels: eachChannel(channels, out, (c, out) => {
      // Interior by the filter ('fixed' keeps P₀ and Pₙ; indices 1 and n − 2 are set below).
      if (n >= 5) filterChannelInto(out, c, w, 'fixed');
      else out.set(c);
      // The lecture's parabola through the samples at 0, 2, 3, read at 1: P₂ + (P₀ − P₃)/3.
      const first = c[2]! + (c[0]! - c[3]!) / 3;
      const last = c[n - 3]! + (c[n - 1]! - c[n - 4]!) / 3;
      out[1] = ends === 'lecture' ? first : 0.5 * (first + c[1]!);
      out[n - 2] = ends === 'lecture' ? last : 0.5 * (last + c[n - 2]!);
    }),
    fallback: null,
  };
}

function copyChannels(channels: Channels, out: Channels): Channels {
  out.x.set(channels.x);
  out.y.set(channels.y);
  out.z.set(channels.z);
  return out;
}

function eachChannel(
  channels: Channels,
  out: Channels,
  operation: (channel: Float64Array, out: Float64Array) => void,
): Channels {
  operation(channels.x, out.x);
  operation(channels.y, out.y);
  operation(channels.z, out.z);
  return out;
}

export function fivePointCubic(
  points: readonly Vec3[],
  options: FivePointCubicOptions = {},
): Smoothing {
  requireFiniteSamples(points);
  return viaChannels(points, options, fivePointCubicChannels);
}
