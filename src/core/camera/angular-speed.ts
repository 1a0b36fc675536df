/**
 * The lecture's fly-near effect: a camera looking at a point it passes close by turns fast
 * ("drastic changes", "not always bad"). The panel plots the view's angular speed over time.
 *
 * For w = C − P, the view direction ŵ turns at |ŵ′| = |w × w′|/|w|² (rad/s), w′ = C′ − P′. For a
 * straight pass at speed v, closest distance d, fixed COI: |w × w′| = v·d and |w|² = d² + v²t²,
 * so ω(t) = v·d/(d² + v²t²), peak v/d at the closest approach.
 */
import { toDegrees, type Degrees, type Radians } from '../units';
import { cross, dot, length, sub, type Vec3 } from '../vector';

/**
 * Exact angular speed (rad/s) of the view direction from the camera's position and velocity and
 * the COI's position and velocity (scene units, scene units per second). 0 where the COI is at the
 * camera (no direction to turn).
 */
export function viewAngularSpeed(
  position: Vec3,
  velocity: Vec3,
  centerOfInterest: Vec3,
  centerOfInterestVelocity: Vec3 = [0, 0, 0],
): Radians {
  const w = sub(centerOfInterest, position);
  const wPrime = sub(centerOfInterestVelocity, velocity);
  const squared = dot(w, w);
  if (!(squared > 0)) return 0 as Radians;
  return (length(cross(w, wPrime)) / squared) as Radians;
}

/**
 * Angular speed (°/s) between consecutive view directions sampled at `times` (seconds): the
 * angle atan2(|a × b|, a·b) over the interval, reported at its midpoint. What the panel plots from
 * the frames it shows (so it includes whatever the damping and fallbacks did). The sampled peak
 * of a straight pass approaches v/d as dt → 0 (second order: it is the mean over the interval).
 */
export function sampledAngularSpeed(
  views: readonly Vec3[],
  times: readonly number[],
): { readonly time: number; readonly degreesPerSecond: Degrees }[] {
  if (views.length !== times.length) {
    throw new RangeError(`views and times differ in length (${views.length}, ${times.length})`);
  }
  const out: { time: number; degreesPerSecond: Degrees }[] = [];
  for (let i = 1; i < views.length; i++) {
    const a = views[i - 1] as Vec3;
    const b = views[i] as Vec3;
    const dt = (times[i] as number) - (times[i - 1] as number);
    if (!(dt > 0)) continue;
    const angle = Math.atan2(length(cross(a, b)), dot(a, b));
    out.push({
      time: 0.5 * ((times[i] as number) + (times[i - 1] as number)),
      degreesPerSecond: toDegrees((angle / dt) as Radians),
    });
  }
  return out;
}
