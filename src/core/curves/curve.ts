/**
 * The one interface every curve family implements: a space function P(u) on u ∈ [0, 1] with its
 * exact first and second derivatives. Everything downstream (arc length, frames, motion) sees
 * only this, so each method works on every curve the user can draw.
 *
 * Piecewise curves map their segments onto [0, 1] uniformly (segment i covers [i/n, (i+1)/n]);
 * derivatives are with respect to that global u, so they carry the factor n.
 */
import type { Parameter } from '../units';
import type { Vec3 } from '../vector';

export interface Curve {
  /** A short name of the family, for display ("cubic Bézier", "centripetal Catmull-Rom"). */
  readonly kind: string;
  /**
   * P(u), u ∈ [0, 1]. Values outside are clamped to the domain; u = NaN raises a RangeError in
   * every family of this folder (the derivatives below follow the same rule). u is a `Parameter`:
   * any plain number, but an `ArcLength` s is a compile error (map it with the arc-length
   * parametrization's `parameterAtArcLength(s)` first).
   */
  point(u: Parameter): Vec3;
  /** P′(u) = dP/du, exact. */
  firstDerivative(u: Parameter): Vec3;
  /** P″(u) = d²P/du², exact. */
  secondDerivative(u: Parameter): Vec3;
  /**
   * Parameter values where the curve is only C⁰/C¹ or changes segment, sorted, including 0 and 1.
   * Adaptive integrators split here first so no rule straddles a kink.
   */
  readonly breakpoints: readonly number[];
}

/** Clamp a parameter to the unit domain. NaN stays NaN: the public boundary rejects it first. */
export const clampUnit = (u: number): number => (u < 0 ? 0 : u > 1 ? 1 : u);
