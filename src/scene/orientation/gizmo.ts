/**
 * The rotate gizmo of an orientation key: three.js's TransformControls in rotate mode, attached
 * to a proxy placed where the object is at the key's frame on its path (the sim's evaluation, as
 * the object layer draws it) and turned by the key's quaternion. Dragging a ring writes the
 * proxy's rotation back into the key through the store, one undo step per drag; the panel's
 * numbers, the slerp path pictures and the plots follow because they read the store. The orbit
 * camera holds still while a ring is dragged. Mouse, touch and pen all work: the rings are picked
 * under the press itself (a finger gives no hover first), and the canvas has `touch-action: none`.
 *
 * A press on a ring is the gizmo's alone. The gizmo sits on the object's path, often right on a
 * curve's control point, and the point editor and the orbit camera both take presses on the
 * canvas: a capture listener on the window (which hears a press before anything on the page)
 * asks TransformControls whether a ring is under the pointer and, if so, keeps the press from
 * the others and drives the drag through TransformControls' pointer methods.
 *
 * Inside the rings a translucent copy of the object shows the key's pose, at the object's size on
 * screen: the object itself is elsewhere on its path unless the current frame is the key's.
 *
 * The TransformControls (ring geometry, pickers, materials) are built when a key is first shown,
 * not with the view, so the default scene's first frame does not pay for them.
 */
import {
  DoubleSide,
  Group,
  Mesh,
  MeshLambertMaterial,
  Vector2,
  type BufferGeometry,
  type Object3D,
} from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { dot, negate, normalizeQuaternionOr } from '../../core/rotation/quaternion';
import { evaluateObject } from '../../sim/evaluate';
import { setObjectKeyRotation } from '../../sim/orientation/edits';
import type { ObjectShape, Scene } from '../../sim/scene';
import type { SceneStore } from '../../sim/store';
import { OBJECT_SIZE } from '../object-layer';
import { shapeGeometry } from '../object-shapes';
import { screenUnit } from '../screen-scale';
import { fromThreeQuaternion, toThreeQuaternion, toVector3 } from '../three-adapter';
import type { Viewport } from '../viewport';

/** One orientation key of one object, named by the object's id and the key's frame. */
export interface OrientationKeyRef {
  readonly objectId: string;
  readonly frame: number;
}

/** The rings' axes: the key's own body axes ('local'), or the world's x, y, z. */
export type GizmoSpace = 'local' | 'world';

export interface OrientationGizmo {
  /** The key the gizmo turns (null: none selected, or its panel closed). */
  selectKey(key: OrientationKeyRef | null): void;
  /** The user's switch (R, Escape, the panel's checkbox); the gizmo shows when on and a key is selected. */
  readonly enabled: boolean;
  setEnabled(enabled: boolean): void;
  readonly space: GizmoSpace;
  setSpace(space: GizmoSpace): void;
  /** Called when `enabled`, `space` or `visible` change; returns an unsubscribe. */
  onChange(listener: () => void): () => void;
  /** Shown in the view: enabled, and the selected key exists. */
  readonly visible: boolean;
  /** A ring is being dragged. */
  readonly dragging: boolean;
  /**
   * Escape: a drag in progress snaps back to where it started (the key keeps its orientation from
   * before the drag), and the gizmo is switched off. False when it was not shown (nothing to leave).
   */
  leave(): boolean;
  /** The object the rings turn: at the key's position with the key's rotation (for tests). */
  readonly proxy: Object3D;
  /** The TransformControls, null until a key is first shown. */
  readonly controls: TransformControls | null;
  dispose(): void;
}

export const GIZMO_PROXY_NAME = 'orientation-gizmo-proxy';
export const GIZMO_POSE_NAME = 'orientation-gizmo-pose';

/** The key pose's copy of the object: see-through, so the rings and the path behind it read. */
const POSE_OPACITY = 0.45;

export function createOrientationGizmo(viewport: Viewport, store: SceneStore): OrientationGizmo {
  const proxy = new Group();
  proxy.name = GIZMO_PROXY_NAME;
  proxy.visible = false;
  viewport.root.add(proxy);
  const geometries = new Map<ObjectShape, BufferGeometry>();
  const poseMaterial = new MeshLambertMaterial({
    transparent: true,
    opacity: POSE_OPACITY,
    depthWrite: false,
    side: DoubleSide,
  });
  const pose = new Mesh(undefined, poseMaterial);
  pose.name = GIZMO_POSE_NAME;
  pose.frustumCulled = false;
  // Sized like the moving objects, a fixed number of screen units, for the camera of this draw.
  pose.onBeforeRender = (_renderer, _scene, camera) => {
    const size =
      screenUnit(camera as typeof viewport.camera, viewport.controls.target) * OBJECT_SIZE;
    if (pose.scale.x === size) return;
    pose.scale.setScalar(size);
    pose.updateMatrixWorld();
  };
  proxy.add(pose);

  let controls: TransformControls | null = null;
  const ndc = new Vector2();
  let selected: OrientationKeyRef | null = null;
  let enabled = true;
  let space: GizmoSpace = 'local';
  let visible = false;
  /** The coalescing key of the drag in progress (one undo step), null between drags. */
  let gesture: string | null = null;
  let gestures = 0;
  const listeners = new Set<() => void>();
  const changed = (): void => {
    for (const listener of listeners) listener();
  };

  /** The selected key and its object in `scene`, or null when either is gone. */
  const resolve = (scene: Scene) => {
    if (selected === null) return null;
    const { objectId, frame } = selected;
    const object = scene.objects.find((o) => o.id === objectId);
    const key = object?.orientation.keys.find((k) => k.frame === frame);
    return object && key ? { object, key } : null;
  };

  const endDrag = (): void => {
    if (gesture === null) return;
    gesture = null;
    viewport.controls.enabled = true;
    store.endGesture();
  };

  const writeRotation = (): void => {
    const current = resolve(store.scene);
    if (gesture === null || current === null) return;
    const turned = fromThreeQuaternion(proxy.quaternion);
    // A proxy turned to no direction (never seen) keeps the key: the same q is no edit.
    const unit = normalizeQuaternionOr(turned, current.key.q);
    // q and −q are one rotation: keep the sign of the key being replaced, so the stored numbers
    // (the panel's axis–angle, the link) change as little as the drag did, never by a sign flip.
    const q = dot(unit, current.key.q) < 0 ? negate(unit) : unit;
    const { objectId, frame } = selected!;
    store.update((scene) => setObjectKeyRotation(scene, objectId, frame, q), {
      coalesce: gesture,
    });
  };

  /** The pointer in normalized device coordinates, as TransformControls' own handlers pass it. */
  const pointerOf = (event: PointerEvent): PointerEvent => {
    const at = viewport.pointerToNdc(event.clientX, event.clientY, ndc);
    return { x: at.x, y: at.y, button: event.button } as unknown as PointerEvent;
  };
  /** The pointer dragging a ring, null between drags. */
  let pressId: number | null = null;

  const onPressFirst = (event: PointerEvent): void => {
    if (!visible || controls === null || pressId !== null) return;
    if (event.target !== viewport.canvas || event.button !== 0) return;
    const pointer = pointerOf(event);
    controls.pointerHover(pointer);
    if (controls.axis === null) return;
    event.stopPropagation();
    event.preventDefault();
    pressId = event.pointerId;
    try {
      viewport.canvas.setPointerCapture(event.pointerId);
    } catch {
      // A synthetic pointer (a script, an assistive tool) cannot be captured; the drag still works
      // while it stays over the canvas.
    }
    controls.pointerDown(pointer);
  };
  const onMove = (event: PointerEvent): void => {
    if (event.pointerId !== pressId || controls === null) return;
    controls.pointerMove(pointerOf(event));
  };
  const onRelease = (event: PointerEvent): void => {
    if (event.pointerId !== pressId || controls === null) return;
    pressId = null;
    if (viewport.canvas.hasPointerCapture(event.pointerId))
      viewport.canvas.releasePointerCapture(event.pointerId);
    controls.pointerUp(event.type === 'pointercancel' ? null : pointerOf(event));
  };
  window.addEventListener('pointerdown', onPressFirst, { capture: true });
  viewport.canvas.addEventListener('pointermove', onMove);
  viewport.canvas.addEventListener('pointerup', onRelease);
  viewport.canvas.addEventListener('pointercancel', onRelease);

  const create = (): TransformControls => {
    const made = new TransformControls(viewport.camera, viewport.canvas);
    made.setMode('rotate');
    made.setSpace(space);
    made.getHelper().name = 'orientation-gizmo';
    viewport.root.add(made.getHelper());
    made.addEventListener('change', () => viewport.requestRender());
    made.addEventListener('dragging-changed', (event) => {
      if (event.value) {
        gestures += 1;
        gesture = `orientation-gizmo-${gestures}`;
        // The press was on a ring: the orbit camera must not turn with it.
        viewport.controls.enabled = false;
      } else {
        endDrag();
      }
    });
    made.addEventListener('objectChange', writeRotation);
    return made;
  };

  /** Places the proxy on the selected key and shows or hides the rings. */
  const sync = (): void => {
    const current = enabled ? resolve(store.scene) : null;
    const show = current !== null;
    if (current !== null) {
      const scene = store.scene;
      toVector3(evaluateObject(scene, current.object, current.key.frame).position, proxy.position);
      toThreeQuaternion(current.key.q, proxy.quaternion);
      const { shape, color } = current.object;
      let geometry = geometries.get(shape);
      if (geometry === undefined) {
        geometry = shapeGeometry(shape);
        geometries.set(shape, geometry);
      }
      pose.geometry = geometry;
      poseMaterial.color.set(color);
      proxy.updateMatrixWorld();
      controls ??= create();
      if (controls.object !== proxy) controls.attach(proxy);
      controls.enabled = true;
    } else if (controls !== null) {
      // Hidden mid-drag (the key deleted by undo, Escape): end the drag here, for a disabled
      // TransformControls ignores the pointer-up that would have ended it.
      if (controls.dragging) controls.dragging = false;
      pressId = null;
      endDrag();
      controls.detach();
      controls.enabled = false;
    }
    proxy.visible = show;
    if (show !== visible) {
      visible = show;
      changed();
    }
    viewport.requestRender();
  };

  const unsubscribe = store.subscribe(() => sync());

  return {
    selectKey(key) {
      if (key?.objectId === selected?.objectId && key?.frame === selected?.frame) return;
      selected = key === null ? null : { objectId: key.objectId, frame: key.frame };
      sync();
    },
    get enabled() {
      return enabled;
    },
    setEnabled(next) {
      if (next === enabled) return;
      enabled = next;
      sync();
      changed();
    },
    get space() {
      return space;
    },
    setSpace(next) {
      if (next === space) return;
      space = next;
      controls?.setSpace(next);
      viewport.requestRender();
      changed();
    },
    onChange(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    get visible() {
      return visible;
    },
    get dragging() {
      return gesture !== null;
    },
    leave() {
      if (!visible) return false;
      // reset() puts the proxy back where the drag began and reports it as an objectChange, which
      // writes the starting rotation into the key within the same undo step.
      if (controls?.dragging) controls.reset();
      this.setEnabled(false);
      return true;
    },
    proxy,
    get controls() {
      return controls;
    },
    dispose() {
      unsubscribe();
      window.removeEventListener('pointerdown', onPressFirst, { capture: true });
      viewport.canvas.removeEventListener('pointermove', onMove);
      viewport.canvas.removeEventListener('pointerup', onRelease);
      viewport.canvas.removeEventListener('pointercancel', onRelease);
      listeners.clear();
      if (controls !== null) {
        if (controls.dragging) controls.dragging = false;
        endDrag();
        controls.detach();
        viewport.root.remove(controls.getHelper());
        controls.dispose();
      }
      viewport.root.remove(proxy);
      for (const geometry of geometries.values()) geometry.dispose();
      poseMaterial.dispose();
      viewport.requestRender();
    },
  };
}
