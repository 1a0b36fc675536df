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
 */
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import { PARAMETER_TOLERANCE, PARAMETRIZATION_TOLERANCE, RELATIVE_SPEED_ZERO } from '../tolerance';
import type { ArcLength, Parameter } from '../units';
import type { Vec3 } from '../vector';
import { gaussLegendreRule } from './gauss-legendre';
import { type Evaluations } from './method-result';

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

// ---------------------------------------------------------------------------------------------
// The speed model on t ∈ [−1, 1], computed once: data d = [f(−1), f′(−1), f(x₁) … f(x₅), f(1),
// f′(1)] (f′ = df/dt) → monomial coefficients of S(t) = ∫₋₁ᵗ f, and the error-estimate row.

/** Gauss–Legendre nodes per cell. */
const NODE_COUNT = 7;
const GAUSS = gaussLegendreRule(NODE_COUNT);
const NODES = GAUSS.nodes;
const GAUSS_WEIGHTS: readonly number[] = Array.from(GAUSS.weights);
const DATA = NODE_COUNT + 4; // node values + value and slope at each end
const DEGREE = DATA; // S has degree DATA (the speed model one less)
/** Where S starts in a cell, after its header. */
const S_OFFSET = 10;
/** Where the first guess t(σ) (or t(w) near a cusp) starts in a cell, after S. */
const GUESS_OFFSET = S_OFFSET + DEGREE + 1;
/** Coefficients of the first guess: a septic Hermite. */
const GUESS_SIZE = 8;

/** Inverse of a small dense matrix by Gauss–Jordan elimination with partial pivoting. */
function invert(matrix: readonly (readonly number[])[]): number[][] {
  const n = matrix.length;
  const a = matrix.map((row, i) => [
    ...row,
    ...Array.from({ length: n }, (_, j) => (i === j ? 1 : 0)),
  ]);
  for (let column = 0; column < n; column++) {
    let pivot = column;
    for (let r = column + 1; r < n; r++) {
      if (Math.abs(a[r]![column]!) > Math.abs(a[pivot]![column]!)) pivot = r;
    }
    [a[column], a[pivot]] = [a[pivot]!, a[column]!];
    const p = a[column]![column]!;
    for (let k = 0; k < 2 * n; k++) a[column]![k]! /= p;
    for (let r = 0; r < n; r++) {
      if (r === column) continue;
      const factor = a[r]![column]!;
      for (let k = 0; k < 2 * n; k++) a[r]![k]! -= factor * a[column]![k]!;
    }
  }
  return a.map((row) => row.slice(n));
}

/**
 * Matrix (rows: coefficients of S, columns: data) of the integral of the polynomial interpolating
 * the data at `conditions` ([t, 0] a value, [t, 1] a slope), with S(−1) = 0.
 */
function integralMatrix(conditions: readonly (readonly [number, number])[]): number[][] {
  const size = conditions.length;
  const vandermonde = conditions.map(([t, order]) =>
    Array.from({ length: size }, (_, k) => (order === 0 ? t ** k : k === 0 ? 0 : k * t ** (k - 1))),
  );
  const inverse = invert(vandermonde);
  const result = Array.from({ length: size + 1 }, () => new Array<number>(size).fill(0));
  for (let k = 0; k < size; k++) {
    for (let j = 0; j < size; j++) {
      result[k + 1]![j]! += inverse[k]![j]! / (k + 1);
      result[0]![j]! -= (inverse[k]![j]! * (-1) ** (k + 1)) / (k + 1);
    }
  }
  return result;
}

const MODEL = integralMatrix([
  [-1, 0],
  [-1, 1],
  ...NODES.map((t) => [t, 0] as const),
  [1, 0],
  [1, 1],
]);

// The Gauss nodes are symmetric about 0, so the data split into parts even and odd under
// t → −t (EVEN_SIZE + ODD_SIZE numbers, `v` below): E = [f(−1) + f(1), f′(−1) − f′(1),
// f(xᵢ) + f(−xᵢ) for the three pairs, f(0)], O = [f(1) − f(−1), f′(1) + f′(−1),
// f(−xᵢ) … as f(xᵢ) − f(−xᵢ)… for xᵢ > 0 in the same pair order]. An even speed model integrates
// to the odd powers of S and an odd one to the even powers, so each coefficient of S but the
// constant needs one half of v: about half the multiplications of the dense product.
const PAIRS = (NODE_COUNT - 1) / 2;
const EVEN_SIZE = PAIRS + 3;
const ODD_SIZE = PAIRS + 2;

/** A row over the data as a row over v = [E, O] (so row · data = row′ · v). */
function splitRow(row: readonly number[]): number[] {
  const out = new Array<number>(EVEN_SIZE + ODD_SIZE).fill(0);
  const last = NODE_COUNT + 2;
  out[0] = 0.5 * ((row[0] as number) + (row[last] as number));
  out[1] = 0.5 * ((row[1] as number) - (row[last + 1] as number));
  out[EVEN_SIZE] = 0.5 * ((row[last] as number) - (row[0] as number));
  out[EVEN_SIZE + 1] = 0.5 * ((row[1] as number) + (row[last + 1] as number));
  for (let i = 0; i < PAIRS; i++) {
    const low = row[2 + i] as number;
    const high = row[2 + NODE_COUNT - 1 - i] as number;
    out[2 + i] = 0.5 * (low + high);
    out[EVEN_SIZE + 2 + i] = 0.5 * (high - low);
  }
  out[EVEN_SIZE - 1] = row[2 + PAIRS] as number;
  return out;
}

/** The largest entry of `row` in [from, to), for the parity checks below. */
const largest = (row: readonly number[], from: number, to: number): number =>
  Math.max(...row.slice(from, to).map(Math.abs));

/**
 * S's coefficients as products with v: coefficient k uses v[MODEL_FROM[k] … MODEL_TO[k]) of row k
 * of MODEL_SPLIT (odd k the even half, even k ≥ 2 the odd half, k = 0 both).
 */
const MODEL_SPLIT: readonly number[] = MODEL.flatMap(splitRow);
const MODEL_FROM = MODEL.map((_, k) => (k % 2 === 1 || k === 0 ? 0 : EVEN_SIZE));
const MODEL_TO = MODEL.map((_, k) => (k % 2 === 1 ? EVEN_SIZE : EVEN_SIZE + ODD_SIZE));

/**
 * The error estimate's rows over v (see `fit`): the gap S_model − S_values-only at t = 0 is
 * A = Aₑ + Aₒ; at t = ±½ it is A ± Bₑ + Bₒ; the model's speed at 0 is pₑ(0) and at ±½ it is
 * pₑ(½) ± pₒ(½) (subscripts: the half of v a row uses). Rows in the order Aₑ, Bₑ, pₑ(0), pₑ(½)
 * (EVEN_SIZE each), then Aₒ, Bₒ, pₒ(½) (ODD_SIZE each).
 */
const ESTIMATE_ROWS = (() => {
  const valuesOnly = integralMatrix([[-1, 0], ...NODES.map((t) => [t, 0] as const), [1, 0]]);
  const valueColumns = [0, ...NODES.map((_, i) => 2 + i), NODE_COUNT + 2];
  /** Rows over the data of the gap and of the model's speed at t. */
  const at = (t: number) => {
    const gap = new Array<number>(DATA).fill(0);
    const slope = new Array<number>(DATA).fill(0);
    MODEL.forEach((row, k) => {
      row.forEach((value, j) => {
        gap[j]! += value * t ** k;
        if (k > 0) slope[j]! += k * value * t ** (k - 1);
      });
    });
    valuesOnly.forEach((row, k) => {
      valueColumns.forEach((column, i) => (gap[column]! -= row[i]! * t ** k));
    });
    return { gap: splitRow(gap), speed: splitRow(slope) };
  };
  const zero = at(0);
  const half = at(0.5);
  const minusHalf = at(-0.5);
  const even = (row: readonly number[]) => row.slice(0, EVEN_SIZE);
  const odd = (row: readonly number[]) => row.slice(EVEN_SIZE);
  const minus = (x: readonly number[], y: readonly number[]) => x.map((v, i) => v - y[i]!);
  const rows = [
    even(zero.gap),
    minus(even(half.gap), even(zero.gap)),
    even(zero.speed),
    even(half.speed),
    odd(zero.gap),
    minus(odd(half.gap), odd(zero.gap)),
    odd(half.speed),
  ];
  // The structure used: p(0) has no odd part, and at −½ the even halves change sign.
  const scale = largest(zero.gap.concat(half.gap, half.speed), 0, 3 * DATA);
  const mismatch = Math.max(
    largest(zero.speed, EVEN_SIZE, DATA) / scale,
    largest(minus(minus(even(zero.gap), rows[1]!), even(minusHalf.gap)), 0, EVEN_SIZE) / scale,
    largest(minus(odd(half.gap), odd(minusHalf.gap)), 0, ODD_SIZE) / scale,
    largest(minus(even(half.speed), even(minusHalf.speed)), 0, EVEN_SIZE) / scale,
    largest(
      odd(half.speed).map((v, i) => v + odd(minusHalf.speed)[i]!),
      0,
      ODD_SIZE,
    ) / scale,
  );
  if (!(mismatch < 1e-12)) throw new Error(`speed model lost its symmetry (${mismatch})`);
  return rows.flat();
})();
(() => {
  // The halves MODEL_FROM/TO skip must be zero.
  const scale = largest(MODEL_SPLIT, 0, MODEL_SPLIT.length);
  let skipped = 0;
  MODEL.forEach((_, k) => {
    const row = MODEL_SPLIT.slice(k * DATA, (k + 1) * DATA);
    skipped = Math.max(skipped, largest(row, 0, MODEL_FROM[k]!), largest(row, MODEL_TO[k]!, DATA));
  });
  if (!(skipped < 1e-12 * scale)) throw new Error(`speed model lost its parity (${skipped})`);
})();
/**
 * The model's f″ and f‴ (f = S′, the speed in t) at t = 1 as rows over v, even half then odd
 * half (END_ROWS[0 … DATA) for f″, [DATA … 2·DATA) for f‴). At t = −1 the even half of f″ and the
 * odd half of f‴ keep their sign and the others flip. Together with the data (f and f′ at the
 * ends are data), they give S′, S″, S‴ and S⁗ at both ends without evaluating S.
 */
const END_ROWS = (() => {
  const derivativeAt = (t: number, order: number) =>
    splitRow(
      Array.from({ length: DATA }, (_, j) =>
        MODEL.reduce((sum, row, k) => {
          if (k < order + 1) return sum;
          let factor = 1;
          for (let i = 0; i < order + 1; i++) factor *= k - i;
          return sum + factor * row[j]! * t ** (k - order - 1);
        }, 0),
      ),
    );
  const second = derivativeAt(1, 2);
  const third = derivativeAt(1, 3);
  const check = (at1: readonly number[], atMinus1: readonly number[], evenSign: number) =>
    Math.max(
      ...at1.map((v, i) => Math.abs((i < EVEN_SIZE ? evenSign : -evenSign) * v - atMinus1[i]!)),
    ) / largest(at1, 0, DATA);
  const mismatch = Math.max(
    check(second, derivativeAt(-1, 2), 1),
    check(third, derivativeAt(-1, 3), -1),
  );
  if (!(mismatch < 1e-12)) throw new Error(`speed model lost its symmetry (${mismatch})`);
  return [...second, ...third];
})();
/**
 * A failing cell whose end speeds differ by more than this factor is cut unequally: speed falling
 * towards one end (a sharp turn, a near-cusp) puts the difficulty there, and equal parts would
 * refine the smooth side too.
 */
const LEAN_RATIO = 4;
/** Where such a cell is cut: this fraction of its width from its slow end. */
const LEAN_SPLIT = 1 / 3;
/** Cells per piece between breakpoints to start from (a smooth cubic needs about 4). */
const INITIAL_CELLS = 4;
/** A cell is accepted when the estimate is at most this many times the tolerance. */
const ACCEPT_FACTOR = 3;
/**
 * A hard budget for one build, so that no curve can make the refinement run away (it has only
 * been reached by curves whose speed vanishes to rounding without a clean cusp); past it cells
 * are kept as they are and the error bound is not guaranteed there.
 */
const MAX_BUILD_EVALUATIONS = 20_000;
/** Most equal parts a failing cell is split into (more wastes tests near a local feature). */
const MAX_PARTS = 4;
/** Order in h of the estimate (the values-only model's error), used to predict the split. */
const ESTIMATE_ORDER = NODE_COUNT + 2;
/**
 * A failing cell is split into n parts when its estimate over the threshold is at most
 * PART_LIMITS[n − 2] (n = 2, 3; beyond: MAX_PARTS): parts of width h/n bring it down by
 * n^ESTIMATE_ORDER, with a 1.25 margin on n.
 */
const PART_LIMITS = [2, 3].map((n) => (n / 1.25) ** ESTIMATE_ORDER);

// Build scratch, shared: a build runs to completion without re-entering itself. Plain arrays of
// doubles throughout, so the polynomial helpers see one element kind (typed arrays and arrays
// mixed would make them polymorphic).
function zeros(length: number): number[] {
  return new Array<number>(length).fill(0.5).fill(0);
}
let PIECE_SCRATCH = zeros(16 * NODE_COUNT);
/** Node speeds per subdivision depth: a cell's samples live until its refine returns. */
const SPEEDS_AT_DEPTH: number[][] = [];
/** The data of the cell being fitted, split by parity (see EVEN_SIZE). */
const V_SCRATCH = zeros(DATA);
/** S and its first three derivatives (in t) at t = −1, then at t = 1. */
const END_SCRATCH = zeros(8);

const CELL_STRIDE = GUESS_OFFSET + GUESS_SIZE; // header, S, guess: layout in Builder

// Cell kinds.
const REGULAR = 0;
const CUSP_AT_START = 1;
const CUSP_AT_END = 2;
const CUSP_AT_BOTH = 3;
/** Monomial coefficients of ((1 + t)/2)^DEGREE. */
const END_PIN: readonly number[] = Array.from({ length: DEGREE + 1 }, (_, k) => {
  let binomial = 1;
  for (let i = 0; i < k; i++) binomial = (binomial * (DEGREE - i)) / (i + 1);
  return binomial / 2 ** DEGREE;
});
/** A regular cell whose septic guess is too rough for a few Newton steps. */
const ITERATE = 4;
const MAX_NEWTON_STEPS = 4;

/** t from the septic Hermite in w of a cell with a cusp at its start (or, mirrored, its end). */
const cuspGuess = (guess: readonly number[], o: number, sigma: number, atStart: boolean): number =>
  evaluateGuess(guess, o, Math.sqrt(atStart ? sigma : 1 - sigma));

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
function newtonStepsNeeded(
  cell: readonly number[],
  o: number,
  radius: number,
  length: number,
  cusp: number,
  accuracy: number,
): number {
  let needed = 0;
  let middle = 0;
  const guess = o + GUESS_OFFSET;
  for (let p = 0; p < CHECK_POINTS.length; p++) {
    const exact = CHECK_POINTS[p] as number;
    const target = evaluateS(cell, o + S_OFFSET, exact);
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
        t = newtonStep(cell, o + S_OFFSET, t, target, cell[o + 9] as number);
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

interface Node {
  readonly u: number;
  readonly speed: number;
  /** P′ · P″ = |P′| d|P′|/du. */
  readonly rate: number;
  /** |P″|, the one-sided speed slope at a cusp. */
  readonly bend: number;
}

/** The one-sided node at u: at a breakpoint a cell's end takes the derivative from the left. */
function nodeAt(curve: Curve, u: number, fromLeft: boolean, width: number): Node {
  // Piecewise curves return the derivative of the segment that starts at a breakpoint. For the
  // left limit evaluate a hair inside (δ = 2⁻³⁶ of the cell) and step back with P″: error O(δ²).
  const delta = fromLeft ? width * 1.4551915228366852e-11 : 0;
  const d1 = curve.firstDerivative(u - delta);
  const d2 = curve.secondDerivative(u - delta);
  const x = d1[0] + delta * d2[0];
  const y = d1[1] + delta * d2[1];
  const z = d1[2] + delta * d2[2];
  return {
    u,
    speed: Math.sqrt(x * x + y * y + z * z),
    rate: x * d2[0] + y * d2[1] + z * d2[2],
    bend: Math.sqrt(d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2]),
  };
}

/**
 * S(t) for the degree-11 polynomial at c[o …] by Estrin's scheme (Knuth, TAOCP vol. 2, §4.6.4):
 * pairs a + b·t combined with t², t⁴, t⁸, a dependency chain of about 8 operations where Horner's
 * has 22 (JavaScript has no fused multiply–add). Rounding: like Horner's, a few ulps of Σ|cₖ|.
 */
function evaluateS(c: readonly number[], o: number, t: number): number {
  const t2 = t * t;
  const t4 = t2 * t2;
  const low =
    (c[o] as number) +
    (c[o + 1] as number) * t +
    t2 * ((c[o + 2] as number) + (c[o + 3] as number) * t);
  const middle =
    (c[o + 4] as number) +
    (c[o + 5] as number) * t +
    t2 * ((c[o + 6] as number) + (c[o + 7] as number) * t);
  const high =
    (c[o + 8] as number) +
    (c[o + 9] as number) * t +
    t2 * ((c[o + 10] as number) + (c[o + 11] as number) * t);
  return low + t4 * (middle + t4 * high);
}

/**
 * One Newton step on S(t) = target for the degree-11 polynomial S at c[o …]: S and S′ (whose
 * coefficients (k + 1)·cₖ₊₁ are formed on the way, off the dependency chain) by Estrin's scheme.
 * Returns t unchanged when S′ ≤ 0 or the residual is within `noise` (S's rounding level): at a
 * cusp S′ → 0 as well, and the quotient of two rounding errors would throw t anywhere.
 */
function newtonStep(
  c: readonly number[],
  o: number,
  t: number,
  target: number,
  noise: number,
): number {
  const t2 = t * t;
  const t4 = t2 * t2;
  const c1 = c[o + 1] as number;
  const c2 = c[o + 2] as number;
  const c3 = c[o + 3] as number;
  const c4 = c[o + 4] as number;
  const c5 = c[o + 5] as number;
  const c6 = c[o + 6] as number;
  const c7 = c[o + 7] as number;
  const c8 = c[o + 8] as number;
  const c9 = c[o + 9] as number;
  const c10 = c[o + 10] as number;
  const c11 = c[o + 11] as number;
  const value =
    (c[o] as number) +
    c1 * t +
    t2 * (c2 + c3 * t) +
    t4 * (c4 + c5 * t + t2 * (c6 + c7 * t) + t4 * (c8 + c9 * t + t2 * (c10 + c11 * t)));
  const slope =
    c1 +
    2 * c2 * t +
    t2 * (3 * c3 + 4 * c4 * t) +
    t4 *
      (5 * c5 +
        6 * c6 * t +
        t2 * (7 * c7 + 8 * c8 * t) +
        t4 * (9 * c9 + 10 * c10 * t + t2 * (11 * c11)));
  const residual = value - target;
  return slope > 0 && Math.abs(residual) > noise ? t - residual / slope : t;
}

/** The septic first guess at c[o …] by Estrin's scheme (see `evaluateS`). */
function evaluateGuess(c: readonly number[], o: number, x: number): number {
  const x2 = x * x;
  return (
    (c[o] as number) +
    (c[o + 1] as number) * x +
    x2 * ((c[o + 2] as number) + (c[o + 3] as number) * x) +
    x2 *
      x2 *
      ((c[o + 4] as number) +
        (c[o + 5] as number) * x +
        x2 * ((c[o + 6] as number) + (c[o + 7] as number) * x))
  );
}
if (DEGREE !== 11 || GUESS_SIZE !== 8) throw new Error('evaluateS and evaluateGuess assume these');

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
  const builder = new Builder(curve, tolerance, options.maxDepth ?? 40);
  builder.run();
  return new CellTable(curve, tolerance, builder.cells, {
    points: 0,
    firstDerivatives: builder.firstDerivatives,
    secondDerivatives: builder.secondDerivatives,
  });
}

/**
 * The adaptive build. A class rather than closures: its methods exist once, so a build allocates
 * only its data (this matters: three.js builds its table in a few microseconds).
 */
class Builder {
  firstDerivatives = 0;
  secondDerivatives = 0;
  zeroSpeed = 0;
  // Accepted cells in order of u. Layout per cell (CELL_STRIDE numbers):
  // [0] a, [1] b, [2] s₀ (filled by CellTable), [3] length, [4] 1/length, [5] midpoint m,
  // [6] radius r, [7] kind, [8] Newton steps, [9] rounding level of S (16 ε Σ|Sₖ|), [10…21] S
  // coefficients (degree 11), [22…29] the septic guess t(σ) (or t(w) next to a cusp).
  /**
   * The accepted cells, then (appended by CellTable) the start lengths and the index. A plain
   * array of doubles: V8 allocates it on the JS heap, where a Float64Array of this size would
   * need an off-heap backing store (measured: a fifth of a build).
   */
  readonly cells: number[] = [];

  constructor(
    private readonly curve: Curve,
    private readonly tolerance: number,
    private readonly maxDepth: number,
  ) {
    this.threshold = ACCEPT_FACTOR * tolerance;
  }

  /** The Gauss sum Σ wᵢ f(xᵢ) of the cell `fit` last saw (its length over r). */
  private gaussSum = 0;

  /** The largest accepted estimate (see the file comment). */
  private readonly threshold: number;

  run(): void {
    // First pass: every piece between breakpoints cut into INITIAL_CELLS equal cells (half as
    // many for piecewise curves), their boundary nodes taken and the cells sampled: the Gauss
    // lengths set the speed scale. A cell whose end nodes point to a cusp inside is not sampled
    // whole (it is cut at the cusp first; its trapezoid length stands in for the scale).
    const breakpoints = this.curve.breakpoints;
    const pieceCount = breakpoints.length - 1;
    const perPiece = pieceCount <= 1 ? INITIAL_CELLS : INITIAL_CELLS / 2;
    const count = Math.max(pieceCount, 0) * perPiece;
    if (PIECE_SCRATCH.length < NODE_COUNT * count) {
      PIECE_SCRATCH = zeros(2 * NODE_COUNT * count);
    }
    const nodes: Node[] = [];
    let estimate = 0;
    for (let i = 0; i < pieceCount; i++) {
      const a = breakpoints[i] as number;
      const b = breakpoints[i + 1] as number;
      if (!(b > a)) continue;
      let start = this.node(a, false, 0);
      nodes.push(start);
      for (let k = 0; k < perPiece; k++) {
        const end =
          k + 1 === perPiece
            ? this.node(b, true, (b - a) / perPiece)
            : this.node(a + ((b - a) * (k + 1)) / perPiece, false, 0);
        nodes.push(end);
        const from = NODE_COUNT * (i * perPiece + k);
        if (cuspPlausible(start, end)) {
          estimate += 0.5 * (end.u - start.u) * (start.speed + end.speed);
          // Not sampled: marked as moving for `stationary`.
          for (let j = 0; j < NODE_COUNT; j++) PIECE_SCRATCH[from + j] = Infinity;
        } else {
          estimate += this.sample(start.u, end.u, PIECE_SCRATCH, from);
        }
        start = end;
      }
    }
    this.zeroSpeed = RELATIVE_SPEED_ZERO * estimate;
    let n = 0;
    for (let i = 0; i < pieceCount; i++) {
      const a = breakpoints[i] as number;
      const b = breakpoints[i + 1] as number;
      if (!(b > a)) continue;
      if (this.stationary(nodes, n, i * perPiece, perPiece)) {
        // No length to map: no cell, so s(u) stands still across it and u(s) steps over it.
        n += perPiece + 1;
        continue;
      }
      for (let k = 0; k < perPiece; k++) {
        const start = nodes[n] as Node;
        const end = nodes[n + 1] as Node;
        n++;
        const speeds = this.speeds(0);
        if (cuspPlausible(start, end)) {
          const cusp = this.locateSpeedMinimum(start, end);
          if (cusp !== null) {
            this.splitAt(start, end, cusp, 0);
          } else {
            this.sample(start.u, end.u, speeds);
            this.refine(start, end, 0, true);
          }
          continue;
        }
        const from = NODE_COUNT * (i * perPiece + k);
        for (let j = 0; j < NODE_COUNT; j++) speeds[j] = PIECE_SCRATCH[from + j] as number;
        this.refine(start, end, 0, false);
      }
      n++;
    }
  }

  /**
   * Whether the piece whose first-pass cells start at nodes[n] and PIECE_SCRATCH cell `cell` stands
   * still: |P′| ≤ zeroSpeed at every boundary node and every sampled Gauss node of its cells
   * (4 · 7 + 5 or 2 · 7 + 3 points; a stationary piece has P′ · P″ = 0, never looks like a cusp
   * and is sampled whole). |P′|² of a polynomial piece of degree ≤ 8 vanishing at that many
   * points is ≡ 0. A moving piece taken for stationary (speed ≲ 1e-12 · L at every sample, or a
   * curve not polynomial) loses its own length, of order zeroSpeed · (its width).
   */
  private stationary(nodes: readonly Node[], n: number, cell: number, cells: number): boolean {
    const zero = this.zeroSpeed;
    for (let k = 0; k <= cells; k++) if ((nodes[n + k] as Node).speed > zero) return false;
    for (let j = NODE_COUNT * cell, end = NODE_COUNT * (cell + cells); j < end; j++) {
      if ((PIECE_SCRATCH[j] as number) > zero) return false;
    }
    return true;
  }

  /** Cut [a, b] at the cusp u = c and refine both sides (at `depth` + 1). */
  private splitAt(a: Node, b: Node, c: number, depth: number): void {
    const middle = this.node(c, false, 0);
    this.sample(a.u, middle.u, this.speeds(depth + 1));
    this.refine(a, middle, depth + 1, true);
    this.sample(middle.u, b.u, this.speeds(depth + 1));
    this.refine(middle, b, depth + 1, true);
  }

  private speeds(depth: number): number[] {
    let buffer = SPEEDS_AT_DEPTH[depth];
    if (buffer === undefined) {
      buffer = zeros(NODE_COUNT);
      SPEEDS_AT_DEPTH[depth] = buffer;
    }
    return buffer;
  }

  private node(u: number, fromLeft: boolean, width: number): Node {
    this.firstDerivatives += 1;
    this.secondDerivatives += 1;
    return nodeAt(this.curve, u, fromLeft, width);
  }

  /** The Gauss node speeds of [a, b] into `out`; returns the Gauss length. */
  private sample(a: number, b: number, out: number[], offset = 0): number {
    const middle = 0.5 * (a + b);
    const radius = 0.5 * (b - a);
    const weights = GAUSS.weights;
    let sum = 0;
    for (let i = 0; i < NODE_COUNT; i++) {
      const d = this.curve.firstDerivative(middle + radius * (NODES[i] as number));
      const v = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      out[offset + i] = v;
      sum += (weights[i] as number) * v;
    }
    this.firstDerivatives += NODE_COUNT;
    return radius * sum;
  }

  /** Fills v (the data of [a, b] split by parity) into V_SCRATCH; returns the u-error estimate. */
  private fit(a: Node, b: Node, speeds: number[]): number {
    const v = V_SCRATCH;
    const zeroSpeed = this.zeroSpeed;
    const radius = 0.5 * (b.u - a.u);
    const startSlope = radius * (a.speed > zeroSpeed ? a.rate / a.speed : a.bend);
    const endSlope = radius * (b.speed > zeroSpeed ? b.rate / b.speed : -b.bend);
    v[0] = a.speed + b.speed;
    v[1] = startSlope - endSlope;
    v[EVEN_SIZE] = b.speed - a.speed;
    v[EVEN_SIZE + 1] = endSlope + startSlope;
    for (let i = 0; i < PAIRS; i++) {
      const low = speeds[i] as number;
      const high = speeds[NODE_COUNT - 1 - i] as number;
      v[2 + i] = low + high;
      v[EVEN_SIZE + 2 + i] = high - low;
    }
    v[EVEN_SIZE - 1] = speeds[PAIRS] as number;
    const end = END_SCRATCH;
    end[1] = a.speed;
    end[2] = startSlope;
    end[5] = b.speed;
    end[6] = endSlope;
    // The gap·r (a length) at t = −½, 0, ½, over the model's speed there (so in u).
    const rows = ESTIMATE_ROWS;
    let gapEven = 0;
    let stepEven = 0;
    let speedZero = 0;
    let speedEven = 0;
    for (let j = 0; j < EVEN_SIZE; j++) {
      const x = v[j] as number;
      gapEven += (rows[j] as number) * x;
      stepEven += (rows[EVEN_SIZE + j] as number) * x;
      speedZero += (rows[2 * EVEN_SIZE + j] as number) * x;
      speedEven += (rows[3 * EVEN_SIZE + j] as number) * x;
    }
    let gapOdd = 0;
    let stepOdd = 0;
    let speedOdd = 0;
    for (let j = 0, o = 4 * EVEN_SIZE; j < ODD_SIZE; j++) {
      const x = v[EVEN_SIZE + j] as number;
      gapOdd += (rows[o + j] as number) * x;
      stepOdd += (rows[o + ODD_SIZE + j] as number) * x;
      speedOdd += (rows[o + 2 * ODD_SIZE + j] as number) * x;
    }
    const gapZero = gapEven + gapOdd;
    const gapPlus = gapZero + stepEven + stepOdd;
    const gapMinus = gapZero - stepEven + stepOdd;
    const speedPlus = speedEven + speedOdd;
    const speedMinus = speedEven - speedOdd;
    let gauss = (GAUSS_WEIGHTS[PAIRS] as number) * (v[EVEN_SIZE - 1] as number);
    for (let i = 0; i < PAIRS; i++) gauss += (GAUSS_WEIGHTS[i] as number) * (v[2 + i] as number);
    this.gaussSum = gauss;
    const r = Math.abs(radius);
    let error = speedZero > zeroSpeed ? Math.abs(gapZero * r) / speedZero : Infinity;
    const plus = speedPlus > zeroSpeed ? Math.abs(gapPlus * r) / speedPlus : Infinity;
    const minus = speedMinus > zeroSpeed ? Math.abs(gapMinus * r) / speedMinus : Infinity;
    if (!(plus <= error)) error = plus;
    if (!(minus <= error)) error = minus;
    return error;
  }

  /**
   * Store [a, b] as a cell, unless (without `force`) its first guess is too rough for a few
   * Newton steps: then false, and the caller splits it (smaller cells have better guesses).
   */
  private accept(a: Node, b: Node, force: boolean): boolean {
    const zeroSpeed = this.zeroSpeed;
    const radius = 0.5 * (b.u - a.u);
    const v = V_SCRATCH;
    // ∫₋₁¹ S′ = S(1): the model is of degree < 2·NODE_COUNT and interpolates the node speeds, so
    // its integral is exactly the Gauss sum, which (positive weights) rounds better than ΣSₖ.
    const total = this.gaussSum;
    const length = radius * total;
    if (!(length > 0)) return true; // a stationary piece has no arc length to map
    // The cell is written in place (header, S, guess; kind and steps filled in below) and cut
    // off again if it is refused.
    const cells = this.cells;
    const o = cells.length;
    cells.push(a.u, b.u, 0, length, 1 / length, 0.5 * (a.u + b.u), radius, 0, 0, 0);
    let magnitude = 0;
    for (let k = 0; k <= DEGREE; k++) {
      let c = 0;
      const row = k * DATA;
      for (let j = MODEL_FROM[k] as number, to = MODEL_TO[k] as number; j < to; j++) {
        c += (MODEL_SPLIT[row + j] as number) * (v[j] as number);
      }
      cells.push(c);
    }
    // Pin the ends exactly: S(−1) = 0 and S(1) = the Gauss sum (the matrix product leaves both off
    // by its rounding, ~1e-14 relative, which at a cusp, where S′ → 0 too, would send a Newton
    // step anywhere). ((1 + t)/2)¹¹ carries the second fix: 0 with ten derivatives at −1, 1 at 1.
    let atStart = 0;
    let atEnd = 0;
    for (let k = 0; k <= DEGREE; k++) {
      const c = cells[o + S_OFFSET + k] as number;
      atStart += k % 2 === 0 ? c : -c;
      atEnd += c;
    }
    const gap = total - (atEnd - atStart);
    cells[o + S_OFFSET] = (cells[o + S_OFFSET] as number) - atStart;
    for (let k = 0; k <= DEGREE; k++) {
      const c = (cells[o + S_OFFSET + k] as number) + gap * (END_PIN[k] as number);
      cells[o + S_OFFSET + k] = c;
      magnitude += Math.abs(c);
    }
    cells[o + 9] = 16 * Number.EPSILON * magnitude;
    const startCusp = !(a.speed > zeroSpeed);
    const endCusp = !(b.speed > zeroSpeed);
    let kind = startCusp
      ? endCusp
        ? CUSP_AT_BOTH
        : CUSP_AT_START
      : endCusp
        ? CUSP_AT_END
        : REGULAR;
    let steps = 0;
    const accuracy = Math.max(NEWTON_TARGET_FLOOR, (NEWTON_SHARE * this.tolerance) / radius);
    // The guesses invert F(t) = (r/length) S(t) = σ, the very polynomial the queries solve, so
    // they match its end derivatives exactly (F′ = r|P′|/length, F″ = r² d|P′|/du / length, …).
    // S′ = f and S″ = f′ at the ends are data (stored by `fit`); S‴ = f″ from END_ROWS.
    const end = END_SCRATCH;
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
          for (let k = o + GUESS_OFFSET; k < o + CELL_STRIDE; k++) cells[k] = -(cells[k] as number);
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
      if (steps < 0) kind = ITERATE;
    } else if (kind === CUSP_AT_BOTH) {
      for (let k = 0; k < GUESS_SIZE; k++) cells.push(0);
    }
    if (
      !force &&
      (kind === ITERATE || ((kind === CUSP_AT_START || kind === CUSP_AT_END) && steps < 0))
    ) {
      cells.length = o;
      return false;
    }
    cells[o + 7] = kind;
    cells[o + 8] = steps;
    return true;
  }

  /** Fit [a, b] from the samples in `speeds(depth)`; accept it or split it and recurse. */
  private refine(a: Node, b: Node, depth: number, searched: boolean): void {
    const error = this.fit(a, b, this.speeds(depth));
    if (
      error <= this.threshold ||
      depth >= this.maxDepth ||
      this.firstDerivatives >= MAX_BUILD_EVALUATIONS
    ) {
      const force = depth >= this.maxDepth || this.firstDerivatives >= MAX_BUILD_EVALUATIONS;
      if (this.accept(a, b, force)) return;
    }
    if (!searched && cuspPlausible(a, b)) {
      const cusp = this.locateSpeedMinimum(a, b);
      if (cusp !== null) {
        this.splitAt(a, b, cusp, depth);
        return;
      }
    }
    // Speed falling steeply to one end: cut a third off that end (graded towards it, like a
    // geometric mesh), where equal parts would also refine the smooth side.
    const slowStart = a.speed * LEAN_RATIO < b.speed;
    if (slowStart || b.speed * LEAN_RATIO < a.speed) {
      const split = slowStart ? a.u + LEAN_SPLIT * (b.u - a.u) : b.u - LEAN_SPLIT * (b.u - a.u);
      const c = this.node(split, false, 0);
      this.sample(a.u, c.u, this.speeds(depth + 1));
      this.refine(a, c, depth + 1, searched);
      this.sample(c.u, b.u, this.speeds(depth + 1));
      this.refine(c, b, depth + 1, searched);
      return;
    }
    // The estimate shrinks like h^ESTIMATE_ORDER: split into as many parts as that predicts.
    const excess = error / this.threshold;
    const parts =
      excess <= (PART_LIMITS[0] as number)
        ? 2
        : excess <= (PART_LIMITS[1] as number)
          ? 3
          : excess < Infinity
            ? MAX_PARTS
            : 2;
    let start = a;
    for (let k = 1; k <= parts; k++) {
      const end = k === parts ? b : this.node(a.u + ((b.u - a.u) * k) / parts, false, 0);
      this.sample(start.u, end.u, this.speeds(depth + 1));
      this.refine(start, end, depth + 1, searched);
      start = end;
    }
  }

  /**
   * Where |P′| reaches ~0 inside (a, b), or null; called where `cuspPlausible`. Starts where
   * the speed's tangent lines meet.
   */
  private locateSpeedMinimum(a: Node, b: Node): number | null {
    const meet = tangentsMeet(a, b);
    let lo = a.u;
    let hi = b.u;
    let u = meet > lo && meet < hi ? meet : 0.5 * (lo + hi);
    for (let iteration = 0; iteration < 60; iteration++) {
      const d1 = this.curve.firstDerivative(u);
      const d2 = this.curve.secondDerivative(u);
      this.firstDerivatives += 1;
      this.secondDerivatives += 1;
      const rate = d1[0] * d2[0] + d1[1] * d2[1] + d1[2] * d2[2];
      const bend = d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2];
      if (Math.sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]) <= this.zeroSpeed) break;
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
}

/** Where the tangent lines of the speed at a and b meet (in u). */
function tangentsMeet(a: Node, b: Node): number {
  const slopeA = a.rate / a.speed;
  const slopeB = b.rate / b.speed;
  return (b.speed - a.speed + slopeA * a.u - slopeB * b.u) / (slopeA - slopeB);
}

/**
 * Whether |P′| may reach ~0 inside (a, b): the speed falls at a and rises at b, and its tangent
 * lines there meet (a lower bound of a convex speed profile) near 0. Only then is the search for
 * a cusp worth its evaluations.
 */
function cuspPlausible(a: Node, b: Node): boolean {
  if (!(a.rate < 0 && b.rate > 0)) return false;
  const bound = a.speed + (a.rate / a.speed) * (tangentsMeet(a, b) - a.u);
  return bound < 0.1 * Math.max(a.speed, b.speed);
}

/** Buckets of the uniform index over [0, L] per cell. */
const BUCKETS_PER_CELL = 4;

/**
 * The built table and its queries (see the file comment). Immutable once constructed. One
 * array of doubles holds it all: the cells (CELL_STRIDE numbers each, layout in Builder), then
 * the cell start lengths s₀ … s_count (s_count = L), then the uniform index (the cell of
 * s = k·L/B for k = 0 … B).
 */
class CellTable implements ArcLengthParametrization {
  readonly length: ArcLength;
  readonly cells: number;
  readonly cuspCells: number;
  private readonly table: readonly number[];
  /** Where the start lengths begin in `table`. */
  private readonly starts: number;
  /** Where the index begins in `table`. */
  private readonly index: number;
  private readonly bucketScale: number;

  /** Takes the build's cells (`table`) and appends the start lengths and the index to them. */
  constructor(
    readonly curve: Curve,
    readonly tolerance: number,
    table: number[],
    readonly evaluations: Evaluations,
  ) {
    const count = table.length / CELL_STRIDE;
    // Uniform index over [0, L]: bucket k holds the cell containing s = k·L/B, so a query walks
    // at most a step or two forward from it. B = 4 × cells keeps the walk short for any spacing.
    const buckets = Math.max(1, BUCKETS_PER_CELL * count);
    const starts = count * CELL_STRIDE;
    const index = starts + count + 1;
    let cuspCells = 0;
    let total = 0;
    for (let i = 0; i < count; i++) {
      const o = i * CELL_STRIDE;
      table[o + 2] = total;
      table.push(total);
      total += table[o + 3] as number;
      if (table[o + 7] !== REGULAR && table[o + 7] !== ITERATE) cuspCells++;
    }
    table.push(total);
    for (let k = 0, i = 0; k <= buckets; k++) {
      const s = (k * total) / buckets;
      while (i < count - 1 && s >= (table[starts + i + 1] as number)) i++;
      table.push(i);
    }
    this.cells = count;
    this.length = total as ArcLength;
    this.cuspCells = cuspCells;
    this.table = table;
    this.starts = starts;
    this.index = index;
    this.bucketScale = total > 0 ? buckets / total : 0;
    Object.freeze(this);
  }

  arcLengthAt(u: Parameter): ArcLength {
    requireFinite(u, 'u');
    const { table, starts, cells: count } = this;
    if (count === 0) return 0 as ArcLength;
    const v = u < 0 ? 0 : u > 1 ? 1 : u;
    let lo = 0;
    let hi = count - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if ((table[mid * CELL_STRIDE] as number) <= v) lo = mid;
      else hi = mid - 1;
    }
    const o = lo * CELL_STRIDE;
    if (v >= (table[o + 1] as number)) return table[starts + lo + 1] as ArcLength;
    if (v <= (table[o] as number)) return table[starts + lo] as ArcLength;
    const radius = table[o + 6] as number;
    const t = (v - (table[o + 5] as number)) / radius;
    // Clamped to the cell's own range, so rounding in S cannot step outside its neighbours'.
    const start = table[starts + lo] as number;
    const value = start + radius * evaluateS(table, o + S_OFFSET, t);
    const end = table[starts + lo + 1] as number;
    return (value < start ? start : value > end ? end : value) as ArcLength;
  }

  parameterAtArcLength(s: ArcLength): Parameter {
    return this.parameterAt(requireFinite(s, 's')) as Parameter;
  }

  pointAtArcLength(s: ArcLength): Vec3 {
    return this.curve.point(this.parameterAt(requireFinite(s, 's')));
  }

  private parameterAt(s: number): number {
    const total = this.length;
    if (!(total > 0)) return 0;
    const { table, starts } = this;
    const last = this.cells - 1;
    // The ends exactly: s ≤ 0 is the curve's first u, s ≥ L its last.
    if (!(s < total)) return table[(this.cells - 1) * CELL_STRIDE + 1] as number;
    const x = s < 0 ? 0 : s;
    let i = (table[this.index + ((x * this.bucketScale) | 0)] as number) | 0;
    while (i < last && x >= (table[starts + i + 1] as number)) i++;
    const o = i * CELL_STRIDE;
    const offset = x - (table[o + 2] as number);
    const sigma = offset * (table[o + 4] as number);
    const radius = table[o + 6] as number;
    const target = offset / radius; // solve S(t) = target
    const kind = table[o + 7] as number;
    const noise = table[o + 9] as number;
    let t: number;
    if (kind === REGULAR) {
      t = evaluateGuess(table, o + GUESS_OFFSET, sigma);
      for (let step = table[o + 8] as number; step > 0; step--) {
        t = newtonStep(table, o + S_OFFSET, t, target, noise);
      }
      t = t < -1 ? -1 : t > 1 ? 1 : t;
    } else if ((kind === CUSP_AT_START || kind === CUSP_AT_END) && table[o + 8]! >= 0) {
      // Fixed Newton steps from the √σ guess, counted at build time like a regular cell's.
      t = cuspGuess(table, o + GUESS_OFFSET, sigma, kind === CUSP_AT_START);
      for (let step = table[o + 8] as number; step > 0; step--) {
        t = newtonStep(table, o + S_OFFSET, t, target, noise);
      }
      t = t < -1 ? -1 : t > 1 ? 1 : t;
    } else {
      t = solveNearCusp(table, o, kind, sigma, target);
    }
    return (table[o + 5] as number) + radius * t;
  }
}

/**
 * t ∈ [−1, 1] with S(t) = target on a cell touching a cusp. Near a cusp at the start
 * s − s₀ ≈ ½|P″|(u − a)², so t is smooth in w = √σ: the first guess is the septic Hermite in w
 * stored at build time (mirrored for a cusp at the end); then Newton on the polynomial S, kept
 * in the bracket and bisecting when a step leaves it (Press et al., Numerical Recipes, 3rd ed.,
 * §9.4). Converges to PARAMETER_TOLERANCE in t, or until S is met to rounding.
 */
function solveNearCusp(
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
      ? cuspGuess(cells, o + GUESS_OFFSET, sigma, kind === CUSP_AT_START)
      : kind === ITERATE
        ? evaluateGuess(cells, o + GUESS_OFFSET, sigma)
        : 2 * sigma - 1;
  if (!(t > -1 && t < 1)) t = 2 * sigma - 1;
  for (let iteration = 0; iteration < 60; iteration++) {
    const f = evaluateS(cells, o + S_OFFSET, t) - target;
    // S met to rounding: done (near a cusp S′ → 0 and steps in t would dither at a few ulps).
    if (Math.abs(f) <= 4 * Number.EPSILON * Math.abs(target)) return t;
    if (f < 0) lo = t;
    else hi = t;
    let slope = 0;
    for (let k = DEGREE; k >= 1; k--) slope = slope * t + k * (cells[o + S_OFFSET + k] as number);
    let next = t - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const step = Math.abs(next - t);
    t = next;
    if (step <= PARAMETER_TOLERANCE) break;
  }
  return t;
}
