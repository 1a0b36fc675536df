/**
 * Cusps in the arc-length table (../parametrization.ts): where a cell's end nodes point to
 * |P′| → 0 inside it (`cuspPlausible`), locating it so the cell is split there
 * (`locateCellCusp`), and the query on a cell touching one (`solveNearCusp`), where du/ds is
 * infinite at the cusp end and the fixed Newton steps of a regular cell do not apply.
 */
import type { Curve } from '../../curves/curve';
import { PARAMETER_TOLERANCE } from '../../tolerance';
import type { Node } from './build';
import {
  CELL_GUESS as IMPORTED_CELL_GUESS,
  CELL_S as IMPORTED_CELL_S,
  CUSP_AT_END as IMPORTED_CUSP_AT_END,
  CUSP_AT_START as IMPORTED_CUSP_AT_START,
  DEGREE as IMPORTED_DEGREE,
  ITERATE as IMPORTED_ITERATE,
  evaluateGuess,
  evaluateS,
} from './cell-model';
import { cuspGuess } from './first-guess';

// Module-local copies of the layout and model constants: V8 reads an imported binding through
// its module cell on every use, a local const it folds (measured: 10–30 % of a build).
const CELL_GUESS = IMPORTED_CELL_GUESS;
const CELL_S = IMPORTED_CELL_S;
const CUSP_AT_END = IMPORTED_CUSP_AT_END;
const CUSP_AT_START = IMPORTED_CUSP_AT_START;
const DEGREE = IMPORTED_DEGREE;
const ITERATE = IMPORTED_ITERATE;

/** Where the tangent lines of the speed at a and b meet (in u). */
export function tangentsMeet(a: Node, b: Node): number {
  const slopeA = a.rate / a.speed;
  const slopeB = b.rate / b.speed;
  return (b.speed - a.speed + slopeA * a.u - slopeB * b.u) / (slopeA - slopeB);
}

/**
 * Whether |P′| may reach ~0 inside (a, b): the speed falls at a and rises at b, and its tangent
 * lines there meet (a lower bound of a convex speed profile) near 0. Only then is the search for
 * a cusp worth its evaluations.
 */
export function cuspPlausible(a: Node, b: Node): boolean {
  if (!(a.rate < 0 && b.rate > 0)) return false;
  const bound = a.speed + (a.rate / a.speed) * (tangentsMeet(a, b) - a.u);
  return bound < 0.1 * Math.max(a.speed, b.speed);
}

/**
 * Where |P′| reaches ~0 inside the cell (a, b) (u, or null), adding the P′ and P″ evaluations
 * it spends to `counts`; called where `cuspPlausible`. Gauss–Newton on P′(u) = 0, u ← u − (P′ · P″)/|P″|² (quadratic at a
 * true cusp), from where the speed's tangent lines meet, kept in the bracket and bisecting when a
 * step leaves it; stops at |P′| ≤ zeroSpeed or a step ≤ PARAMETER_TOLERANCE.
 */
export function locateCellCusp(
  curve: Curve,
  a: Node,
  b: Node,
  zeroSpeed: number,
  counts: { firstDerivatives: number; secondDerivatives: number },
): number | null {
  const meet = tangentsMeet(a, b);
  let lo = a.u;
  let hi = b.u;
  let u = meet > lo && meet < hi ? meet : 0.5 * (lo + hi);
  for (let iteration = 0; iteration < 60; iteration++) {
    const d1 = curve.firstDerivative(u);
    const d2 = curve.secondDerivative(u);
    counts.firstDerivatives += 1;
    counts.secondDerivatives += 1;
    const rate = d1[0] * d2[0] + d1[1] * d2[1] + d1[2] * d2[2];
    const bend = d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2];
    if (Math.sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]) <= zeroSpeed) break;
    if (rate < 0) lo = u;
    else hi = u;
    let next = bend > 0 ? u - rate / bend : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const step = Math.abs(next - u);
    u = next;
    if (step <= PARAMETER_TOLERANCE) break;
  }
  const width = b.u - a.u;
  // A minimum at (almost) an end needs no split: the end already is a cell boundary.
  return u - a.u > 1e-9 * width && b.u - u > 1e-9 * width ? u : null;
}

/**
 * t ∈ [−1, 1] with S(t) = target on a cell touching a cusp. Near a cusp at the start
 * s − s₀ ≈ ½|P″|(u − a)², so t is smooth in w = √σ: the first guess is the septic Hermite in w
 * stored at build time (mirrored for a cusp at the end); then Newton on the polynomial S, kept
 * in the bracket and bisecting when a step leaves it (Press et al., Numerical Recipes, 3rd ed.,
 * §9.4). Converges to PARAMETER_TOLERANCE in t, or until S is met to rounding.
 */
export function solveNearCusp(
  cells: readonly number[],
  o: number,
  kind: number,
  sigma: number,
  target: number,
): number {
  let lo = -1;
  let hi = 1;
  let t =
    kind === CUSP_AT_START || kind === CUSP_AT_END
      ? cuspGuess(cells, o + CELL_GUESS, sigma, kind === CUSP_AT_START)
      : kind === ITERATE
        ? evaluateGuess(cells, o + CELL_GUESS, sigma)
        : 2 * sigma - 1;
  if (!(t > -1 && t < 1)) t = 2 * sigma - 1;
  for (let iteration = 0; iteration < 60; iteration++) {
    const f = evaluateS(cells, o + CELL_S, t) - target;
    // S met to rounding: done (near a cusp S′ → 0 and steps in t would dither at a few ulps).
    if (Math.abs(f) <= 4 * Number.EPSILON * Math.abs(target)) return t;
    if (f < 0) lo = t;
    else hi = t;
    let slope = 0;
    for (let k = DEGREE; k >= 1; k--) slope = slope * t + k * (cells[o + CELL_S + k] as number);
    let next = t - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const step = Math.abs(next - t);
    t = next;
    if (step <= PARAMETER_TOLERANCE) break;
  }
  return t;
}
