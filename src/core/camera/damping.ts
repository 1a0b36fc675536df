/**
 * Frame-rate independent damping of a camera's center of interest (or any point): the damped
 * point x follows its target g by the first-order lag x′ = λ(g − x), stated as the time T₉₉ in
 * which it closes 99% of a constant offset: λ = ln 100 / T₉₉.
 *
 * Each animation frame advances the exact solution of that ODE over the frame's dt with the target
 * moving linearly from its previous to its current value (a first-order hold):
 *
 *   x₁ = g₁ + (x₀ − g₀)·e^(−λ dt) − (g₁ − g₀)·(1 − e^(−λ dt))/(λ dt).
 *
 * So the result does not depend on the frame rate when the target is constant or moves linearly
 * between the frames the rates share: at 30, 60 and 144 fps the damped point at a common time is
 * the same to round-off: "identical" here means within 1e-15 of the initial offset of the closed
 * form x(t) = g + (x₀ − g)e^(−λt) for a constant target, and within 1e-12 of each other for a
 * linearly moving one (both tested at 30, 60 and 144 fps). For a target that curves between frames the rates
 * differ by O(dt²) (the hold's error).
 */
import { requireFinite, requireFiniteVec3 } from '../errors';
import type { Vec3 } from '../vector';

/** λ = ln 100 / T₉₉ (1/s). T₉₉ must be > 0 (RangeError). */
export function dampingRate(timeToClose99: number): number {
  requireFinite(timeToClose99, 'timeToClose99');
  if (!(timeToClose99 > 0)) {
    throw new RangeError(`timeToClose99 must be positive, got ${timeToClose99}`);
  }
  return Math.log(100) / timeToClose99;
}

/**
 * One frame of damping (see the module comment): from `current` (x₀) towards a target that went
 * from `previousTarget` (g₀) to `target` (g₁) during `dt` seconds. dt = 0 returns x₀ (no time
 * passed); dt < 0, or a non-finite dt or coordinate, raises RangeError. The hold's factor
 * (1 − e^(−λdt))/(λdt) is computed as −expm1(−λdt)/(λdt), accurate to a few ulps for every
 * λdt > 0 (no cancellation, so no small-step branch).
 */
export function dampTowards(
  current: Vec3,
  previousTarget: Vec3,
  target: Vec3,
  dt: number,
  timeToClose99: number,
): Vec3 {
  requireFiniteVec3(current, 'current');
  requireFiniteVec3(previousTarget, 'previousTarget');
  requireFiniteVec3(target, 'target');
  requireFinite(dt, 'dt');
  if (dt < 0) throw new RangeError(`dt must not be negative, got ${dt}`);
  if (dt === 0) return current;
  const x = dampingRate(timeToClose99) * dt;
  const decay = Math.exp(-x);
  const hold = -Math.expm1(-x) / x;
  const out: [number, number, number] = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    const g0 = previousTarget[i] as number;
    const g1 = target[i] as number;
    out[i] = g1 + ((current[i] as number) - g0) * decay - (g1 - g0) * hold;
  }
  return out;
}

/** The exact damped point at `elapsed` seconds for a constant target: g + (x₀ − g)e^(−λt). */
export function dampedAt(start: Vec3, target: Vec3, elapsed: number, timeToClose99: number): Vec3 {
  const decay = Math.exp(-dampingRate(timeToClose99) * requireFinite(elapsed, 'elapsed'));
  return [
    target[0] + (start[0] - target[0]) * decay,
    target[1] + (start[1] - target[1]) * decay,
    target[2] + (start[2] - target[2]) * decay,
  ];
}
