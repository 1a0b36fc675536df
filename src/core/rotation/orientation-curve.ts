/**
 * An orientation as a function of time: what every interpolation of timed keys provides, and what
 * the reparametrization to constant angular speed consumes and returns.
 */
import type { Vec3 } from '../vector';
import type { Quaternion } from './quaternion';

/** Which one-sided value to take at a breakpoint, where the angular velocity may jump. */
export type Side = 'before' | 'after';

export interface OrientationCurve {
  /** The time of the first key; earlier times are clamped to it. */
  readonly startTime: number;
  /** The time of the last key; later times are clamped to it. */
  readonly endTime: number;
  /** Times where the curve is only C⁰ or C¹ (the keys), sorted, including both ends. */
  readonly breakpoints: readonly number[];
  /** The orientation at `time` (clamped to [startTime, endTime]). */
  at(time: number): Quaternion;
  /**
   * World-frame angular velocity at `time`, radians per unit of time; at a breakpoint the
   * one-sided value of `side` (default 'after'; 'before' at endTime), exact (no finite differences).
   */
  angularVelocity(time: number, side?: Side): Vec3;
}
