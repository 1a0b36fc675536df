/**
 * The scene's cameras in the 3D view (issue 10): each drawn as a frustum (apex at the camera,
 * a rectangle at a fixed depth along its view, its up side marked by a small triangle) with its
 * view line to the center of interest and a cross at the COI. All cameras are one LineSegments
 * (one draw call), rewritten per frame from sim/camera `evaluateCameras`.
 *
 * The lines live on three.js layer CAMERA_GIZMO_LAYER, which the orbit camera sees and a scene
 * camera's view does not (its own frustum would radiate from the middle of its picture).
 */
import {
  BufferAttribute,
  BufferGeometry,
  DynamicDrawUsage,
  Group,
  LineBasicMaterial,
  LineSegments,
} from 'three';
import type { Vec3 } from '../../core/vector';
import { evaluateCameras, type EvaluatedCamera } from '../../sim/camera/evaluate';
import type { Scene } from '../../sim/scene';
import type { SceneLayer } from '../layer';

/** The three.js layer of camera gizmos (seen by the orbit view only). */
export const CAMERA_GIZMO_LAYER = 1;
/** Depth of the drawn frustum rectangle, scene units. */
export const FRUSTUM_DEPTH = 0.8;
/** Width / height of the drawn frustum (the inset's aspect). */
export const FRUSTUM_ASPECT = 4 / 3;
/** Segments per camera: 4 edges, 4 rectangle sides, 2 up mark, 1 view line, 3 COI cross. */
const SEGMENTS_PER_CAMERA = 14;

export interface CameraLayer extends SceneLayer {
  /** The cameras as last evaluated (scene order). */
  cameras(): readonly EvaluatedCamera[];
  /** The camera whose view is shown (first not 'off') as last evaluated, or null. */
  shown(): EvaluatedCamera | null;
  readonly lines: LineSegments;
}

const add = (a: Vec3, b: Vec3, k: number): Vec3 => [
  a[0] + k * b[0],
  a[1] + k * b[1],
  a[2] + k * b[2],
];

/** The 2·SEGMENTS_PER_CAMERA line endpoints of one camera's gizmo. */
export function cameraGizmoPoints(camera: EvaluatedCamera): Vec3[] {
  const { position: p, view: w, up: v, right: u } = camera.frame;
  const halfHeight = FRUSTUM_DEPTH * Math.tan((camera.fovDegrees * Math.PI) / 360);
  const halfWidth = halfHeight * FRUSTUM_ASPECT;
  const centre = add(p, w, FRUSTUM_DEPTH);
  const corner = (x: number, y: number): Vec3 =>
    add(add(centre, u, x * halfWidth), v, y * halfHeight);
  const c = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)] as const;
  const top = add(centre, v, 1.6 * halfHeight);
  const coi = camera.centerOfInterest;
  const r = 0.12;
  return [
    p,
    c[0],
    p,
    c[1],
    p,
    c[2],
    p,
    c[3],
    c[0],
    c[1],
    c[1],
    c[2],
    c[2],
    c[3],
    c[3],
    c[0],
    c[3],
    top,
    top,
    c[2],
    p,
    coi,
    add(coi, [1, 0, 0], -r),
    add(coi, [1, 0, 0], r),
    add(coi, [0, 1, 0], -r),
    add(coi, [0, 1, 0], r),
    add(coi, [0, 0, 1], -r),
    add(coi, [0, 0, 1], r),
  ];
}

export function createCameraLayer(): CameraLayer {
  const object = new Group();
  object.name = 'cameras';
  const material = new LineBasicMaterial({ color: 0x3d405b });
  const lines = new LineSegments(new BufferGeometry(), material);
  lines.name = 'camera frustums';
  lines.layers.set(CAMERA_GIZMO_LAYER);
  lines.frustumCulled = false;
  object.add(lines);
  let capacity = 0;
  let evaluated: EvaluatedCamera[] = [];

  function ensure(count: number): BufferAttribute {
    if (count > capacity) {
      capacity = Math.max(count, 2);
      const attribute = new BufferAttribute(
        new Float32Array(capacity * SEGMENTS_PER_CAMERA * 6),
        3,
      );
      attribute.setUsage(DynamicDrawUsage);
      lines.geometry.setAttribute('position', attribute);
    }
    return lines.geometry.getAttribute('position') as BufferAttribute;
  }

  return {
    object,
    lines,
    update(scene: Scene, frame: number) {
      evaluated = evaluateCameras(scene, frame);
      object.visible = evaluated.length > 0;
      if (evaluated.length === 0) return;
      const attribute = ensure(evaluated.length);
      const array = attribute.array as Float32Array;
      let k = 0;
      for (const camera of evaluated) {
        for (const point of cameraGizmoPoints(camera)) {
          array[k++] = point[0];
          array[k++] = point[1];
          array[k++] = point[2];
        }
      }
      attribute.needsUpdate = true;
      lines.geometry.setDrawRange(0, evaluated.length * SEGMENTS_PER_CAMERA * 2);
      object.visible = evaluated.length > 0;
    },
    cameras: () => evaluated,
    shown: () => evaluated.find((camera) => camera.view !== 'off') ?? null,
    dispose() {
      lines.geometry.dispose();
      material.dispose();
    },
  };
}
