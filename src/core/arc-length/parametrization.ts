/**
 * The arc-length parametrization of a curve: G(u) = s and its inverse G⁻¹(s) = u (the seed's
 * "If we have G, then knowing G⁻¹ allows us to compute the parameter values corresponding to a
 * certain length"), built once per curve as an immutable value.
 *
 * Build: the curve's breakpoints cut [0, 1] into cells. On a cell [a, b] (t ∈ [−1, 1] maps to
 * u = m + r t) the speed |P′| is sampled at the 7 Gauss–Legendre nodes, and value and slope
 * d|P′|/du = (P′ · P″)/|P′| are taken exactly at both ends. The degree-10 polynomial matching
 * those 11 data is the speed model; its integral S(t) gives s(u) on the cell in closed form (the
 * nodes are symmetric, so the product of data and model matrix is taken by parity, half the
 * work), and the cell's length is its Gauss sum, which equals that integral exactly. Cells
 * start as 4 per piece between breakpoints (2 for piecewise curves). The model's error is
 * estimated at t = −½, 0, ½ by its gap to the degree-8 model of the 9 values alone (an error of
 * order h⁹ against h¹¹, so an overestimate), divided by the speed there to give an error in u. A
 * cell whose estimate exceeds 3 × `tolerance` is split, adaptively as in Guenter & Parent 1990:
 * into as many equal parts (2–4) as that order predicts, or, when its end speeds differ more than
 * 4× (a sharp turn), a third of the way from its slow end, which grades the cells towards it.
 *
 * Cusps (|P′| → 0 inside a cell: s(u) has a kink in its slope there, which no polynomial fits) are
 * expected where a cell's speed falls at its start and rises at its end steeply enough to reach
 * ~0 inside (tested on the end nodes before a first-pass cell is sampled, and again when a cell
 * fails): Gauss–Newton on P′(u) = 0, u ← u − (P′ · P″)/|P″|², quadratic at a true cusp and kept
 * inside the cell, locates it and the cell is split there. On each side |P′| is smooth again
 * (≈ |P″(c)| · |u − c|), so the speed model converges as fast as anywhere else; the one-sided
 * slope at the cusp is ±|P″(c)|.
 *
 * Query u(s) (Wang, Kearney & Atkinson 2002: a cheap interpolant first, then Newton): a uniform
 * index over [0, L] finds the cell in O(1); a septic Hermite in s matching u and its first three
 * derivatives at the cell's ends (du/ds = 1/|P′|, …, taken from the cell's own S, so exactly those
 * of the function being inverted) gives a first u, and 0–4 Newton steps on the polynomial
 * r S(t) = s − s₀ finish it: as many as bring t within ⅛ · tolerance / r, which the build finds by
 * running them at t = 0, −½, ½ of the cell, where the answer is known (steps once in the quadratic
 * regime are predicted from the rate the first one showed; a cell needing more than 4 is split).
 * Quadratic convergence, no curve evaluation; S, S′ and the guess are evaluated by Estrin's scheme.
 * Cells touching a cusp (du/ds infinite there) start from a septic Hermite in w = √σ, which
 * follows the square-root shape of s near the cusp (its end data from the series inversion of
 * s ≈ a₂τ² + a₃τ³ + a₄τ⁴), and take their fixed steps the same way (only a cell at the depth
 * limit or past the budget iterates bracketed Newton on S to convergence). s(u) is one
 * evaluation of S.
 *
 * Error bound: |u(s) − exact| ≲ `tolerance` (default 1e-11: the model's share up to the accepted
 * estimate, the Newton steps' at most ⅛ of it) on every cell whose estimate above is faithful,
 * which `npm run bench` checks against an independent reference (adaptive Gauss to 1e-15 plus
 * bisection) on every benchmark curve. The length L is the sum of the cells' Gauss sums: relative
 * error ~1e-14.
 *
 * Degenerate input: a stationary piece (a piece between breakpoints where |P′| ≤
 * RELATIVE_SPEED_ZERO × the first pass's length at every first-pass sample: repeated polyline
 * points, a Bézier piece of four equal points) gets no cell, at no cost beyond the first pass:
 * s(u) is constant on it and u(s) steps over it to where the next moving piece starts. A curve of
 * length 0 (all control points equal) therefore has no cells, L = 0, s(u) = 0 and u(s) = 0 for
 * every s (every u names the same point; 0 is its start).
 * s outside [0, L] and u outside [0, 1] are clamped (three.js returns NaN past the end).
 * NaN or ±Infinity raise a RangeError.
 *
 * Speed samples: for Bézier curves of degree ≤ 3 and uniform piecewise cubics (Catmull-Rom,
 * Hermite) P′ and P″ are evaluated in line from the curve's own coefficients (hodograph.ts), the
 * same polynomials without a call through the Curve interface; other curves are called.
 *
 * Files (parametrization/): cell-model.ts (the cell layout as named offsets, kinds, S and the
 * guess polynomials), speed-model.ts (the model matrices), build.ts (the adaptive build),
 * hodograph.ts (the in-line P′ and P″),
 * first-guess.ts (the query's first guess and its Newton steps), cusps.ts (cusp detection and the
 * query next to one), query.ts (the table and its queries).
 */
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import { PARAMETRIZATION_TOLERANCE } from '../tolerance';
import type { ArcLength, Parameter } from '../units';
import type { Vec3 } from '../vector';
import { type Evaluations } from './method-result';
import { buildCells } from './parametrization/build';
import { CellTable } from './parametrization/query';

export interface ArcLengthParametrizationOptions {
  /** Target error of u(s) (default 1e-11). Smaller means more cells. */
  readonly tolerance?: number;
  /** Deepest subdivision of a cell (default 40: cells down to 2⁻⁴⁰ ≈ 1e-12 in u). */
  readonly maxDepth?: number;
}

export interface ArcLengthParametrization {
  readonly curve: Curve;
  /** L, the length of the whole curve, in scene units. */
  readonly length: ArcLength;
  /** The u(s) error the table was built for (see the bound above). */
  readonly tolerance: number;
  /** Number of cells; `cuspCells` of them touch a cusp. */
  readonly cells: number;
  readonly cuspCells: number;
  /** Curve evaluations the build spent. */
  readonly evaluations: Evaluations;
  /** s(u) = G(u) = LEN(0, u), u ∈ [0, 1] (clamped). */
  arcLengthAt(u: Parameter): ArcLength;
  /** u(s) = G⁻¹(s), s ∈ [0, L] (clamped). */
  parameterAtArcLength(s: ArcLength): Parameter;
  /** P(u(s)), s ∈ [0, L] (clamped). */
  pointAtArcLength(s: ArcLength): Vec3;
}

/**
 * Build the arc-length parametrization of `curve` (method, error bound and degenerate cases in
 * the file comment). Cost: 7 first-derivative evaluations per cell tried plus P′ and P″ at each
 * cell boundary; a smooth cubic needs 4–6 cells, about 40–70 evaluations in all.
 */
export function createArcLengthParametrization(
  curve: Curve,
  options: ArcLengthParametrizationOptions = {},
): ArcLengthParametrization {
  const tolerance = requireFinite(options.tolerance ?? PARAMETRIZATION_TOLERANCE, 'tolerance');
  if (!(tolerance > 0)) throw new RangeError(`tolerance must be positive, got ${tolerance}`);
  const builder = buildCells(curve, tolerance, options.maxDepth ?? 40);
  return new CellTable(curve, tolerance, builder.cells, {
    points: 0,
    firstDerivatives: builder.firstDerivatives,
    secondDerivatives: builder.secondDerivatives,
  });
}
