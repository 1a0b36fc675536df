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
import type { EndMode } from './fir';
import { filterPoints, type Smoothing } from './linear-smoothing';
import { requireFiniteSamples } from './samples';

export const FIVE_POINT_CUBIC_WEIGHTS: readonly number[] = [-1 / 12, 1 / 3, 1 / 2, 1 / 3, -1 / 12];

export type FivePointEnds = 'lecture' | 'lecture-averaged' | EndMode;

export interface FivePointCubicOptions {
  readonly ends?: FivePointEnds;
}

/** The lecture's parabola through the points at 0, 2, 3, read at 1: P₂ + (P₀ − P₃)/3. */
const parabolaAtSecond = (p0: Vec3, p2: Vec3, p3: Vec3): Vec3 => [
  p2[0] + (p0[0] - p3[0]) / 3,
  p2[1] + (p0[1] - p3[1]) / 3,
  p2[2] + (p0[2] - p3[2]) / 3,
];

const average = (a: Vec3, b: Vec3): Vec3 => [
  0.5 * (a[0] + b[0]),
  0.5 * (a[1] + b[1]),
  0.5 * (a[2] + b[2]),
];

export function fivePointCubic(
  points: readonly Vec3[],
  options: FivePointCubicOptions = {},
): Smoothing {
  requireFiniteSamples(points);
  const ends = options.ends ?? 'lecture';
  const base = {
    method: '5-point cubic',
    weights: FIVE_POINT_CUBIC_WEIGHTS,
    ends,
  };
  if (ends !== 'lecture' && ends !== 'lecture-averaged') {
    return {
      ...base,
      points: filterPoints(points, FIVE_POINT_CUBIC_WEIGHTS, ends),
      fallback: null,
    };
  }
  const n = points.length;
  if (n < 4) {
    return {
      ...base,
      points: points.slice(),
      fallback: `${n} samples: the end rule needs at least 4, samples returned unchanged`,
    };
  }
  // Interior by the filter ('fixed' is overwritten at indices 0, 1, n − 2, n − 1 below).
  const out = n >= 5 ? filterPoints(points, FIVE_POINT_CUBIC_WEIGHTS, 'fixed') : points.slice();
  const first = parabolaAtSecond(points[0]!, points[2]!, points[3]!);
  const last = parabolaAtSecond(points[n - 1]!, points[n - 3]!, points[n - 4]!);
  out[0] = points[0]!;
  out[n - 1] = points[n - 1]!;
  out[1] = ends === 'lecture' ? first : average(first, points[1]!);
  out[n - 2] = ends === 'lecture' ? last : average(last, points[n - 2]!);
  return { ...base, points: out, fallback: null };
}
