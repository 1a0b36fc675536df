/**
 * An object riding the surface's path curve stands on the surface: its up vector is the surface
 * normal at its position and its forward the path's tangent projected into the tangent plane
 * (core/surface `surfaceFrame`, a Darboux-style frame), as a quaternion taking the body axes
 * (forward +Z, up +Y, side +X = up × forward) to the world. evaluate.ts calls it for objects in
 * 'tangent' orientation mode on the curve named by `scene.surface.pathCurveId`.
 */
import { fromRotationMatrix } from '../../core/rotation/rotation-matrix';
import type { Quaternion } from '../../core/rotation/quaternion';
import { surfaceFrame } from '../../core/surface/surface-frame';
import type { Vec3 } from '../../core/vector';
import type { Scene } from '../scene';
import { surfaceOf } from './edits';

/** The orientation on the surface, or null when the curve is not the surface's path curve. */
export function surfaceOrientation(
  scene: Scene,
  curveId: string,
  position: Vec3,
  tangent: Vec3,
): Quaternion | null {
  const spec = scene.surface;
  if (!spec || spec.pathCurveId !== curveId) return null;
  const surface = surfaceOf(spec.surface);
  if (!surface.ok) return null;
  const frame = surfaceFrame(surface.surface, position[0], position[2], tangent);
  const [sx, sy, sz] = frame.side;
  const [ux, uy, uz] = frame.up;
  const [fx, fy, fz] = frame.forward;
  // Columns: the images of the body's x (side), y (up) and z (forward) axes.
  return fromRotationMatrix([sx, ux, fx, sy, uy, fy, sz, uz, fz]);
}
