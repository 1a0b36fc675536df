/**
 * The lecture's second way ("follow the valleys … methods that compute the normal to the surface
 * and follow it"): steepest descent from A. The ground path X(σ) solves dX/dσ = −∇f/|∇f| (unit
 * ground speed, σ the ground arc length), integrated by classical Runge–Kutta (RK4, 4th order,
 * local error O(h⁵)) with step h; the path on the surface is (X, f(X)). Water running downhill
 * takes this path (in the limit of no inertia); it ends in a minimum.
 *
 * Stopping: 'minimum' when |∇f| < DESCENT_GRADIENT_FLOOR, or when a step would climb or land
 * where the flow points back (it passed the lowest point along the path: the step is halved, and
 * below h/1024 the path ends there, within h/1024 of the minimum along the path); 'boundary' when the path reaches the bounds
 * (the last point is the crossing, found by bisection on the step); 'max-steps'.
 *
 * Towards B (optional): the direction is −∇f/|∇f| + κ·(B − X)/|B − X|, normalized (κ =
 * `attraction`, default 1.5 > 1 so that the path always gains on B: its component towards B is at
 * least κ − 1 > 0 before normalization); the climb test is off (the path may cross a saddle to
 * reach B) and it stops with 'reached-target' within h of B, which is appended.
 * NaN or ±Infinity in A, B or the options raise RangeError.
 */
import { requireFinite } from '../errors';
import { DESCENT_GRADIENT_FLOOR } from '../tolerance';
import type { Vec3 } from '../vector';
import { polylineLength } from './grid';
import { insideBounds, type HeightField } from './height-field';
import { heightAt } from './surface-spec';

export interface DescentOptions {
  /** Ground step h (default 1/256 of the larger side of the bounds). */
  readonly step?: number;
  readonly maxSteps?: number;
  readonly target?: readonly [number, number];
  readonly attraction?: number;
}

export interface DescentPath {
  readonly points: readonly Vec3[];
  /** Length of the path on the surface (the 3D polyline through the RK4 points). */
  readonly length: number;
  readonly stop: 'minimum' | 'boundary' | 'max-steps' | 'reached-target';
  readonly steps: number;
}

type Direction = (x: number, z: number) => readonly [number, number] | null;

export function steepestDescent(
  surface: HeightField,
  a: readonly [number, number],
  options: DescentOptions = {},
): DescentPath {
  heightAt(surface, a[0], a[1], 'A');
  const bounds = surface.bounds;
  const side = Math.max(bounds.maxX - bounds.minX, bounds.maxZ - bounds.minZ);
  const h = requireFinite(options.step ?? side / 256, 'step');
  if (!(h > 0)) throw new RangeError(`step must be positive, got ${h}`);
  const maxSteps = Math.floor(
    requireFinite(options.maxSteps ?? Math.ceil((8 * side) / h), 'maxSteps'),
  );
  const target = options.target ?? null;
  if (target) heightAt(surface, target[0], target[1], 'B');
  const kappa = requireFinite(options.attraction ?? 1.5, 'attraction');

  const direction: Direction = (x, z) => {
    const [fx, fz] = surface.gradient(x, z);
    const g = Math.hypot(fx, fz);
    let vx = g > DESCENT_GRADIENT_FLOOR ? -fx / g : 0;
    let vz = g > DESCENT_GRADIENT_FLOOR ? -fz / g : 0;
    if (target) {
      const tx = target[0] - x;
      const tz = target[1] - z;
      const t = Math.hypot(tx, tz);
      if (t > 0) {
        vx += (kappa * tx) / t;
        vz += (kappa * tz) / t;
      }
    } else if (g <= DESCENT_GRADIENT_FLOOR) return null;
    const v = Math.hypot(vx, vz);
    return v > 0 ? [vx / v, vz / v] : null;
  };
  const rk4 = (x: number, z: number, step: number): readonly [number, number] | null => {
    const k1 = direction(x, z);
    if (!k1) return null;
    const k2 = direction(x + 0.5 * step * k1[0], z + 0.5 * step * k1[1]);
    if (!k2) return null;
    const k3 = direction(x + 0.5 * step * k2[0], z + 0.5 * step * k2[1]);
    if (!k3) return null;
    const k4 = direction(x + step * k3[0], z + step * k3[1]);
    if (!k4) return null;
    return [
      x + (step / 6) * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
      z + (step / 6) * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]),
    ];
  };

  const points: Vec3[] = [[a[0], surface.height(a[0], a[1]), a[1]]];
  let x = a[0];
  let z = a[1];
  let f = surface.height(x, z);
  let stop: DescentPath['stop'] = 'max-steps';
  let steps = 0;
  for (; steps < maxSteps; steps++) {
    if (target && Math.hypot(target[0] - x, target[1] - z) <= h) {
      points.push([target[0], surface.height(target[0], target[1]), target[1]]);
      stop = 'reached-target';
      break;
    }
    let step = h;
    let next = rk4(x, z, step);
    if (!next) {
      stop = 'minimum';
      break;
    }
    // Climbing, or arriving where the flow points back, means the step passed the lowest point
    // along the path: shorten it until it stops short of that point.
    const here = direction(x, z)!;
    const passes = (p: readonly [number, number] | null): boolean => {
      if (!p || target) return false;
      if (surface.height(p[0], p[1]) >= f) return true;
      const there = direction(p[0], p[1]);
      return there === null || there[0] * here[0] + there[1] * here[1] < 0;
    };
    while (passes(next) && step > h / 1024) {
      step /= 2;
      next = rk4(x, z, step);
    }
    if (!next || passes(next)) {
      stop = 'minimum';
      break;
    }
    if (!insideBounds(bounds, next[0], next[1])) {
      // Bisect the step for the crossing of the boundary.
      let low = 0;
      let high = step;
      for (let k = 0; k < 40; k++) {
        const middle = 0.5 * (low + high);
        const p = rk4(x, z, middle);
        if (p && insideBounds(bounds, p[0], p[1])) low = middle;
        else high = middle;
      }
      const p = rk4(x, z, low);
      if (p) points.push([p[0], surface.height(p[0], p[1]), p[1]]);
      stop = 'boundary';
      break;
    }
    x = next[0];
    z = next[1];
    f = surface.height(x, z);
    points.push([x, f, z]);
  }
  return { points, length: polylineLength(points), stop, steps };
}
