/**
 * The bilinearly blended Coons patch (Coons 1967; Farin, "Curves and Surfaces for CAGD", §22.2):
 * the surface through four boundary curves
 *
 *   S(u, v) = (1 − v) C₀(u) + v C₁(u) + (1 − u) D₀(v) + u D₁(v)
 *             − [(1 − u)(1 − v) C₀(0) + u(1 − v) C₀(1) + (1 − u) v C₁(0) + u v C₁(1)],
 *
 * u, v ∈ [0, 1]. In Reeves's inbetweening (1981) C₀ and C₁ are pieces of the two key curves
 * (v = 0 and v = 1 are the key times) and D₀, D₁ the paths of two moving points in time; the
 * inbetween at time v is the curve u ↦ S(u, v).
 *
 * It reproduces its four boundaries exactly when the corners agree (D₀(0) = C₀(0), D₁(0) = C₀(1),
 * D₀(1) = C₁(0), D₁(1) = C₁(1)): S(u, 0) = C₀(u), S(u, 1) = C₁(u), S(0, v) = D₀(v), S(1, v) =
 * D₁(v), up to a few ulps of the coordinates (tested to 1e-12). The corners are taken from C₀ and
 * C₁. Where D₀, D₁ are straight lines in time between the corners, S is the plain linear blend
 * (1 − v) C₀(u) + v C₁(u) — the resampled linear inbetween.
 */
import type { Point2 } from './shape';

export interface CoonsBoundaries {
  /** C₀(u): the boundary at v = 0. */
  readonly bottom: (u: number) => Point2;
  /** C₁(u): the boundary at v = 1. */
  readonly top: (u: number) => Point2;
  /** D₀(v): the boundary at u = 0. */
  readonly left: (v: number) => Point2;
  /** D₁(v): the boundary at u = 1. */
  readonly right: (v: number) => Point2;
}

/** S(u, v) of the patch (u, v in [0, 1]; not clamped: the boundary functions decide). */
export function coonsPoint(patch: CoonsBoundaries, u: number, v: number): Point2 {
  const c0 = patch.bottom(u);
  const c1 = patch.top(u);
  const d0 = patch.left(v);
  const d1 = patch.right(v);
  const c00 = patch.bottom(0);
  const c01 = patch.bottom(1);
  const c10 = patch.top(0);
  const c11 = patch.top(1);
  return blend(u, v, c0, c1, d0, d1, c00, c01, c10, c11);
}

/** @internal The formula on given boundary values (the network evaluates boundaries once). */
export function blend(
  u: number,
  v: number,
  c0: Point2,
  c1: Point2,
  d0: Point2,
  d1: Point2,
  c00: Point2,
  c01: Point2,
  c10: Point2,
  c11: Point2,
): Point2 {
  const w00 = (1 - u) * (1 - v);
  const w01 = u * (1 - v);
  const w10 = (1 - u) * v;
  const w11 = u * v;
  return [
    (1 - v) * c0[0] +
      v * c1[0] +
      (1 - u) * d0[0] +
      u * d1[0] -
      (w00 * c00[0] + w01 * c01[0] + w10 * c10[0] + w11 * c11[0]),
    (1 - v) * c0[1] +
      v * c1[1] +
      (1 - u) * d0[1] +
      u * d1[1] -
      (w00 * c00[1] + w01 * c01[1] + w10 * c10[1] + w11 * c11[1]),
  ];
}
