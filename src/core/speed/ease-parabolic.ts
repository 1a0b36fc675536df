/**
 * Constant acceleration (parabolic ease-in/ease-out), the lecture's "use physics": acceleration
 * a₀ on [0, t₁], constant speed v₀ on [t₁, t₂], constant deceleration on [t₂, 1] until the object
 * stops exactly at s = 1 (Parent, Computer Animation, 3rd ed., §3.2.2).
 *
 * Derivation. The speed is the trapezoid v(t) = v₀ t/t₁, then v₀, then v₀ (1 − (t − t₂)/(1 − t₂)).
 * The distance is its area, v₀ t₁/2 + v₀ (t₂ − t₁) + v₀ (1 − t₂)/2 = v₀ (1 + t₂ − t₁)/2, and
 * setting it to 1 gives
 *
 *   v₀ = 2 / (1 + t₂ − t₁),   a₀ = v₀ / t₁,   deceleration d₀ = v₀ / (1 − t₂).
 *
 * Integrating v piecewise:
 *
 *   s(t) = v₀ t² / (2t₁)                                                  0 ≤ t ≤ t₁
 *   s(t) = v₀ t₁/2 + v₀ (t − t₁)                                          t₁ ≤ t ≤ t₂
 *   s(t) = v₀ t₁/2 + v₀ (t₂ − t₁) + (v₀ − ½ v₀ (t − t₂)/(1 − t₂)) (t − t₂)   t₂ ≤ t ≤ 1
 *
 * The lecture's slide prints the first piece as "½ t²/2t₁" (v₀ is missing), the second-phase term
 * of the third piece as v₀(t − t₁) (it must stop at t₂: v₀(t₂ − t₁)), and drops the parentheses
 * around (1 − t₂); the forms above are Parent's, re-derived here. Its "a = −a₀" on [t₂, 1] holds
 * only when the phases are symmetric (t₁ = 1 − t₂); in general the deceleration is v₀/(1 − t₂).
 * Position and velocity are continuous at t₁ and t₂; acceleration jumps (right-hand value
 * returned at a split, left-hand at t = 1, an empty phase never: `threePhaseIndex`).
 *
 * Domain: 0 ≤ t₁ ≤ t₂ ≤ 1; t₁ = 0 or t₂ = 1 drop a phase (the speed then jumps at the start or
 * end); t₁ = 0, t₂ = 1 is constant speed. t is clamped to [0, 1]. Exact: polynomial pieces.
 */
import {
  checkedTime,
  requireSplitTimes,
  threePhaseIndex,
  type DistanceTime,
} from './distance-time';

export interface ParabolicEase extends DistanceTime {
  readonly t1: number;
  readonly t2: number;
  /** v₀ = 2 / (1 + t₂ − t₁), the speed at the end of the acceleration. */
  readonly cruiseSpeed: number;
  /** a₀ = v₀ / t₁ (0 when t₁ = 0: there is no acceleration phase). */
  readonly accelerationRate: number;
  /** v₀ / (1 − t₂), the magnitude of the deceleration (0 when t₂ = 1). */
  readonly decelerationRate: number;
}

export function easeParabolic(t1: number, t2: number): ParabolicEase {
  requireSplitTimes(t1, t2);
  const cruiseSpeed = 2 / (1 + t2 - t1);
  const decelerationLength = 1 - t2;
  const accelerationRate = t1 > 0 ? cruiseSpeed / t1 : 0;
  const decelerationRate = decelerationLength > 0 ? cruiseSpeed / decelerationLength : 0;
  const distanceAtT1 = (cruiseSpeed * t1) / 2;
  const distanceAtT2 = distanceAtT1 + cruiseSpeed * (t2 - t1);
  const phase = (t: number): 0 | 1 | 2 => threePhaseIndex(t, t1, t2);
  return {
    kind: 'parabolic ease',
    t1,
    t2,
    cruiseSpeed,
    accelerationRate,
    decelerationRate,
    breakpoints: [...new Set([0, t1, t2, 1])],
    position(time) {
      const t = checkedTime(time);
      switch (phase(t)) {
        case 0:
          // Written with t/t₁ so a denormal t₁ cannot make 0·∞ at t = 0.
          return 0.5 * cruiseSpeed * (t / t1) * t;
        case 1:
          return distanceAtT1 + cruiseSpeed * (t - t1);
        case 2: {
          const since = t - t2;
          return distanceAtT2 + cruiseSpeed * (1 - (0.5 * since) / decelerationLength) * since;
        }
      }
    },
    velocity(time) {
      const t = checkedTime(time);
      switch (phase(t)) {
        case 0:
          return cruiseSpeed * (t / t1);
        case 1:
          return cruiseSpeed;
        case 2:
          return cruiseSpeed * (1 - (t - t2) / decelerationLength);
      }
    },
    acceleration(time) {
      const t = checkedTime(time);
      switch (phase(t)) {
        case 0:
          return accelerationRate;
        case 1:
          return 0;
        case 2:
          return -decelerationRate;
      }
    },
  };
}
