/**
 * The motion trail: for every object with `trail: true`, one dot per frame of the timeline at the
 * position the object has at that frame. The spacing shows the distance–time function: dots
 * cluster where the object is slow and spread where it is fast (the lecture's "the speed
 * variations are seeable"). The dot of the current frame is drawn larger.
 *
 * All dots of all objects are one InstancedMesh (one draw call), coloured per instance with the
 * object's colour. Positions come from the sim's `evaluateObject`, the same chain the moving
 * object follows (frame → t → s(t) → arc length → u → P(u)), so dot f is exactly where the object
 * is at frame f. They are recomputed only when the objects, curves or timeline change; a frame
 * change only moves the highlight.
 *
 * A very long timeline is thinned to at most MAX_TRAIL_DOTS dots in all (every k-th frame, k the
 * same for every object, `stride` says which), so a 100 000-frame scene stays interactive.
 */
import {
  Color,
  DynamicDrawUsage,
  Group,
  InstancedMesh,
  Matrix4,
  MeshBasicMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
  type PerspectiveCamera,
} from 'three';
import type { Vec3 } from '../../core/vector';
import { evaluateObject } from '../../sim/evaluate';
import type { Scene } from '../../sim/scene';
import type { LayerContext, SceneLayer } from '../layer';
import { screenUnit } from '../screen-scale';

/** Cap on the dots of all trails together: ~20 000 instances draw in well under a millisecond. */
export const MAX_TRAIL_DOTS = 20_000;
/** Dots are the object's colour times this (0.55: dark enough to tell from the orange beads). */
export const TRAIL_SHADE = 0.55;

export interface TrailLayer extends SceneLayer {
  beforeRender(camera: PerspectiveCamera, target: Vector3): void;
  /** The dot centres of one object's trail as drawn, dot i at frame i · stride (copies). */
  dots(objectId: string): Vec3[];
  /** Frames between consecutive dots (1 unless the timeline is thinned). */
  readonly stride: number;
  /** The InstancedMesh holding every dot (one draw call). */
  readonly mesh: InstancedMesh;
}

interface TrailRange {
  readonly start: number;
  readonly count: number;
}

const matrix = new Matrix4();
const position = new Vector3();
const scale = new Vector3();
const identity = new Quaternion();
const color = new Color();

export function createTrailLayer(): TrailLayer {
  const object = new Group();
  object.name = 'motion trails';
  const geometry = new SphereGeometry(1, 8, 6);
  const material = new MeshBasicMaterial({ color: 0xffffff });
  let mesh = createMesh(256);
  let centres = new Float64Array(0);
  let total = 0;
  let stride = 1;
  const ranges = new Map<string, TrailRange>();
  let previous: Scene | null = null;
  let highlighted = -1;
  let frameNow = 0;
  let dirty = true;
  let lastUnit = -1;

  function createMesh(capacity: number): InstancedMesh {
    const instanced = new InstancedMesh(geometry, material, capacity);
    instanced.instanceMatrix.setUsage(DynamicDrawUsage);
    instanced.name = 'motion trail dots';
    instanced.count = 0;
    // The dots span the whole scene; the mesh's own bounds would be one unit sphere.
    instanced.frustumCulled = false;
    object.add(instanced);
    return instanced;
  }

  function rebuild(scene: Scene): void {
    const trailed = scene.objects.filter((o) => o.trail);
    const frames = scene.timeline.frames;
    const perObject = frames + 1;
    stride = Math.max(1, Math.ceil((perObject * trailed.length) / MAX_TRAIL_DOTS));
    const dotsPerObject = Math.floor(frames / stride) + 1;
    total = dotsPerObject * trailed.length;
    if (total > mesh.instanceMatrix.count) {
      object.remove(mesh);
      mesh.dispose();
      mesh = createMesh(Math.max(total, mesh.instanceMatrix.count * 2));
    }
    if (centres.length < total * 3) centres = new Float64Array(total * 3);
    ranges.clear();
    let index = 0;
    for (const moving of trailed) {
      ranges.set(moving.id, { start: index, count: dotsPerObject });
      // A darker shade of the object's colour: the dots must not be taken for the beads.
      color.set(moving.color).multiplyScalar(TRAIL_SHADE);
      for (let i = 0; i < dotsPerObject; i++, index++) {
        const p = evaluateObject(scene, moving, i * stride).position;
        centres[index * 3] = p[0];
        centres[index * 3 + 1] = p[1];
        centres[index * 3 + 2] = p[2];
        mesh.setColorAt(index, color);
      }
    }
    if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
    dirty = true;
  }

  function place(unit: number): void {
    const radius = unit * 0.32;
    const current = Math.round(frameNow / stride);
    for (const range of ranges.values()) {
      for (let k = 0; k < range.count; k++) {
        const i = range.start + k;
        position.set(centres[i * 3]!, centres[i * 3 + 1]!, centres[i * 3 + 2]!);
        const r = k === current ? radius * 2 : radius;
        scale.set(r, r, r);
        mesh.setMatrixAt(i, matrix.compose(position, identity, scale));
      }
    }
    mesh.count = total;
    mesh.instanceMatrix.needsUpdate = true;
    highlighted = current;
  }

  return {
    object,
    get mesh() {
      return mesh;
    },
    get stride() {
      return stride;
    },
    update(scene: Scene, frame: number, _context: LayerContext) {
      const changed =
        previous === null ||
        scene.objects !== previous.objects ||
        scene.curves !== previous.curves ||
        scene.timeline.frames !== previous.timeline.frames ||
        scene.timeline.loop !== previous.timeline.loop;
      previous = scene;
      frameNow = frame;
      if (changed) rebuild(scene);
      else if (Math.round(frame / stride) !== highlighted) dirty = true;
    },
    beforeRender(camera: PerspectiveCamera, target: Vector3) {
      const unit = screenUnit(camera, target);
      if (!dirty && unit === lastUnit) return;
      dirty = false;
      lastUnit = unit;
      place(unit);
    },
    dots(objectId: string): Vec3[] {
      const range = ranges.get(objectId);
      if (!range) return [];
      const out: Vec3[] = [];
      for (let i = range.start; i < range.start + range.count; i++) {
        out.push([centres[i * 3]!, centres[i * 3 + 1]!, centres[i * 3 + 2]!]);
      }
      return out;
    },
    dispose() {
      mesh.dispose();
      geometry.dispose();
      material.dispose();
    },
  };
}
