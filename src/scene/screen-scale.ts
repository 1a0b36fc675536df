/**
 * Handles, beads and moving objects keep a steady size on screen while the user zooms: their
 * world size is a fixed fraction of the camera's distance to the orbit target.
 */
import type { PerspectiveCamera, Vector3 } from 'three';

/** World size of one "screen unit" (about 1 % of the view height at the orbit target). */
export function screenUnit(camera: PerspectiveCamera, target: Vector3): number {
  const distance = camera.position.distanceTo(target);
  return Math.max(distance, 1e-3) * Math.tan((camera.fov * Math.PI) / 360) * 0.02;
}
