/**
 * The one interface every speed control implements: a distance–time function s(t) on normalized
 * time t ∈ [0, 1] (fraction of the timeline) returning the distance s travelled as a fraction of
 * the path length (s(0) = 0 and s(1) = 1 for every ease; a keyed curve goes where its keys say).
 * The app multiplies s by the path length L and t by the duration T, so the speed in scene units
 * per second is v(t) · L / T and the acceleration a(t) · L / T².
 *
 * Velocity and acceleration are exact derivatives of the formula (never finite differences).
 * At a breakpoint where a is only piecewise defined (the parabolic ease at t₁, t₂), the value of
 * the piece on the right is returned (the left one at t = 1).
 */
import { requireFinite } from '../errors';

export interface DistanceTime {
  /** A short name of the function, for display ("parabolic ease", "CSS cubic-bezier"). */
  readonly kind: string;
  /** s(t), t ∈ [0, 1]; times outside are clamped to the domain, NaN raises RangeError. */
  position(t: number): number;
  /** v(t) = ds/dt, exact. */
  velocity(t: number): number;
  /** a(t) = d²s/dt², exact. */
  acceleration(t: number): number;
  /**
   * Times where the function changes formula (only C⁰/C¹ there), sorted, including 0 and 1.
   * Samplers and integrators split here so no rule straddles a kink of v or a.
   */
  readonly breakpoints: readonly number[];
}

/** Clamp a time to the unit domain. NaN stays NaN: the public boundary rejects it first. */
export const clampTime = (t: number): number => (t < 0 ? 0 : t > 1 ? 1 : t);

/**
 * The public boundary of every `position`, `velocity` and `acceleration`: NaN raises RangeError,
 * any other time (±Infinity included) is clamped to [0, 1], as curves treat u.
 */
export function checkedTime(t: number): number {
  if (t !== t) throw new RangeError('time t must be a number, got NaN');
  return t < 0 ? 0 : t > 1 ? 1 : t;
}

/**
 * Check the split times of a three-phase ease (ease-in until t₁, cruise until t₂, ease-out until
 * 1) at the public boundary: finite, 0 ≤ t₁ ≤ t₂ ≤ 1. Raises RangeError otherwise.
 */
export function requireSplitTimes(t1: number, t2: number): void {
  requireFinite(t1, 't1');
  requireFinite(t2, 't2');
  if (!(t1 >= 0 && t1 <= t2 && t2 <= 1)) {
    throw new RangeError(`split times must satisfy 0 ≤ t1 ≤ t2 ≤ 1, got t1 = ${t1}, t2 = ${t2}`);
  }
}

/**
 * The phase of a three-phase ease (0: ease-in on [0, t₁), 1: cruise on [t₁, t₂), 2: ease-out on
 * [t₂, 1]) that holds time t ∈ [0, 1], by the one-sided rule of this file: at a split the phase
 * on the right, at t = 1 the last non-empty phase (the left-hand one). An empty phase (t₁ = 0,
 * t₁ = t₂ or t₂ = 1) is never returned, so no phase formula divides by its zero length.
 * Assumes 0 ≤ t₁ ≤ t₂ ≤ 1 (`requireSplitTimes`).
 */
export function threePhaseIndex(t: number, t1: number, t2: number): 0 | 1 | 2 {
  if (t < t1) return 0;
  if (t < t2) return 1;
  if (t < 1 || t2 < 1) return 2;
  // t = t₂ = 1: the ease-out is empty, so the left-hand phase is the cruise, or the ease-in when
  // the cruise is empty too (t₁ = t₂ = 1: s = t², the regression of issue 9's defect 6).
  return t1 < t2 ? 1 : 0;
}
