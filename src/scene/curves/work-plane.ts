/**
 * Where a pointer lands in 3D. A click on the canvas is a ray from the camera; a new point goes
 * where that ray meets the work plane (XZ, XY or YZ, through the origin or through the selected
 * point), and a dragged point stays on a plane through it. Handles are picked in screen space,
 * nearest within a radius in pixels, so touch and pen get a fingertip-sized target.
 */
import { Plane, Raycaster, Vector2, Vector3, type Camera } from 'three';
import type { Vec3 } from '../../core/vector';
import type { WorkPlane } from '../../sim/scene';

const NORMALS: Record<WorkPlane, Vec3> = { xz: [0, 1, 0], xy: [0, 0, 1], yz: [1, 0, 0] };

/** |cos| of the angle between ray and plane normal below which the ray counts as parallel. */
const GRAZING_COSINE = 1e-3;

const raycaster = new Raycaster();
const hit = new Vector3();
const projected = new Vector3();
const normal = new Vector3();
const anchor = new Vector3();

/** The work plane of the given orientation through `through` (the origin when null). */
export function workPlaneThrough(
  orientation: WorkPlane,
  through: Vec3 | null,
  out: Plane = new Plane(),
): Plane {
  const n = NORMALS[orientation];
  normal.set(n[0], n[1], n[2]);
  anchor.set(through?.[0] ?? 0, through?.[1] ?? 0, through?.[2] ?? 0);
  return out.setFromNormalAndCoplanarPoint(normal, anchor);
}

/** The plane through `point` that faces the camera (for dragging in the view's own directions). */
export function cameraFacingPlane(camera: Camera, point: Vec3, out: Plane = new Plane()): Plane {
  camera.getWorldDirection(normal);
  anchor.set(point[0], point[1], point[2]);
  return out.setFromNormalAndCoplanarPoint(normal, anchor);
}

/**
 * The point where the pointer's ray (at normalized device coordinates `ndc`) meets `plane`, or
 * null when the ray is parallel to the plane or meets it behind the camera (looking edge-on at
 * the work plane, or within ~0.06° of it: there is no sensible point, so nothing is placed).
 */
export function pointerOnPlane(camera: Camera, ndc: Vector2, plane: Plane): Vec3 | null {
  raycaster.setFromCamera(ndc, camera);
  // A ray within ~0.06° of the plane meets it absurdly far away (or lies in it): no point.
  if (Math.abs(plane.normal.dot(raycaster.ray.direction)) < GRAZING_COSINE) return null;
  const result = raycaster.ray.intersectPlane(plane, hit);
  if (result === null) return null;
  // On an axis-aligned plane the intersection's normal coordinate carries round-off (y = 8.9e-16
  // on the ground plane); put it exactly on the plane, as the user meant.
  for (let axis = 0; axis < 3; axis++) {
    const n = plane.normal.getComponent(axis);
    if (Math.abs(n) === 1) result.setComponent(axis, -plane.constant * n);
  }
  return [result.x, result.y, result.z];
}

/**
 * Index of the point whose projection is nearest to the pointer, within `radiusPixels`, or null.
 * Points behind the camera are ignored. `size` is the canvas size in CSS pixels.
 */
export function nearestPointOnScreen(
  points: readonly Vec3[],
  camera: Camera,
  ndc: Vector2,
  size: { readonly width: number; readonly height: number },
  radiusPixels: number,
): number | null {
  let best: number | null = null;
  let bestDistance = radiusPixels;
  for (let i = 0; i < points.length; i += 1) {
    const p = points[i]!;
    projected.set(p[0], p[1], p[2]).project(camera);
    if (projected.z < -1 || projected.z > 1) continue;
    const dx = ((projected.x - ndc.x) * size.width) / 2;
    const dy = ((projected.y - ndc.y) * size.height) / 2;
    const d = Math.sqrt(dx * dx + dy * dy);
    if (d <= bestDistance) {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}
