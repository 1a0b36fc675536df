/**
 * The moving objects at the current frame. All objects of one shape share an InstancedMesh (one
 * draw call for a hundred arrows), coloured per instance. Per frame this only writes instance
 * matrices from the evaluated positions and orientations, with module-level temporaries: no
 * allocation in the frame loop beyond what the evaluation itself returns.
 */
import {
  Color,
  DoubleSide,
  DynamicDrawUsage,
  Group,
  InstancedMesh,
  Matrix4,
  MeshLambertMaterial,
  Quaternion,
  Vector3,
  type PerspectiveCamera,
} from 'three';
import type { Vec3 } from '../core/vector';
import type { ObjectShape, Scene } from '../sim/scene';
import { evaluateScene } from '../sim/evaluate';
import type { LayerContext } from './layer';
import type { CameraAwareLayer } from './viewport';
import { OBJECT_SHAPES, shapeGeometry } from './object-shapes';
import { screenUnit } from './screen-scale';
import { toThreeQuaternion } from './three-adapter';

export interface ObjectLayer extends CameraAwareLayer {
  mesh(shape: ObjectShape): InstancedMesh;
  /** Where each scene object was last drawn, in scene order (copies; for tests). */
  positions(): Vec3[];
}

const matrix = new Matrix4();
const position = new Vector3();
const rotation = new Quaternion();
const scale = new Vector3();
const color = new Color();

/** Moving objects are about eight screen units long, large enough to read their orientation. */
export const OBJECT_SIZE = 8;

export function createObjectLayer(): ObjectLayer {
  const object = new Group();
  object.name = 'moving objects';
  const material = new MeshLambertMaterial({ color: 0xffffff, side: DoubleSide });
  const meshes = new Map<ObjectShape, InstancedMesh>();
  const create = (shape: ObjectShape, capacity: number): InstancedMesh => {
    const previous = meshes.get(shape);
    const geometry = previous?.geometry ?? shapeGeometry(shape);
    if (previous) {
      object.remove(previous);
      previous.dispose();
    }
    const mesh = new InstancedMesh(geometry, material, capacity);
    mesh.instanceMatrix.setUsage(DynamicDrawUsage);
    mesh.name = `${shape} objects`;
    mesh.count = 0;
    mesh.frustumCulled = false;
    meshes.set(shape, mesh);
    object.add(mesh);
    return mesh;
  };
  for (const shape of OBJECT_SHAPES) create(shape, 8);

  let scene: Scene | null = null;
  let frame = 0;
  let dirty = true;
  /** Colours are parsed only when the objects change, not every frame. */
  let coloured: Scene['objects'] | null = null;
  let lastUnit = -1;
  const counts = new Map<ObjectShape, number>();
  let drawn: readonly Vec3[] = [];

  const place = (unit: number): void => {
    if (scene === null) return;
    const recolour = coloured !== scene.objects;
    coloured = scene.objects;
    if (recolour) {
      // Grow a shape's mesh before writing, so no instance is written into a mesh then dropped.
      for (const shape of OBJECT_SHAPES) counts.set(shape, 0);
      for (const spec of scene.objects) counts.set(spec.shape, counts.get(spec.shape)! + 1);
      for (const [shape, needed] of counts) {
        const capacity = meshes.get(shape)!.instanceMatrix.count;
        if (needed > capacity) create(shape, Math.max(needed, capacity * 2));
      }
    }
    const state = evaluateScene(scene, frame);
    drawn = state.objects.map((o) => o.position);
    const size = unit * OBJECT_SIZE;
    scale.set(size, size, size);
    for (const shape of OBJECT_SHAPES) counts.set(shape, 0);
    scene.objects.forEach((spec, i) => {
      const evaluated = state.objects[i];
      if (evaluated === undefined) return;
      const n = counts.get(spec.shape)!;
      const mesh = meshes.get(spec.shape)!;
      const p = evaluated.position;
      position.set(p[0], p[1], p[2]);
      toThreeQuaternion(evaluated.orientation, rotation);
      mesh.setMatrixAt(n, matrix.compose(position, rotation, scale));
      if (recolour) mesh.setColorAt(n, color.set(spec.color));
      counts.set(spec.shape, n + 1);
    });
    for (const [shape, mesh] of meshes) {
      mesh.count = counts.get(shape)!;
      mesh.instanceMatrix.needsUpdate = true;
      if (recolour && mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
    }
  };

  return {
    object,
    update(next: Scene, nextFrame: number, _context: LayerContext) {
      if (next === scene && nextFrame === frame) return;
      scene = next;
      frame = nextFrame;
      dirty = true;
    },
    beforeRender(camera: PerspectiveCamera, target: Vector3) {
      const unit = screenUnit(camera, target);
      if (!dirty && unit === lastUnit) return;
      dirty = false;
      lastUnit = unit;
      place(unit);
    },
    mesh: (shape) => meshes.get(shape)!,
    positions: () => drawn.map((p) => [p[0], p[1], p[2]] as const),
    dispose() {
      for (const mesh of meshes.values()) {
        mesh.geometry.dispose();
        mesh.dispose();
      }
      material.dispose();
    },
  };
}
