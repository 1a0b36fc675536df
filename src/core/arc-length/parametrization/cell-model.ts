/**
 * The cell model of the arc-length table (../parametrization.ts): how many speed samples a cell
 * takes, where each number of a cell lives in the table (named offsets), the cell kinds, and the
 * two polynomials a cell stores (S, the integral of its speed model in t ∈ [−1, 1], and the first
 * guess of its query), with their evaluation by Estrin's scheme.
 */
import { gaussLegendreRule } from '../gauss-legendre';

/** Gauss–Legendre nodes per cell. */
export const NODE_COUNT = 7;
export const GAUSS = gaussLegendreRule(NODE_COUNT);
export const NODES = GAUSS.nodes;
export const GAUSS_WEIGHTS: readonly number[] = Array.from(GAUSS.weights);
/** Data of a cell's speed model: node values + value and slope at each end. */
export const DATA = NODE_COUNT + 4;
/** Degree of S (the speed model's one less). */
export const DEGREE = DATA;
/** Coefficients of the first guess: a septic Hermite. */
export const GUESS_SIZE = 8;

// One cell in the table, CELL_STRIDE numbers from its offset o (table[o + CELL_…]):
/** a, the cell's first u. */
export const CELL_START = 0;
/** b, its last u. */
export const CELL_END = 1;
/** s₀ = s(a), filled in by the query table once all cells are known. */
export const CELL_START_LENGTH = 2;
/** The cell's length s(b) − s(a) = r · (its Gauss sum). */
export const CELL_LENGTH = 3;
/** 1 / length, so σ = (s − s₀)/length is one multiplication. */
export const CELL_INVERSE_LENGTH = 4;
/** m = (a + b)/2: u = m + r t. */
export const CELL_MIDPOINT = 5;
/** r = (b − a)/2. */
export const CELL_RADIUS = 6;
/** REGULAR, CUSP_AT_START, CUSP_AT_END, CUSP_AT_BOTH or ITERATE. */
export const CELL_KIND = 7;
/** Newton steps a query takes from the first guess (−1: iterate to convergence). */
export const CELL_NEWTON_STEPS = 8;
/** Rounding level of S, 16 ε Σ|Sₖ|: a Newton residual below it is noise. */
export const CELL_NOISE = 9;
/** Numbers before the polynomials (the build pushes them as ten zeros first). */
export const CELL_HEADER = 10;
/** S's monomial coefficients S₀ … S_DEGREE. */
export const CELL_S = CELL_HEADER;
/** The first guess's coefficients: t(σ), or t(w) next to a cusp. */
export const CELL_GUESS = CELL_S + DEGREE + 1;
export const CELL_STRIDE = CELL_GUESS + GUESS_SIZE;

// Cell kinds.
export const REGULAR = 0;
export const CUSP_AT_START = 1;
export const CUSP_AT_END = 2;
export const CUSP_AT_BOTH = 3;
/** A regular cell whose septic guess is too rough for a few Newton steps. */
export const ITERATE = 4;
/** Most Newton steps a query takes from a regular cell's guess. */
export const MAX_NEWTON_STEPS = 4;

/**
 * A plain array of doubles of this length (filled with 0.5 first, so V8 gives it the double
 * element kind the polynomial helpers see everywhere).
 */
export function zeros(length: number): number[] {
  return new Array<number>(length).fill(0.5).fill(0);
}

/** Inverse of a small dense matrix by Gauss–Jordan elimination with partial pivoting. */
export function invert(matrix: readonly (readonly number[])[]): number[][] {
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
 * S(t) for the degree-11 polynomial at c[o …] by Estrin's scheme (Knuth, TAOCP vol. 2, §4.6.4):
 * pairs a + b·t combined with t², t⁴, t⁸, a dependency chain of about 8 operations where Horner's
 * has 22 (JavaScript has no fused multiply–add). Rounding: like Horner's, a few ulps of Σ|cₖ|.
 */
export function evaluateS(c: readonly number[], o: number, t: number): number {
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
export function newtonStep(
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
export function evaluateGuess(c: readonly number[], o: number, x: number): number {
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
if (CELL_HEADER !== 10) throw new Error('the build pushes the header as ten numbers');
if (DEGREE !== 11 || GUESS_SIZE !== 8) throw new Error('evaluateS and evaluateGuess assume these');
if (CELL_HEADER !== 10) throw new Error('the build pushes the header as ten numbers');
if (DEGREE !== 11 || GUESS_SIZE !== 8) throw new Error('evaluateS and evaluateGuess assume these');
