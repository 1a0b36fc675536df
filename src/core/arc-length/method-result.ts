/**
 * What every arc-length method returns, so the app can show methods side by side: the value,
 * what it cost in curve evaluations, and an error estimate where the method has one.
 */

/**
 * Curve evaluations a method made, counted by kind: P(u), P′(u) and P″(u) calls. Gauss
 * quadrature spends only first derivatives, forward differences only points.
 */
export interface Evaluations {
  readonly points: number;
  readonly firstDerivatives: number;
  readonly secondDerivatives: number;
}

export const NO_EVALUATIONS: Evaluations = { points: 0, firstDerivatives: 0, secondDerivatives: 0 };

export const addEvaluations = (a: Evaluations, b: Evaluations): Evaluations => ({
  points: a.points + b.points,
  firstDerivatives: a.firstDerivatives + b.firstDerivatives,
  secondDerivatives: a.secondDerivatives + b.secondDerivatives,
});

/** Total number of curve evaluations of any kind (the cost shown in the app). */
export const totalEvaluations = (e: Evaluations): number =>
  e.points + e.firstDerivatives + e.secondDerivatives;

export interface MethodResult<V> {
  readonly value: V;
  readonly evaluations: Evaluations;
  /**
   * An estimate of |value − exact| in the value's units, or null for a method without one
   * (a single fixed quadrature rule, a closed form exact to rounding).
   */
  readonly errorEstimate: number | null;
}

/**
 * The outcome of a root finder for u given s. "No solution found" is a typed result with the
 * reason, never a silent number (core README, degenerate-input policy).
 *
 * - `left-domain`: an iterate left [0, 1], where the curve is not defined (plain Newton).
 * - `zero-derivative`: |P′| vanished at an iterate, so the Newton step divides by ~0 (a cusp).
 * - `no-convergence`: the iteration limit was reached first.
 */
export type RootResult<V> =
  | (MethodResult<V> & { readonly ok: true; readonly iterations: number })
  | {
      readonly ok: false;
      readonly reason: 'left-domain' | 'zero-derivative' | 'no-convergence';
      /** The iterate at which the method stopped (may lie outside [0, 1]). */
      readonly lastIterate: number;
      readonly iterations: number;
      readonly evaluations: Evaluations;
    };
