/**
 * Banking, the lecture's "bend towards the interior to anticipate the force, or outward to let
 * it bend out": a roll about the tangent from the centripetal acceleration. A body in a
 * coordinated turn at speed v feels g up and v²κ sideways; it leans so that its up points along
 * the sum (the bank angle of an aircraft or a banked road, tan φ = v²/(gR)):
 *
 *   tan φ = k · v² · κ_side / g,
 *
 * κ_side = K·B the curvature across the base frame (for a level turn, κ), k the bank scale
 * (1 = physical), |φ| ≤ limit, inward (φ leans the normal towards the centre) or outward.
 * v is the object's real speed, s′(t)·L/T from its distance–time function, so an ease changes the
 * bank; a look-ahead δs takes the curvature at P(s + δs) so the bank anticipates the turn.
 */
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import { requireFinite } from '../errors';
import type { DistanceTime } from '../speed/distance-time';
import { radians, type Radians } from '../units';
import { dot, type Vec3 } from '../vector';
import { rollFrame, type Frame } from './frame';
import { samplePathAt } from './samples';
import { upVectorFrame, type UpVectorStatus } from './up-vector';

export interface BankingOptions {
  /** k, the bank scale (default 1, the physical bank; 0 switches banking off). */
  readonly scale?: number;
  /** Largest |φ|, radians in [0, π/2] (default π/2: no limit but the atan's own). */
  readonly limit?: number;
  /** 'inward' (default) leans into the turn, 'outward' away from it. */
  readonly direction?: 'inward' | 'outward';
  /** g in scene units per second² (default 9.81: scene units are metres). */
  readonly gravity?: number;
}

/**
 * The signed bank angle φ (radians, right-handed about the base frame's tangent) for the
 * curvature vector K (1/scene units) at speed v (scene units per second). Exact to round-off:
 * atan of the product; a horizontal circle of radius R at speed v gives atan(v²/(gR)) (tested to
 * 1e-12). Non-finite inputs or options raise RangeError; g must be > 0.
 */
export function bankAngle(
  curvature: Vec3,
  base: Frame,
  speed: number,
  options: BankingOptions = {},
): Radians {
  const scale = requireFinite(options.scale ?? 1, 'scale');
  const limit = requireFinite(options.limit ?? Math.PI / 2, 'limit');
  const gravity = requireFinite(options.gravity ?? 9.81, 'gravity');
  requireFinite(speed, 'speed');
  if (!(gravity > 0)) throw new RangeError(`gravity must be positive, got ${gravity}`);
  const sideways = dot(curvature, base.binormal);
  const angle = Math.atan((scale * speed * speed * sideways) / gravity);
  const bounded = Math.max(-limit, Math.min(limit, angle));
  return radians(options.direction === 'outward' ? -bounded : bounded);
}

/**
 * The object's speed in scene units per second at normalized time t: v = s′(t)·L/T (the
 * distance–time function gives s as a fraction of the path per fraction of the duration T).
 */
export function objectSpeed(
  distanceTime: DistanceTime,
  time: number,
  pathLength: number,
  duration: number,
): number {
  requireFinite(duration, 'duration');
  if (!(duration > 0)) throw new RangeError(`duration must be positive, got ${duration}`);
  return (distanceTime.velocity(time) * pathLength) / duration;
}

export interface BankedFrame {
  readonly frame: Frame;
  readonly angle: Radians;
  readonly status: UpVectorStatus;
}

/**
 * The banked frame at arc length s: the up-vector frame (`up`, default world y) rolled by the
 * bank the object will have at s + `lookAhead` (scene units, default 0; clamped to [0, L], or
 * wrapped around when `closed`): `bankAngle` of the curvature there across the up-vector frame
 * there. `previous` is the up-vector fallback (see `upVectorFrame`).
 */
export function bankedFrameAt(
  path: ArcLengthParametrization,
  s: number,
  speed: number,
  options: BankingOptions & {
    readonly up?: Vec3;
    readonly lookAhead?: number;
    readonly closed?: boolean;
    readonly previous?: Frame;
  } = {},
): BankedFrame {
  const here = samplePathAt(path, s);
  const base = upVectorFrame(here.tangent, options.up ?? [0, 1, 0], options.previous);
  const ahead = requireFinite(options.lookAhead ?? 0, 'lookAhead');
  let angle: Radians;
  if (ahead === 0) {
    angle = bankAngle(here.curvatureVector, base.frame, speed, options);
  } else {
    // The bank the object will have at s + δs (its curvature across its own frame there).
    const there = samplePathAt(
      path,
      aheadArcLength(path.length, s, ahead, options.closed ?? false),
    );
    const thereBase = upVectorFrame(there.tangent, options.up ?? [0, 1, 0], base.frame);
    angle = bankAngle(there.curvatureVector, thereBase.frame, speed, options);
  }
  return { frame: rollFrame(base.frame, angle), angle, status: base.status };
}

/** s + δs clamped to [0, L], or wrapped into [0, L) on a closed path. @internal */
export function aheadArcLength(L: number, s: number, ahead: number, closed: boolean): number {
  const target = s + ahead;
  if (closed && L > 0) return ((target % L) + L) % L;
  return target < 0 ? 0 : target > L ? L : target;
}
