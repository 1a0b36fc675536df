/**
 * The frame of a curve on a surface (a Darboux-style frame): up = the surface normal at the
 * point, forward = the curve's direction projected into the tangent plane, side = up × forward.
 * An object riding a path on the surface uses it so that it stands on the surface rather than
 * on the world's Y axis. With n the unit normal (height-field.ts) and T the direction of travel:
 *   forward = (T − (T·n)n)/|T − (T·n)n|, side = up × forward (right-handed: forward, up, side).
 * Degenerate input: T parallel to n (or zero) has no projection; the surface's x direction
 * (1, f_x, 0), projected the same way, stands in for it, and `fallback` says so.
 * NaN or ±Infinity raise RangeError.
 */
import { requireFinite, requireFiniteVec3 } from '../errors';
import { cross, dot, normalize, scale, sub, type Vec3 } from '../vector';
import { surfaceNormal, type HeightField } from './height-field';

export interface SurfaceFrame {
  readonly position: Vec3;
  readonly forward: Vec3;
  /** The surface normal. */
  readonly up: Vec3;
  readonly side: Vec3;
  readonly fallback: boolean;
}

export function surfaceFrame(
  surface: HeightField,
  x: number,
  z: number,
  direction: Vec3,
): SurfaceFrame {
  requireFinite(x, 'x');
  requireFinite(z, 'z');
  requireFiniteVec3(direction, 'direction');
  const up = surfaceNormal(surface, x, z);
  const project = (v: Vec3) => normalize(sub(v, scale(up, dot(v, up))), 1e-12);
  let forward = project(direction);
  const fallback = forward === null;
  if (forward === null) forward = project([1, surface.gradient(x, z)[0], 0])!;
  return {
    position: [x, surface.height(x, z), z],
    forward,
    up,
    side: cross(up, forward),
    fallback,
  };
}

/**
 * Frames along a path of points on the surface (plane cut, valley, geodesic): the direction at
 * each point is the chord between its neighbours (the one-sided chord at the ends), the discrete
 * path's own tangent.
 */
export function framesAlongPath(surface: HeightField, points: readonly Vec3[]): SurfaceFrame[] {
  return points.map((p, i) => {
    const before = points[Math.max(0, i - 1)]!;
    const after = points[Math.min(points.length - 1, i + 1)]!;
    return surfaceFrame(surface, p[0], p[2], sub(after, before));
  });
}
