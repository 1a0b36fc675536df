/**
 * Sine ease-in, constant-speed cruise, sine ease-out: the lecture's sine ease "split and joined
 * with a straight line" (Parent, Computer Animation, 3rd ed., §3.2.1, `ease(t)` with k₁ = t₁,
 * k₂ = t₂).
 *
 * Derivation. Ease in with a quarter sine wave on [0, t₁], whose slope rises from 0 to 1 at t₁;
 * cruise with slope 1 on [t₁, t₂]; ease out with the mirrored quarter wave on [t₂, 1]. Unscaled:
 *
 *   g(t) = (2t₁/π)(1 − cos(πt / 2t₁))                      0 ≤ t ≤ t₁,   g′ = sin(πt / 2t₁)
 *   g(t) = 2t₁/π + (t − t₁)                                  t₁ ≤ t ≤ t₂,  g′ = 1
 *   g(t) = 2t₁/π + (t₂ − t₁) + (2(1 − t₂)/π) sin(π(t − t₂) / 2(1 − t₂))    t₂ ≤ t ≤ 1
 *
 * The amplitudes 2t₁/π and 2(1 − t₂)/π are what make g′ = 1 at both joins, so position and
 * velocity are continuous there (the acceleration jumps: C¹, not C²). The distance covered is
 * f = g(1) = 2t₁/π + (t₂ − t₁) + 2(1 − t₂)/π, and s(t) = g(t) / f ends at exactly 1; the cruise
 * speed is v₀ = 1/f.
 *
 * Domain: 0 ≤ t₁ ≤ t₂ ≤ 1 (t₁ = 0 or t₂ = 1 drop a phase; t₁ = t₂ = ½ is the plain sine ease;
 * t₁ = 0, t₂ = 1 is constant speed). t is clamped to [0, 1]. Exact to round-off.
 */
import {
  checkedTime,
  requireSplitTimes,
  threePhaseIndex,
  type DistanceTime,
} from './distance-time';

export interface SineCruiseEase extends DistanceTime {
  readonly t1: number;
  readonly t2: number;
  /** Speed during the cruise, v₀ = 1/f (distance fractions per unit time). */
  readonly cruiseSpeed: number;
}

export function easeSineCruise(t1: number, t2: number): SineCruiseEase {
  requireSplitTimes(t1, t2);
  const halfPi = Math.PI / 2;
  const easeOutLength = 1 - t2;
  const distance = t1 / halfPi + (t2 - t1) + easeOutLength / halfPi;
  const cruiseSpeed = 1 / distance;
  // An empty phase is never picked (`threePhaseIndex`), so t₁ = 0 or t₂ = 1 never divides by 0.
  const phase = (t: number): 0 | 1 | 2 => threePhaseIndex(t, t1, t2);
  return {
    kind: 'sine ease with cruise',
    t1,
    t2,
    cruiseSpeed,
    breakpoints: [...new Set([0, t1, t2, 1])],
    position(time) {
      const t = checkedTime(time);
      switch (phase(t)) {
        case 0:
          return ((t1 / halfPi) * (1 - Math.cos((halfPi * t) / t1))) / distance;
        case 1:
          return (t1 / halfPi + (t - t1)) / distance;
        case 2:
          return (
            (t1 / halfPi +
              (t2 - t1) +
              (easeOutLength / halfPi) * Math.sin((halfPi * (t - t2)) / easeOutLength)) /
            distance
          );
      }
    },
    velocity(time) {
      const t = checkedTime(time);
      switch (phase(t)) {
        case 0:
          return Math.sin((halfPi * t) / t1) / distance;
        case 1:
          return cruiseSpeed;
        case 2:
          return Math.cos((halfPi * (t - t2)) / easeOutLength) / distance;
      }
    },
    acceleration(time) {
      const t = checkedTime(time);
      switch (phase(t)) {
        case 0:
          return ((halfPi / t1) * Math.cos((halfPi * t) / t1)) / distance;
        case 1:
          return 0;
        case 2:
          return (
            (-(halfPi / easeOutLength) * Math.sin((halfPi * (t - t2)) / easeOutLength)) / distance
          );
      }
    },
  };
}
