/**
 * The first guess of a cell's query (see the file comment of ../parametrization.ts): a septic
 * Hermite t(σ) matching the inverse function's value and first three derivatives at both ends,
 * or, next to a cusp, a septic Hermite in w = √σ from the series inversion of s ≈ a₂τ² + a₃τ³ +
 * a₄τ⁴; and the number of Newton steps a query needs from it, found at build time where the
 * answer is known.
 */
import {
  CELL_GUESS as IMPORTED_CELL_GUESS,
  CELL_LENGTH as IMPORTED_CELL_LENGTH,
  CELL_NOISE as IMPORTED_CELL_NOISE,
  CELL_RADIUS as IMPORTED_CELL_RADIUS,
  CELL_S as IMPORTED_CELL_S,
  CELL_STRIDE as IMPORTED_CELL_STRIDE,
  CUSP_AT_BOTH as IMPORTED_CUSP_AT_BOTH,
  CUSP_AT_END as IMPORTED_CUSP_AT_END,
  CUSP_AT_START as IMPORTED_CUSP_AT_START,
  DATA as IMPORTED_DATA,
  GUESS_SIZE as IMPORTED_GUESS_SIZE,
  MAX_NEWTON_STEPS as IMPORTED_MAX_NEWTON_STEPS,
  REGULAR as IMPORTED_REGULAR,
  evaluateGuess,
  evaluateS,
  invert,
  newtonStep,
  zeros,
} from './cell-model';
import { END_ROWS as IMPORTED_END_ROWS, EVEN_SIZE as IMPORTED_EVEN_SIZE } from './speed-model';

/** t from the septic Hermite in w of a cell with a cusp at its start (or, mirrored, its end). */
export const cuspGuess = (
  guess: readonly number[],
  o: number,
  sigma: number,
  atStart: boolean,
): number => evaluateGuess(guess, o, Math.sqrt(atStart ? sigma : 1 - sigma));

// Module-local copies of the layout and model constants: V8 reads an imported binding through
// its module cell on every use, a local const it folds (measured: 10–30 % of a build).
const CELL_GUESS = IMPORTED_CELL_GUESS;
const CELL_LENGTH = IMPORTED_CELL_LENGTH;
const CELL_NOISE = IMPORTED_CELL_NOISE;
const CELL_RADIUS = IMPORTED_CELL_RADIUS;
const CELL_S = IMPORTED_CELL_S;
const CELL_STRIDE = IMPORTED_CELL_STRIDE;
const CUSP_AT_BOTH = IMPORTED_CUSP_AT_BOTH;
const CUSP_AT_END = IMPORTED_CUSP_AT_END;
const CUSP_AT_START = IMPORTED_CUSP_AT_START;
const DATA = IMPORTED_DATA;
const GUESS_SIZE = IMPORTED_GUESS_SIZE;
const MAX_NEWTON_STEPS = IMPORTED_MAX_NEWTON_STEPS;
const REGULAR = IMPORTED_REGULAR;
const END_ROWS = IMPORTED_END_ROWS;
const EVEN_SIZE = IMPORTED_EVEN_SIZE;

/**
 * Where the Newton steps of a cell are tried out at build time (t, whose σ is then known), the
 * midpoint first: a two-point Hermite's error is largest near the middle.
 */
const CHECK_POINTS = [0, -0.5, 0.5];
/**
 * A check point whose first-guess error is at most this fraction of the midpoint's needs no
 * more steps than the midpoint (e ← K e² from a smaller start), so it is not iterated.
 */
const SKIP_BELOW = 0.5;
/**
 * Below this |t| error Newton is taken to be in its quadratic regime (e ← K e², K = |S″/2S′| of
 * order 1 on a resolved cell): the build predicts further steps instead of running them.
 */
const QUADRATIC_REGIME = 1e-3;
/**
 * Share of the tolerance the fixed Newton steps may leave in u (the rest is the speed model's):
 * they must bring t within NEWTON_SHARE · tolerance / r of the root of the cell's polynomial.
 */
const NEWTON_SHARE = 1 / 8;
/** Tightest |t| error the steps are asked for: a few hundred ulps of t ∈ [−1, 1]. */
const NEWTON_TARGET_FLOOR = 1e-13;

/**
 * Newton steps (0 … MAX_NEWTON_STEPS) a query on this cell needs to bring t within `accuracy`,
 * found by running them at CHECK_POINTS, where the answer is known: from the septic guess
 * (`cusp` 0), or from the √σ guess of a cusp at the start (1) or end (2). −1 means "more than
 * allowed".
 */
export function newtonStepsNeeded(
  cell: readonly number[],
  o: number,
  radius: number,
  length: number,
  cusp: number,
  accuracy: number,
): number {
  let needed = 0;
  let middle = 0;
  const guess = o + CELL_GUESS;
  for (let p = 0; p < CHECK_POINTS.length; p++) {
    const exact = CHECK_POINTS[p] as number;
    const target = evaluateS(cell, o + CELL_S, exact);
    const sigma = Math.min(1, Math.max(0, (radius * target) / length));
    let t =
      cusp === 0 ? evaluateGuess(cell, guess, sigma) : cuspGuess(cell, guess, sigma, cusp === 1);
    let steps = 0;
    let error = Math.abs(t - exact);
    if (p === 0) middle = error;
    else if (error <= SKIP_BELOW * middle) continue;
    let rate = 0;
    while (!(error <= accuracy)) {
      if (steps === MAX_NEWTON_STEPS) return -1;
      if (steps === 0 || error > QUADRATIC_REGIME) {
        // A real step; its result gives the rate K of e ← K e² for the steps after it.
        t = newtonStep(cell, o + CELL_S, t, target, cell[o + CELL_NOISE] as number);
        const next = Math.abs(t - exact);
        rate = next / (error * error);
        error = next;
      } else {
        error = 2 * rate * error * error; // predicted, with a factor 2 to spare
      }
      steps++;
    }
    if (steps > needed) needed = steps;
  }
  return needed;
}

/**
 * Inverse of the 4 × 4 matrix [dᵈ/dσᵈ σᵏ at σ = 1] (rows d = 0 … 3, columns k = 4 … 7): it
 * completes a cubic Taylor polynomial at 0 to the two-point septic Hermite interpolant.
 */
const HERMITE_INVERSE: readonly number[] = invert(
  Array.from({ length: 4 }, (_, d) =>
    Array.from({ length: 4 }, (_, j) => {
      let factor = 1;
      for (let i = 0; i < d; i++) factor *= 4 + j - i;
      return factor;
    }),
  ),
).flat();

/**
 * Appends to `out` the monomial coefficients (σ⁰ … σ⁷) of the two-point septic Hermite
 * interpolant on σ ∈ [0, 1] of d = [f(0), f′(0), f″(0), f‴(0), f(1), f′(1), f″(1), f‴(1)]: the
 * cubic Taylor polynomial at 0 plus σ⁴ times the cubic that closes the gaps at 1.
 */
function appendSepticHermite(d: readonly number[], out: number[]): void {
  const c0 = d[0] as number;
  const c1 = d[1] as number;
  const c2 = 0.5 * (d[2] as number);
  const c3 = (d[3] as number) / 6;
  const g0 = (d[4] as number) - (c0 + c1 + c2 + c3);
  const g1 = (d[5] as number) - (c1 + 2 * c2 + 3 * c3);
  const g2 = (d[6] as number) - (2 * c2 + 6 * c3);
  const g3 = (d[7] as number) - 6 * c3;
  const m = HERMITE_INVERSE;
  out.push(
    c0,
    c1,
    c2,
    c3,
    (m[0] as number) * g0 + (m[1] as number) * g1 + (m[2] as number) * g2 + (m[3] as number) * g3,
    (m[4] as number) * g0 + (m[5] as number) * g1 + (m[6] as number) * g2 + (m[7] as number) * g3,
    (m[8] as number) * g0 + (m[9] as number) * g1 + (m[10] as number) * g2 + (m[11] as number) * g3,
    (m[12] as number) * g0 +
      (m[13] as number) * g1 +
      (m[14] as number) * g2 +
      (m[15] as number) * g3,
  );
}
const HERMITE_SCRATCH = zeros(8);

/**
 * Appends the first guess of the cell at cells[o …] (header and S written, `kind` its cusp kind)
 * from its data v (split by parity) and `end` (S′ and S″ at t = ∓1 in [1], [2], [5], [6], as
 * `fit` left them; [0], [3], [4], [7] are filled here), `total` its Gauss sum. Returns the Newton
 * steps a query needs from it (0 … MAX_NEWTON_STEPS), −1 for more (a regular cell is then
 * solved by the bracketed loop, a cusp cell is split), 0 for a cell with a cusp at both ends.
 */
export function appendFirstGuess(
  cells: number[],
  o: number,
  kind: number,
  v: readonly number[],
  end: number[],
  total: number,
  tolerance: number,
): number {
  const radius = cells[o + CELL_RADIUS] as number;
  const length = cells[o + CELL_LENGTH] as number;
  let steps = 0;
  const accuracy = Math.max(NEWTON_TARGET_FLOOR, (NEWTON_SHARE * tolerance) / radius);
  // The guesses invert F(t) = (r/length) S(t) = σ, the very polynomial the queries solve, so
  // they match its end derivatives exactly (F′ = r|P′|/length, F″ = r² d|P′|/du / length, …).
  // S′ = f and S″ = f′ at the ends are data (stored by `fit`); S‴ = f″ from END_ROWS.
  let thirdEven = 0;
  let thirdOdd = 0;
  for (let j = 0; j < EVEN_SIZE; j++) thirdEven += (END_ROWS[j] as number) * (v[j] as number);
  for (let j = EVEN_SIZE; j < DATA; j++) thirdOdd += (END_ROWS[j] as number) * (v[j] as number);
  end[0] = 0;
  end[3] = thirdEven - thirdOdd;
  end[4] = total;
  end[7] = thirdEven + thirdOdd;
  const scale = radius / length;
  const derivatives = HERMITE_SCRATCH;
  if (kind === CUSP_AT_START || kind === CUSP_AT_END) {
    // t as a septic Hermite in w = √σ (w = √(1 − σ) for a cusp at the end, mirrored: G(τ) =
    // 1 − F(1 − τ), t = −t̃), where it is smooth. Near the cusp G = a₂τ² + a₃τ³ + a₄τ⁴ + …
    // (τ = t̃ + 1, aₖ = G⁽ᵏ⁾/k!), so w = √a₂ τ √(1 + (a₃/a₂)τ + (a₄/a₂)τ² + …) and its inverse
    // series is τ = c₁w + c₂w² + c₃w³ + … with c₁ = 1/√a₂, c₂ = −a₃/(2a₂²),
    // c₃ = (5a₃² − 4a₂a₄)/(8a₂^⁷ᐟ²). At w = 1 (σ = w² = 1) the chain rule turns the inverse
    // function's t_σ = 1/G′, t_σσ = −G″/G′³, t_σσσ = (3G″² − G′G‴)/G′⁵ into t_w = 2t_σ,
    // t_ww = 2t_σ + 4t_σσ, t_www = 12t_σσ + 8t_σσσ.
    const atStart = kind === CUSP_AT_START;
    const cusp = atStart ? 0 : 4;
    const other = atStart ? 4 : 0;
    const mirror = atStart ? 1 : -1;
    const a2 = (mirror * scale * (end[cusp + 2] as number)) / 2;
    const a3 = (scale * (end[cusp + 3] as number)) / 6;
    let fourthEven = 0;
    let fourthOdd = 0;
    for (let j = 0; j < EVEN_SIZE; j++) {
      fourthEven += (END_ROWS[DATA + j] as number) * (v[j] as number);
    }
    for (let j = EVEN_SIZE; j < DATA; j++) {
      fourthOdd += (END_ROWS[DATA + j] as number) * (v[j] as number);
    }
    // S⁗ = f‴ at the cusp end: −1 flips the even half's sign.
    const fourth = atStart ? fourthOdd - fourthEven : fourthEven + fourthOdd;
    const a4 = (mirror * scale * fourth) / 24;
    const g1 = scale * (end[other + 1] as number);
    const g2 = mirror * scale * (end[other + 2] as number);
    const g3 = scale * (end[other + 3] as number);
    if (a2 > 0 && g1 > 0) {
      const root = Math.sqrt(a2);
      const g1Cubed = g1 * g1 * g1;
      const tSigma = 1 / g1;
      const tSigma2 = -g2 / g1Cubed;
      const tSigma3 = (3 * g2 * g2 - g1 * g3) / (g1Cubed * g1 * g1);
      derivatives[0] = -1;
      derivatives[1] = 1 / root;
      derivatives[2] = -a3 / (a2 * a2);
      derivatives[3] = (3 * (5 * a3 * a3 - 4 * a2 * a4)) / (4 * a2 * a2 * a2 * root);
      derivatives[4] = 1;
      derivatives[5] = 2 * tSigma;
      derivatives[6] = 2 * tSigma + 4 * tSigma2;
      derivatives[7] = 12 * tSigma2 + 8 * tSigma3;
      appendSepticHermite(derivatives, cells);
      if (!atStart) {
        for (let k = o + CELL_GUESS; k < o + CELL_STRIDE; k++) cells[k] = -(cells[k] as number);
      }
      steps = newtonStepsNeeded(cells, o, radius, length, atStart ? 1 : 2, accuracy);
    } else {
      for (let k = 0; k < GUESS_SIZE; k++) cells.push(0);
      steps = -1;
    }
  }
  if (kind === REGULAR) {
    // t(σ) as the septic Hermite of t = −1, 1 and t′ = 1/F′, t″ = −F″/F′³,
    // t‴ = (3F″² − F′F‴)/F′⁵ at both ends (derivatives of the inverse function).
    for (let e = 0; e < 2; e++) {
      const f1 = scale * (end[4 * e + 1] as number);
      const f2 = scale * (end[4 * e + 2] as number);
      const f3 = scale * (end[4 * e + 3] as number);
      const f1Cubed = f1 * f1 * f1;
      derivatives[4 * e] = e === 0 ? -1 : 1;
      derivatives[4 * e + 1] = 1 / f1;
      derivatives[4 * e + 2] = -f2 / f1Cubed;
      derivatives[4 * e + 3] = (3 * f2 * f2 - f1 * f3) / (f1Cubed * f1 * f1);
    }
    appendSepticHermite(derivatives, cells);
    // The Newton steps per query; a cell needing more than MAX_NEWTON_STEPS is solved by the
    // bracketed loop instead.
    steps = newtonStepsNeeded(cells, o, radius, length, 0, accuracy);
  } else if (kind === CUSP_AT_BOTH) {
    for (let k = 0; k < GUESS_SIZE; k++) cells.push(0);
  }
  return steps;
}
