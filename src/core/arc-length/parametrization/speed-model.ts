/**
 * The speed model of a cell on t ∈ [−1, 1], computed once at load: data d = [f(−1), f′(−1),
 * f(x₁) … f(x₇), f(1), f′(1)] (f the speed in t, f′ = df/dt, xᵢ the Gauss nodes) → the monomial
 * coefficients of S(t) = ∫₋₁ᵗ f of the degree-10 polynomial matching them (split by parity), the
 * rows of the error estimate (the gap to the values-only model at t = −½, 0, ½), and the rows of
 * f″ and f‴ at the ends that the first guess needs. See ../parametrization.ts.
 */
import { DATA, DEGREE, NODE_COUNT, NODES, invert } from './cell-model';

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
export const PAIRS = (NODE_COUNT - 1) / 2;
export const EVEN_SIZE = PAIRS + 3;
export const ODD_SIZE = PAIRS + 2;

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
export const MODEL_SPLIT: readonly number[] = MODEL.flatMap(splitRow);
export const MODEL_FROM = MODEL.map((_, k) => (k % 2 === 1 || k === 0 ? 0 : EVEN_SIZE));
export const MODEL_TO = MODEL.map((_, k) => (k % 2 === 1 ? EVEN_SIZE : EVEN_SIZE + ODD_SIZE));

/**
 * The error estimate's rows over v (see `fit`): the gap S_model − S_values-only at t = 0 is
 * A = Aₑ + Aₒ; at t = ±½ it is A ± Bₑ + Bₒ; the model's speed at 0 is pₑ(0) and at ±½ it is
 * pₑ(½) ± pₒ(½) (subscripts: the half of v a row uses). Rows in the order Aₑ, Bₑ, pₑ(0), pₑ(½)
 * (EVEN_SIZE each), then Aₒ, Bₒ, pₒ(½) (ODD_SIZE each).
 */
export const ESTIMATE_ROWS = (() => {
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
export const END_ROWS = (() => {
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

/** Monomial coefficients of ((1 + t)/2)^DEGREE. */
export const END_PIN: readonly number[] = Array.from({ length: DEGREE + 1 }, (_, k) => {
  let binomial = 1;
  for (let i = 0; i < k; i++) binomial = (binomial * (DEGREE - i)) / (i + 1);
  return binomial / 2 ** DEGREE;
});
