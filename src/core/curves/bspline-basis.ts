/**
 * B-spline basis functions Nᵢ,ₖ(t) of order k (degree k − 1) over a knot vector, in the lecture's
 * notation P(t) = Σᵢ Bᵢ Nᵢ,ₖ(t) with 2 ≤ k ≤ n (n control points, 0-based here: i = 0 … n − 1).
 *
 * Sources: the Cox–de Boor recursion (de Boor, "A Practical Guide to Splines", 1978, ch. IX) for
 * one function, and Piegl & Tiller, "The NURBS Book", 2nd ed. (1997), algorithms A2.1 (FindSpan),
 * A2.2 (BasisFuns) and A2.3 (DersBasisFuns) for all k non-zero functions at once. The fitting of
 * the lecture's P = N·B builds its matrix N from `basisRow`.
 *
 * Conventions. A knot vector for order k and n control points has n + k non-decreasing knots
 * t₀ … tₙ₊ₖ₋₁; the curve's domain is [tₖ₋₁, tₙ], and both knot vectors made here put that domain on
 * [0, 1]. Nᵢ,₁ is 1 on the half-open span [tᵢ, tᵢ₊₁) except that the last non-empty span of the
 * domain also owns its right end tₙ, so the basis is a partition of unity on all of [tₖ₋₁, tₙ].
 * Parameters outside the domain are clamped to it. Quotients 0/0 of the recursion are 0.
 */

/** Knots t₀ … tₙ₊ₖ₋₁, non-decreasing. */
export type KnotVector = readonly number[];

function requireDimensions(order: number, controlPointCount: number): void {
  if (!Number.isInteger(order) || order < 1) {
    throw new RangeError(`B-spline order must be an integer ≥ 1, got ${order}`);
  }
  if (!Number.isInteger(controlPointCount) || controlPointCount < order) {
    throw new RangeError(
      `a B-spline of order ${order} needs at least ${order} control points, got ${controlPointCount}`,
    );
  }
}

/**
 * Uniform knots tⱼ = (j − k + 1)/(n − k + 1), j = 0 … n + k − 1: equally spaced, with the domain
 * [tₖ₋₁, tₙ] = [0, 1] and k − 1 knots continuing the spacing on each side. The curve does not
 * reach its end control points (that is what the clamped vector is for).
 */
export function uniformKnots(order: number, controlPointCount: number): KnotVector {
  requireDimensions(order, controlPointCount);
  const spans = controlPointCount - order + 1;
  return Array.from({ length: controlPointCount + order }, (_, j) => (j - order + 1) / spans);
}

/**
 * Clamped (open-uniform) knots: k zeros, the interior knots j/(n − k + 1) for j = 1 … n − k, and
 * k ones. The curve interpolates its first and last control points and is tangent to the end
 * legs of the control polygon there. With n = k it is the Bézier curve of degree k − 1.
 */
export function clampedKnots(order: number, controlPointCount: number): KnotVector {
  requireDimensions(order, controlPointCount);
  const spans = controlPointCount - order + 1;
  const knots: number[] = [];
  for (let j = 0; j < order; j++) knots.push(0);
  for (let j = 1; j < spans; j++) knots.push(j / spans);
  for (let j = 0; j < order; j++) knots.push(1);
  return knots;
}

/** The domain [tₖ₋₁, tₙ] of a knot vector for order k. */
export function knotDomain(knots: KnotVector, order: number): readonly [number, number] {
  const controlPointCount = knots.length - order;
  requireDimensions(order, controlPointCount);
  return [knots[order - 1] as number, knots[controlPointCount] as number];
}

const clampToDomain = (knots: KnotVector, order: number, t: number): number => {
  if (t !== t) throw new RangeError('B-spline parameter t must be a number, got NaN');
  const [low, high] = knotDomain(knots, order);
  return t < low ? low : t > high ? high : t;
};

/**
 * Piegl & Tiller A2.1 (FindSpan): the span index i with tᵢ ≤ t < tᵢ₊₁ and k − 1 ≤ i ≤ n − 1, by
 * bisection over the knots (O(log n)); t = tₙ gives the last span, so the basis is right-closed
 * at the domain's end. Repeated knots are skipped (the span found has positive length).
 */
export function findSpan(knots: KnotVector, order: number, t: number): number {
  const value = clampToDomain(knots, order, t);
  const last = knots.length - order - 1;
  const degree = order - 1;
  if (value >= (knots[last + 1] as number)) {
    // The end of the domain: the last span of positive length.
    let span = last;
    while (span > degree && (knots[span] as number) >= (knots[span + 1] as number)) span--;
    return span;
  }
  let low = degree;
  let high = last + 1;
  let middle = (low + high) >> 1;
  while (value < (knots[middle] as number) || value >= (knots[middle + 1] as number)) {
    if (value < (knots[middle] as number)) high = middle;
    else low = middle;
    middle = (low + high) >> 1;
  }
  return middle;
}

/**
 * One basis function Nᵢ,ₖ(t) by the Cox–de Boor recursion
 *   Nᵢ,₁(t) = 1 on the span [tᵢ, tᵢ₊₁) (see the module comment for the right end), else 0;
 *   Nᵢ,ₖ(t) = (t − tᵢ)/(tᵢ₊ₖ₋₁ − tᵢ) · Nᵢ,ₖ₋₁(t) + (tᵢ₊ₖ − t)/(tᵢ₊ₖ − tᵢ₊₁) · Nᵢ₊₁,ₖ₋₁(t).
 * The textbook definition, kept for teaching and as the reference the fast path is tested
 * against: it costs O(2ᵏ); curves use `nonZeroBasis`. Exact up to round-off (a few ulps).
 */
export function basisFunction(knots: KnotVector, index: number, order: number, t: number): number {
  const value = clampToDomain(knots, order, t);
  return coxDeBoor(knots, index, order, value, findSpan(knots, order, value));
}

function coxDeBoor(knots: KnotVector, i: number, k: number, t: number, span: number): number {
  if (k === 1) return i === span ? 1 : 0;
  const ti = knots[i] as number;
  const tik1 = knots[i + k - 1] as number;
  const ti1 = knots[i + 1] as number;
  const tik = knots[i + k] as number;
  const left = tik1 > ti ? ((t - ti) / (tik1 - ti)) * coxDeBoor(knots, i, k - 1, t, span) : 0;
  const right = tik > ti1 ? ((tik - t) / (tik - ti1)) * coxDeBoor(knots, i + 1, k - 1, t, span) : 0;
  return left + right;
}

/**
 * The derivative of order `derivative` of one basis function, from the differentiated recursion
 *   N′ᵢ,ₖ = (k − 1) [Nᵢ,ₖ₋₁/(tᵢ₊ₖ₋₁ − tᵢ) − Nᵢ₊₁,ₖ₋₁/(tᵢ₊ₖ − tᵢ₊₁)]   (Piegl & Tiller eq. 2.7),
 * applied `derivative` times. Exact; O(2ᵏ) like `basisFunction`. On a knot where Nᵢ,ₖ is only
 * C^(k−1−multiplicity), the right-hand derivative is returned (the span convention above).
 */
export function basisFunctionDerivative(
  knots: KnotVector,
  index: number,
  order: number,
  t: number,
  derivative: number,
): number {
  const value = clampToDomain(knots, order, t);
  return differentiated(knots, index, order, value, findSpan(knots, order, value), derivative);
}

function differentiated(
  knots: KnotVector,
  i: number,
  k: number,
  t: number,
  span: number,
  derivative: number,
): number {
  if (derivative === 0) return coxDeBoor(knots, i, k, t, span);
  if (k === 1) return 0;
  const ti = knots[i] as number;
  const tik1 = knots[i + k - 1] as number;
  const ti1 = knots[i + 1] as number;
  const tik = knots[i + k] as number;
  const left =
    tik1 > ti ? differentiated(knots, i, k - 1, t, span, derivative - 1) / (tik1 - ti) : 0;
  const right =
    tik > ti1 ? differentiated(knots, i + 1, k - 1, t, span, derivative - 1) / (tik - ti1) : 0;
  return (k - 1) * (left - right);
}

/**
 * Piegl & Tiller A2.3 (DersBasisFuns, which contains A2.2 as its first half): the k basis functions
 * that are non-zero on the span `span` at t, and their derivatives up to `derivativeCount`.
 * Result[d][j] is the d-th derivative of N_{span−k+1+j},ₖ(t). Derivatives of order ≥ k are 0.
 * Cost O(k²) per derivative order; the values are exact up to round-off and non-negative.
 */
export function basisDerivatives(
  knots: KnotVector,
  span: number,
  order: number,
  t: number,
  derivativeCount: number,
): number[][] {
  const p = order - 1;
  const ndu: number[][] = Array.from({ length: order }, () => new Array<number>(order).fill(0));
  const left = new Array<number>(order).fill(0);
  const right = new Array<number>(order).fill(0);
  (ndu[0] as number[])[0] = 1;
  for (let j = 1; j <= p; j++) {
    left[j] = t - (knots[span + 1 - j] as number);
    right[j] = (knots[span + j] as number) - t;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      // Lower triangle: knot differences; upper triangle: basis functions of rising order.
      const difference = (right[r + 1] as number) + (left[j - r] as number);
      (ndu[j] as number[])[r] = difference;
      const temp = ((ndu[r] as number[])[j - 1] as number) / difference;
      (ndu[r] as number[])[j] = saved + (right[r + 1] as number) * temp;
      saved = (left[j - r] as number) * temp;
    }
    (ndu[j] as number[])[j] = saved;
  }
  const at = (row: number, column: number): number => (ndu[row] as number[])[column] as number;
  const derivatives: number[][] = Array.from({ length: derivativeCount + 1 }, () =>
    new Array<number>(order).fill(0),
  );
  for (let j = 0; j <= p; j++) (derivatives[0] as number[])[j] = at(j, p);
  const highest = Math.min(derivativeCount, p);
  for (let r = 0; r <= p; r++) {
    // Two alternating rows of the coefficients a_{k,j} of Piegl & Tiller eq. 2.10.
    const a: number[][] = [new Array<number>(order).fill(0), new Array<number>(order).fill(0)];
    let s1 = 0;
    let s2 = 1;
    (a[0] as number[])[0] = 1;
    for (let k = 1; k <= highest; k++) {
      const previous = a[s1] as number[];
      const current = a[s2] as number[];
      let d = 0;
      const rk = r - k;
      const pk = p - k;
      if (r >= k) {
        current[0] = (previous[0] as number) / at(pk + 1, rk);
        d = (current[0] as number) * at(rk, pk);
      }
      const j1 = rk >= -1 ? 1 : -rk;
      const j2 = r - 1 <= pk ? k - 1 : p - r;
      for (let j = j1; j <= j2; j++) {
        current[j] = ((previous[j] as number) - (previous[j - 1] as number)) / at(pk + 1, rk + j);
        d += (current[j] as number) * at(rk + j, pk);
      }
      if (r <= pk) {
        current[k] = -(previous[k - 1] as number) / at(pk + 1, r);
        d += (current[k] as number) * at(r, pk);
      }
      (derivatives[k] as number[])[r] = d;
      s1 = 1 - s1;
      s2 = 1 - s2;
    }
  }
  let factor = p;
  for (let k = 1; k <= highest; k++) {
    const row = derivatives[k] as number[];
    for (let j = 0; j <= p; j++) row[j] = (row[j] as number) * factor;
    factor *= p - k;
  }
  return derivatives;
}

/** The non-zero basis functions at one parameter, with the span they live on. */
export interface NonZeroBasis {
  /** The span index i (tᵢ ≤ t < tᵢ₊₁); the functions below are N_{i−k+1},ₖ … Nᵢ,ₖ. */
  readonly span: number;
  /** Index of the first non-zero function, span − k + 1. */
  readonly firstIndex: number;
  readonly values: readonly number[];
  readonly firstDerivatives: readonly number[];
  readonly secondDerivatives: readonly number[];
}

/**
 * All k non-zero basis functions at t (clamped to the domain) with their first and second
 * derivatives: FindSpan (A2.1) then DersBasisFuns (A2.3). O(k²). Σ values = 1 and
 * Σ derivatives = 0 up to round-off.
 */
export function nonZeroBasis(knots: KnotVector, order: number, t: number): NonZeroBasis {
  const value = clampToDomain(knots, order, t);
  const span = findSpan(knots, order, value);
  const [values, first, second] = basisDerivatives(knots, span, order, value, 2) as [
    number[],
    number[],
    number[],
  ];
  return {
    span,
    firstIndex: span - order + 1,
    values,
    firstDerivatives: first,
    secondDerivatives: second,
  };
}

/**
 * The row [N₀,ₖ(t) … Nₙ₋₁,ₖ(t)] of all n basis functions at t, zeros included: one row of the
 * lecture's matrix N in P = N·B (a row per sample time tⱼ). `derivative` 0, 1 or 2 gives the row
 * of the basis functions' derivatives instead (for velocity constraints).
 */
export function basisRow(knots: KnotVector, order: number, t: number, derivative = 0): number[] {
  const basis = nonZeroBasis(knots, order, t);
  const row = new Array<number>(knots.length - order).fill(0);
  const source =
    derivative === 0
      ? basis.values
      : derivative === 1
        ? basis.firstDerivatives
        : derivative === 2
          ? basis.secondDerivatives
          : null;
  if (source === null) throw new RangeError(`derivative must be 0, 1 or 2, got ${derivative}`);
  source.forEach((v, j) => (row[basis.firstIndex + j] = v));
  return row;
}
