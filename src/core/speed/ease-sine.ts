/**
 * Sine ease-in/ease-out, the lecture's first ease: the sine between −π/2 and π/2 scaled to cover
 * [0, 1] (Parent, Computer Animation, 3rd ed., §3.2.1, "sine interpolation"):
 *
 *   s(t) = ½ (sin(πt − π/2) + 1) = ½ (1 − cos πt),
 *   v(t) = (π/2) sin πt,   a(t) = (π²/2) cos πt.
 *
 * t ∈ [0, 1] (clamped). Starts and ends at rest, peak speed π/2 at t = ½. Exact to round-off
 * (≈1e-16); the second form is used because it has no cancellation near t = 0.
 */
import { checkedTime, type DistanceTime } from './distance-time';

export const easeSine: DistanceTime = {
  kind: 'sine ease',
  position: (t) => 0.5 * (1 - Math.cos(Math.PI * checkedTime(t))),
  velocity: (t) => 0.5 * Math.PI * Math.sin(Math.PI * checkedTime(t)),
  acceleration: (t) => 0.5 * Math.PI * Math.PI * Math.cos(Math.PI * checkedTime(t)),
  breakpoints: [0, 1],
};
