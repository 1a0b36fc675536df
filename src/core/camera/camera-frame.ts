/**
 * The camera frame of the lecture's "Camera path following: center of interest": the view vector
 * w = COI − POS, and the up vector in the plane of w and y,
 *
 *   u = w × y,   v = u × w   (normalized),
 *
 * so u points to the camera's right and v up (for w = −z: u = +x, v = +y). The world y may be
 * replaced by a given up vector or the direction U(s) − P(s) of an up path; a tilt rolls u and v
 * about w. Note: (u, v, w) as written is left-handed (u × v = −w); three.js cameras look along
 * −z, so the camera's local axes are (u, v, −w), a right-handed rotation (`cameraOrientation`).
 */
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import { requireFinite, requireFiniteVec3 } from '../errors';
import { perpendicularNormal, unitVector } from '../frames/frame';
import { pointAt } from '../frames/samples';
import { fromRotationMatrix } from '../rotation/rotation-matrix';
import type { Quaternion } from '../rotation/quaternion';
import { CENTER_OF_INTEREST_RELATIVE_DISTANCE, PARALLEL_UNIT_VECTORS_SINE } from '../tolerance';
import { cross, dot, length, sub, type Vec3 } from '../vector';

export interface CameraFrame {
  readonly position: Vec3;
  /** w: unit view direction, towards the center of interest. */
  readonly view: Vec3;
  /** v = u × w: unit up, across the view. */
  readonly up: Vec3;
  /** u = w × up: unit right. */
  readonly right: Vec3;
}

/**
 * What happened, for the panel: 'ok'; 'center-of-interest-at-camera' (no view direction: the
 * previous view is kept); 'view-parallel-to-up' (no up in the w–up plane: the previous roll is
 * kept); 'zero-length-path' (the COI was to come from a path of length 0; set by the COI modes).
 */
export type CameraStatus =
  'ok' | 'center-of-interest-at-camera' | 'view-parallel-to-up' | 'zero-length-path';

export interface CameraResult {
  readonly frame: CameraFrame;
  readonly status: CameraStatus;
}

/** Where the up reference comes from. */
export type UpMode =
  | { readonly kind: 'world-y' }
  | { readonly kind: 'vector'; readonly up: Vec3 }
  /** The lecture's up path: direction U(s′) − P(s), s′ the same fraction of U's length. */
  | { readonly kind: 'path'; readonly path: ArcLengthParametrization };

/**
 * The up reference direction of a mode at the camera position `position`, `fraction` = s/L of the
 * camera along its path (for an up path). Not normalized; may be 0 (then the fallback applies).
 */
export function upReference(mode: UpMode, position: Vec3, fraction: number): Vec3 {
  if (mode.kind === 'world-y') return [0, 1, 0];
  if (mode.kind === 'vector') return mode.up;
  const f = fraction < 0 ? 0 : fraction > 1 ? 1 : fraction;
  return sub(pointAt(mode.path, f * (mode.path.length as number)), position);
}

export interface CameraFrameOptions {
  /** Up reference (default world y). */
  readonly up?: Vec3;
  /** Roll about the view, radians (right-handed about w; default 0). */
  readonly tilt?: number;
  /** The camera's frame one animation frame earlier: the fallback of both degenerate cases. */
  readonly previous?: CameraFrame;
  /** Size of the scene for the "COI at the camera" test (default 1; the test is relative). */
  readonly sceneSize?: number;
}

/**
 * The lecture's camera frame at `position` looking at `centerOfInterest`. Exact to round-off.
 *
 * NaN or ±Infinity in position, COI, up or tilt raises a RangeError.
 *
 * Degenerate input (never NaN, status says which):
 * - |COI − POS| ≤ `CENTER_OF_INTEREST_RELATIVE_DISTANCE`·sceneSize: the previous view (or −z
 *   without one) is kept;
 * - sin∠(w, up) < `PARALLEL_UNIT_VECTORS_SINE` (or up = 0): the previous up made perpendicular to
 *   w is kept, the previous roll; without a previous frame (or with its up along w too), the
 *   previous right, then `perpendicularNormal(w)`.
 */
export function cameraFrame(
  position: Vec3,
  centerOfInterest: Vec3,
  options: CameraFrameOptions = {},
): CameraResult {
  requireFiniteVec3(position, 'position');
  requireFiniteVec3(centerOfInterest, 'centerOfInterest');
  if (options.up !== undefined) requireFiniteVec3(options.up, 'up');
  requireFinite(options.tilt ?? 0, 'tilt');
  const previous = options.previous;
  const toward = sub(centerOfInterest, position);
  const sceneSize = options.sceneSize ?? 1;
  let status: CameraStatus = 'ok';
  let view: Vec3;
  if (length(toward) > CENTER_OF_INTEREST_RELATIVE_DISTANCE * sceneSize) {
    view = unitVector(toward) as Vec3;
  } else {
    view = previous?.view ?? [0, 0, -1];
    status = 'center-of-interest-at-camera';
  }
  let right = acrossView(view, options.up ?? [0, 1, 0]);
  if (right === null) {
    if (status === 'ok') status = 'view-parallel-to-up';
    right =
      (previous && acrossView(view, previous.up)) ??
      (previous && unitVector(sub(previous.right, scaleAlong(previous.right, view)))) ??
      (cross(view, perpendicularNormal(view)) as Vec3);
  }
  let up = cross(right, view);
  const tilt = options.tilt ?? 0;
  if (tilt !== 0) {
    const c = Math.cos(tilt);
    const s = Math.sin(tilt);
    // Rodrigues about w (w ⊥ u, v): w × u = −v and w × v = u.
    const r = right;
    right = [c * r[0] - s * up[0], c * r[1] - s * up[1], c * r[2] - s * up[2]];
    up = [c * up[0] + s * r[0], c * up[1] + s * r[1], c * up[2] + s * r[2]];
  }
  return { frame: { position, view, up, right }, status };
}

/** u = w × up normalized, or null where up is (nearly) along w. */
function acrossView(view: Vec3, up: Vec3): Vec3 | null {
  const unitUp = unitVector(up);
  if (unitUp === null) return null;
  const u = cross(view, unitUp);
  if (!(length(u) >= PARALLEL_UNIT_VECTORS_SINE)) return null;
  return unitVector(u);
}

const scaleAlong = (v: Vec3, axis: Vec3): Vec3 => {
  const k = dot(v, axis);
  return [axis[0] * k, axis[1] * k, axis[2] * k];
};

/**
 * The camera's orientation as a unit quaternion [w, x, y, z] in three.js's camera convention:
 * local x → right, y → up, z → −view (a camera looks along its −z). Equals three.js
 * `Camera.lookAt` with the same up vector (tested to 1e-12).
 */
export function cameraOrientation(frame: CameraFrame): Quaternion {
  const { right: r, up: u, view: w } = frame;
  return fromRotationMatrix([r[0], u[0], -w[0], r[1], u[1], -w[1], r[2], u[2], -w[2]]);
}
