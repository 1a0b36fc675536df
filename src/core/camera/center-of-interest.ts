/**
 * The center of interest (COI) of the lecture's camera: what the camera looks at.
 * - a fixed point ("good for a camera circling some arena of action");
 * - an object of the scene, followed as it moves (its position as a function of time, given by
 *   the caller: the sim layer evaluates the object);
 * - a point ahead on the camera's own path, P(s + δs), δs in arc length;
 * - the barycenter of K points ahead at equal arc-length steps (the lecture's remedy for hopping);
 * - a separate COI path C(s) with its own distance–time function, the most control; the easy way
 *   to author it is fixed positions with ease-in/ease-out moves between them (`easedStops`).
 */
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import { createArcLengthParametrization } from '../arc-length/parametrization';
import { createPolyline } from '../curves/polyline';
import { requireFinite, requireFiniteVec3 } from '../errors';
import { aheadArcLength } from '../frames/banking';
import { pointAt } from '../frames/samples';
import type { DistanceTime } from '../speed/distance-time';
import { generalDistanceTime, type GeneralDistanceTime } from '../speed/general-distance-time';
import type { Vec3 } from '../vector';

export type CenterOfInterestMode =
  | { readonly kind: 'fixed'; readonly point: Vec3 }
  | { readonly kind: 'object'; readonly position: (time: number) => Vec3 }
  | { readonly kind: 'ahead'; readonly lookAhead: number }
  | { readonly kind: 'barycenter'; readonly spacing: number; readonly count: number }
  | {
      readonly kind: 'path';
      readonly path: ArcLengthParametrization;
      readonly distanceTime: DistanceTime;
    };

/** Where the camera is when its COI is asked for. */
export interface CameraContext {
  /** The camera's own path and its arc length s there. */
  readonly path: ArcLengthParametrization;
  readonly s: number;
  /** Normalized time t ∈ [0, 1] of the animation (for a COI path's distance–time function). */
  readonly time: number;
  /** Time in seconds (for an object's position). */
  readonly seconds: number;
  /** The camera path is closed: points ahead wrap around. */
  readonly closed?: boolean;
}

export interface CenterOfInterest {
  readonly point: Vec3;
  /** true where the mode needed a path of length 0 (the panel says 'zero-length-path'). */
  readonly zeroLengthPath: boolean;
}

/** P(s + δs) on the camera's path (clamped, or wrapped when closed). Exact to u ≲ 1e-11. */
export function pointAhead(
  path: ArcLengthParametrization,
  s: number,
  lookAhead: number,
  closed = false,
): Vec3 {
  requireFinite(lookAhead, 'lookAhead');
  return pointAt(path, aheadArcLength(path.length, requireFinite(s, 's'), lookAhead, closed));
}

/**
 * The barycenter of the K = `count` points P(s + j·spacing), j = 1 … K (integer K ≥ 1,
 * RangeError otherwise). Averaging smooths the look direction where a single point ahead hops:
 * it behaves like a look-ahead of (K + 1)/2·spacing low-pass filtered over K·spacing.
 */
export function barycenterAhead(
  path: ArcLengthParametrization,
  s: number,
  spacing: number,
  count: number,
  closed = false,
): Vec3 {
  if (!Number.isInteger(count) || count < 1) {
    throw new RangeError(`count must be an integer ≥ 1, got ${count}`);
  }
  let x = 0;
  let y = 0;
  let z = 0;
  for (let j = 1; j <= count; j++) {
    const p = pointAhead(path, s, j * spacing, closed);
    x += p[0];
    y += p[1];
    z += p[2];
  }
  return [x / count, y / count, z / count];
}

/** C(s(t)) on a COI path: s = distanceTime(t)·L_C. */
export function pointOnPath(
  path: ArcLengthParametrization,
  distanceTime: DistanceTime,
  time: number,
): Vec3 {
  return pointAt(path, distanceTime.position(time) * (path.length as number));
}

/** The COI of a mode for a camera in `context`. */
export function centerOfInterest(
  mode: CenterOfInterestMode,
  context: CameraContext,
): CenterOfInterest {
  const closed = context.closed ?? false;
  switch (mode.kind) {
    case 'fixed':
      return { point: requireFiniteVec3(mode.point, 'point'), zeroLengthPath: false };
    case 'object':
      return { point: mode.position(context.seconds), zeroLengthPath: false };
    case 'ahead':
      return {
        point: pointAhead(context.path, context.s, mode.lookAhead, closed),
        zeroLengthPath: !((context.path.length as number) > 0),
      };
    case 'barycenter':
      return {
        point: barycenterAhead(context.path, context.s, mode.spacing, mode.count, closed),
        zeroLengthPath: !((context.path.length as number) > 0),
      };
    case 'path':
      return {
        point: pointOnPath(mode.path, mode.distanceTime, context.time),
        zeroLengthPath: false,
      };
  }
}

/** A stop of an eased COI: the COI rests at `point` at normalized time `time`. */
export interface CenterOfInterestStop {
  readonly time: number;
  readonly point: Vec3;
}

export interface EasedStops {
  /** The polyline through the stops, as a COI path. */
  readonly path: ArcLengthParametrization;
  /** Its distance–time function: at rest at every stop, a cubic ease in and out between. */
  readonly distanceTime: GeneralDistanceTime;
}

/**
 * The lecture's easy way to author a COI path: fixed positions with ease-in/ease-out moves
 * between them. The path is the polyline through the stops; the distance–time function is the
 * general one with keys (tᵢ, sᵢ/L, v = 0) at the stops (cubic Hermite pieces, each the smoothstep
 * 3x² − 2x³ between two stops), so the COI rests exactly at every stop and never overshoots.
 * Before the first and after the last stop it rests there. Needs ≥ 2 stops with increasing
 * times in [0, 1] (RangeError otherwise, from the keys' check). Stops at one place (L = 0) give a
 * fixed COI.
 */
export function easedStops(stops: readonly CenterOfInterestStop[]): EasedStops {
  const points = stops.map((stop, i) => requireFiniteVec3(stop.point, `stops[${i}].point`));
  const path = createArcLengthParametrization(createPolyline(points));
  const L = path.length as number;
  let travelled = 0;
  const keys = stops.map((stop, i) => {
    if (i > 0) {
      const a = points[i - 1] as Vec3;
      const b = points[i] as Vec3;
      travelled += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    }
    return { t: stop.time, s: L > 0 ? Math.min(1, travelled / L) : 0, v: 0 };
  });
  return { path, distanceTime: generalDistanceTime(keys) };
}
