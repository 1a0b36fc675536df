/**
 * Gauss–Legendre quadrature: ∫ₐᵇ f(u) du ≈ r Σᵢ wᵢ f(m + r xᵢ), with m = (a + b)/2, r = (b − a)/2.
 * The seed's change of variable t = (2u − a − b)/(b − a) maps [a, b] onto [−1, 1]; its Jacobian
 * du/dt = (b − a)/2 is the factor r in front of the sum.
 *
 * The n nodes xᵢ are the roots of the Legendre polynomial Pₙ, found by Newton's method on the
 * three-term recurrence (k + 1)Pₖ₊₁ = (2k + 1)x Pₖ − k Pₖ₋₁, started from Tricomi's estimate
 * cos(π(i − ¼)/(n + ½)); weights wᵢ = 2 / ((1 − xᵢ²) Pₙ′(xᵢ)²) (Abramowitz & Stegun 25.4.29;
 * Press et al., Numerical Recipes, 3rd ed., §4.6.1). Each rule is computed once and cached; nodes
 * and weights agree with tabulated values to about 1 ulp.
 *
 * Exact for polynomials of degree ≤ 2n − 1. For f ∈ C²ⁿ[a, b] the error is
 * (b − a)²ⁿ⁺¹ (n!)⁴ / ((2n + 1) ((2n)!)³) · f⁽²ⁿ⁾(ξ) for some ξ ∈ [a, b] (A&S 25.4.30).
 */
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import type { ArcLength, Parameter } from '../units';
import { type MethodResult } from './method-result';

export interface GaussLegendreRule {
  /** n, the number of nodes. */
  readonly points: number;
  /** Nodes on [−1, 1], ascending, symmetric about 0. */
  readonly nodes: readonly number[];
  /** Weights, positive, summing to 2. */
  readonly weights: readonly number[];
}

export const MIN_GAUSS_POINTS = 2;
export const MAX_GAUSS_POINTS = 24;

const rules = new Map<number, GaussLegendreRule>();

/** Legendre Pₙ(x) and Pₙ₋₁(x) by the three-term recurrence (stable for |x| ≤ 1). */
function legendrePair(n: number, x: number): readonly [number, number] {
  let previous = 1;
  let current = x;
  for (let k = 1; k < n; k++) {
    const next = ((2 * k + 1) * x * current - k * previous) / (k + 1);
    previous = current;
    current = next;
  }
  return [current, previous];
}

function computeRule(n: number): GaussLegendreRule {
  const nodes = new Array<number>(n).fill(0);
  const weights = new Array<number>(n).fill(0);
  for (let i = 1; i <= Math.ceil(n / 2); i++) {
    let x = Math.cos((Math.PI * (i - 0.25)) / (n + 0.5));
    for (let iteration = 0; iteration < 100; iteration++) {
      const [p, q] = legendrePair(n, x);
      const derivative = (n * (x * p - q)) / (x * x - 1);
      const step = p / derivative;
      x -= step;
      // Quadratic convergence: once a step is at round-off level the next one would be zero.
      if (Math.abs(step) <= 1e-16) break;
    }
    const [p, q] = legendrePair(n, x);
    const derivative = (n * (x * p - q)) / (x * x - 1);
    const weight = 2 / ((1 - x * x) * derivative * derivative);
    // Tricomi's estimate counts from the largest root down; store ascending and mirrored.
    nodes[n - i] = x;
    nodes[i - 1] = -x;
    weights[n - i] = weight;
    weights[i - 1] = weight;
  }
  if (n % 2 === 1) nodes[(n - 1) / 2] = 0;
  return Object.freeze({
    points: n,
    nodes: Object.freeze(nodes),
    weights: Object.freeze(weights),
  });
}

/** The n-point Gauss–Legendre rule on [−1, 1], n an integer in 2…24 (else a RangeError). */
export function gaussLegendreRule(points: number): GaussLegendreRule {
  if (!Number.isInteger(points) || points < MIN_GAUSS_POINTS || points > MAX_GAUSS_POINTS) {
    throw new RangeError(
      `Gauss–Legendre points must be an integer in ${MIN_GAUSS_POINTS}…${MAX_GAUSS_POINTS}, got ${points}`,
    );
  }
  let rule = rules.get(points);
  if (rule === undefined) {
    rule = computeRule(points);
    rules.set(points, rule);
  }
  return rule;
}

/** ∫ₐᵇ f(u) du by the n-point rule (b < a gives the negated integral, as ∫ does). */
export function integrateGaussLegendre(
  f: (u: number) => number,
  a: number,
  b: number,
  points: number,
): number {
  const rule = gaussLegendreRule(points);
  requireFinite(a, 'a');
  requireFinite(b, 'b');
  return integrateWithRule(f, a, b, rule);
}

/** @internal The unchecked sum behind `integrateGaussLegendre`. */
export function integrateWithRule(
  f: (u: number) => number,
  a: number,
  b: number,
  rule: GaussLegendreRule,
): number {
  const middle = 0.5 * (a + b);
  const radius = 0.5 * (b - a);
  const { nodes, weights } = rule;
  let sum = 0;
  for (let i = 0; i < nodes.length; i++) {
    sum += (weights[i] as number) * f(middle + radius * (nodes[i] as number));
  }
  return radius * sum;
}

/** @internal The speed |P′(u)|, the integrand of arc length. */
export function speed(curve: Curve, u: number): number {
  const d = curve.firstDerivative(u);
  return Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

/** @internal ∫ₐᵇ |P′(u)| du by one rule, unchecked: `rule.points` first-derivative evaluations. */
export function speedIntegral(curve: Curve, a: number, b: number, rule: GaussLegendreRule): number {
  const middle = 0.5 * (a + b);
  const radius = 0.5 * (b - a);
  const { nodes, weights } = rule;
  let sum = 0;
  for (let i = 0; i < nodes.length; i++) {
    const d = curve.firstDerivative(middle + radius * (nodes[i] as number));
    sum += (weights[i] as number) * Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  }
  return radius * sum;
}

/**
 * Arc length LEN(a, b) = ∫ₐᵇ |P′(u)| du by one n-point Gauss–Legendre rule: n first-derivative
 * evaluations. a, b ∈ [0, 1] (clamped by the curve), n ∈ 2…24. Accurate when |P′| is smooth on
 * [a, b] (error term above); a cusp or kink inside [a, b] drops it to O((b − a)²), which is what
 * adaptive quadrature is for. No error estimate: one rule gives none.
 */
export function gaussLegendreArcLength(
  curve: Curve,
  a: Parameter,
  b: Parameter,
  points = 5,
): MethodResult<ArcLength> {
  const rule = gaussLegendreRule(points);
  requireFinite(a, 'a');
  requireFinite(b, 'b');
  return {
    value: speedIntegral(curve, a, b, rule) as ArcLength,
    evaluations: { points: 0, firstDerivatives: rule.points, secondDerivatives: 0 },
    errorEstimate: null,
  };
}
