/**
 * What the UI asks of any distance–time function: its values at the frames of a timeline (the
 * motion trail's dots), its speed extremes (the plots' ranges), whether it ever runs backwards.
 *
 * Extremes: v is evaluated at the breakpoints and on a grid of `cells` cells per piece; every
 * cell where a = v′ changes sign holds a local extremum of v, located by bisection on the exact
 * a to the last bit of t. A dip narrower than one cell with no sign change at the grid points
 * could be missed (two extrema in one cell); with 64 cells per piece that needs a wiggle of period
 * < 1/64 of the piece. Keyed curves have an exact detector, `findBackwardMotion`.
 */
import { requireFinite } from '../errors';
import { REVERSE_SPEED_TOLERANCE } from '../tolerance';
import type { DistanceTime } from './distance-time';

/** s at frames 0, 1, …, frames (time f / frames). frames ≥ 1, an integer. */
export function sampleAtFrames(speed: DistanceTime, frames: number): number[] {
  requireFinite(frames, 'frames');
  if (!(Number.isInteger(frames) && frames >= 1)) {
    throw new RangeError(`frames must be a positive integer, got ${frames}`);
  }
  return Array.from({ length: frames + 1 }, (_, f) => speed.position(f / frames));
}

/** The slowest and fastest speed of a distance–time function and when they happen. */
export interface SpeedExtremes {
  /** The smallest v(t), t ∈ [0, 1] (negative where the object runs back). */
  readonly minimum: number;
  readonly timeOfMinimum: number;
  /** The largest v(t) (may be +Infinity beside a CSS curve's vertical tangent). */
  readonly maximum: number;
  readonly timeOfMaximum: number;
}

/**
 * The speed extremes over [0, 1] (see the file comment: breakpoints, a grid of `cells` per piece,
 * and each sign change of a located by bisection on the exact acceleration). For the plots'
 * ranges and the "never runs back" check; `cells` ≥ 1 (default 64).
 */
export function speedExtremes(speed: DistanceTime, cells = 64): SpeedExtremes {
  requireFinite(cells, 'cells');
  if (!(Number.isInteger(cells) && cells >= 1)) {
    throw new RangeError(`cells must be a positive integer, got ${cells}`);
  }
  let minimum = Infinity;
  let maximum = -Infinity;
  let timeOfMinimum = 0;
  let timeOfMaximum = 0;
  const consider = (t: number) => {
    const v = speed.velocity(t);
    if (v < minimum) [minimum, timeOfMinimum] = [v, t];
    if (v > maximum) [maximum, timeOfMaximum] = [v, t];
  };
  const breakpoints = speed.breakpoints;
  for (let piece = 0; piece + 1 < breakpoints.length; piece++) {
    const start = breakpoints[piece]!;
    const end = breakpoints[piece + 1]!;
    // Stay a hair inside the piece so each side of a breakpoint uses its own formula.
    const inset = (end - start) * 1e-12;
    const grid = Array.from({ length: cells + 1 }, (_, i) =>
      i === 0 ? start + inset : i === cells ? end - inset : start + ((end - start) * i) / cells,
    );
    grid.forEach(consider);
    consider(start);
    for (let i = 0; i < cells; i++) {
      const a0 = speed.acceleration(grid[i]!);
      const a1 = speed.acceleration(grid[i + 1]!);
      if (a0 * a1 < 0) consider(bisectAcceleration(speed, grid[i]!, grid[i + 1]!, a0));
    }
  }
  consider(1);
  return { minimum, timeOfMinimum, maximum, timeOfMaximum };
}

/** The largest speed of the function (fractions of the path per unit time). */
export const maximumSpeed = (speed: DistanceTime): number => speedExtremes(speed).maximum;

/** True when the speed never drops below −REVERSE_SPEED_TOLERANCE (the object never goes back). */
export const isMonotone = (speed: DistanceTime): boolean =>
  speedExtremes(speed).minimum >= -REVERSE_SPEED_TOLERANCE;

function bisectAcceleration(speed: DistanceTime, low: number, high: number, aLow: number): number {
  let a = low;
  let b = high;
  for (let i = 0; i < 80; i++) {
    const middle = 0.5 * (a + b);
    if (middle <= a || middle >= b) break;
    if (Math.sign(speed.acceleration(middle)) === Math.sign(aLow)) a = middle;
    else b = middle;
  }
  return 0.5 * (a + b);
}

/**
 * The time at which the object has covered distance `distance`: solves s(t) = distance on
 * [0, 1] by Newton's method on the exact velocity, safeguarded by a bisection bracket (each step
 * that would leave the bracket or shrink it too slowly is a bisection step instead), to
 * |Δt| ≤ 1e-15. Quadratic convergence where v ≠ 0, linear (halving) at stops.
 *
 * Returns null when the distance is outside [min(s(0), s(1)), max(s(0), s(1))] (no crossing is
 * guaranteed). For a non-decreasing s the earliest time of a stop at that distance is not
 * promised; for a strictly increasing s the answer is the unique one. Non-monotone functions get
 * some crossing inside the bracket.
 */
export function timeAtDistance(speed: DistanceTime, distance: number): number | null {
  requireFinite(distance, 'distance');
  let low = 0;
  let high = 1;
  let valueLow = speed.position(0) - distance;
  const valueHigh = speed.position(1) - distance;
  if (valueLow === 0) return 0;
  if (valueHigh === 0) return 1;
  if (valueLow * valueHigh > 0) return null;
  let t = 0.5;
  for (let iteration = 0; iteration < 200 && high - low > 1e-15; iteration++) {
    const value = speed.position(t) - distance;
    if (value === 0) return t;
    if (Math.sign(value) === Math.sign(valueLow)) {
      low = t;
      valueLow = value;
    } else {
      high = t;
    }
    const velocity = speed.velocity(t);
    const newton = t - value / velocity;
    t = Number.isFinite(newton) && newton > low && newton < high ? newton : 0.5 * (low + high);
  }
  return t;
}
