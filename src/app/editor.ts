/**
 * Pointer editing in the 3D view, with pointer events throughout so mouse, touch and pen all
 * work. Press on a handle: select the point and drag it on the plane through it parallel to the
 * work plane (with Shift, on the plane facing the camera, to move it in depth). Press elsewhere:
 * the orbit camera takes over. In draw mode a click (a press that did not move) on the work plane
 * appends a point to the active curve. A whole drag is one undo step (coalesced in the store).
 *
 * A Hermite curve's tangent handles (at P + T/3, see scene/curves/curve-layer.ts) drag the same way: the tip
 * moves on the plane through it (Shift: facing the camera) and the tangent becomes 3(tip − P).
 * The first change writes the derived tangents into the spec (setTangent materializes them), so
 * only the dragged one moves, within the same undo step. Point handles win over tangent handles
 * when both are under the pointer: a tangent can be shortened to nothing, its point cannot be
 * hidden behind it.
 */
import { Plane, Vector2 } from 'three';
import type { Vec3 } from '../core/vector';
import type { SceneStore } from '../sim/store';
import { tangentHandlesOf } from '../scene/curves/curve-layer';
import type { Viewport } from '../scene/viewport';
import {
  cameraFacingPlane,
  nearestPointOnScreen,
  pointerOnPlane,
  workPlaneThrough,
} from '../scene/curves/work-plane';
import type { EditorState } from '../ui/editor-state';
import { activeCurveId, addPoint, movePoint, setTangent } from '../sim/curves/edits';
import { SCENE_LIMITS } from '../sim/schema';

/** A press that moves less than this (CSS pixels) is a click, not an orbit or a drag. */
const CLICK_SLOP_PIXELS = 5;
/** Pick radius by pointer kind: a fingertip needs a bigger target than a mouse. */
const PICK_RADIUS: Record<string, number> = { mouse: 10, pen: 14, touch: 24 };

/** What a press grabbed: point `index` of a curve, or the tangent handle of that point. */
interface HandlePick {
  readonly curveId: string;
  readonly index: number;
  readonly kind: 'point' | 'tangent';
}

interface Drag {
  readonly pointerId: number;
  readonly curveId: string;
  readonly index: number;
  readonly kind: 'point' | 'tangent';
  readonly plane: Plane;
  /** Handle minus where the pointer ray first met the plane, so the handle does not jump. */
  readonly offset: Vec3;
  readonly key: string;
  moved: boolean;
}

export function attachEditor(
  viewport: Viewport,
  store: SceneStore,
  editor: EditorState,
  notify: (message: string, kind?: 'info' | 'error') => void,
): () => void {
  const canvas = viewport.canvas;
  const ndc = new Vector2();
  let drag: Drag | null = null;
  let press: { pointerId: number; x: number; y: number } | null = null;
  let gestures = 0;

  const pickHandle = (event: PointerEvent): HandlePick | null => {
    viewport.pointerToNdc(event.clientX, event.clientY, ndc);
    const rect = canvas.getBoundingClientRect();
    const radius = PICK_RADIUS[event.pointerType] ?? PICK_RADIUS.mouse!;
    // The active curve first, so overlapping handles of two curves pick the one being edited.
    const active = activeCurveId(store.scene, editor.selection.curveId);
    const ordered = [...store.scene.curves].sort((a, b) =>
      a.id === active ? -1 : b.id === active ? 1 : 0,
    );
    for (const curve of ordered) {
      const index = nearestPointOnScreen(curve.points, viewport.camera, ndc, rect, radius);
      if (index !== null) return { curveId: curve.id, index, kind: 'point' };
    }
    // No point under the pointer: a tangent handle of a Hermite curve (the active curve first).
    for (const curve of ordered) {
      const tips = tangentHandlesOf(curve);
      const index = nearestPointOnScreen(tips, viewport.camera, ndc, rect, radius);
      if (index !== null) return { curveId: curve.id, index, kind: 'tangent' };
    }
    return null;
  };

  /** Where the grabbed handle is now: the point, or its tangent handle P + T/3. */
  const handlePosition = (pick: HandlePick): Vec3 | null => {
    const curve = store.scene.curves.find((c) => c.id === pick.curveId);
    if (curve === undefined) return null;
    const position =
      pick.kind === 'point' ? curve.points[pick.index] : tangentHandlesOf(curve)[pick.index];
    return position ?? null;
  };

  const selectedPoint = (): Vec3 | null => {
    const { curveId, pointIndex } = editor.selection;
    if (curveId === null || pointIndex === null) return null;
    return store.scene.curves.find((c) => c.id === curveId)?.points[pointIndex] ?? null;
  };

  const onPointerDown = (event: PointerEvent): void => {
    if (event.button !== 0 || drag !== null) return;
    const handle = pickHandle(event);
    if (handle === null) {
      press = { pointerId: event.pointerId, x: event.clientX, y: event.clientY };
      return;
    }
    const point = handlePosition(handle);
    if (point === null) return;
    // Keep the orbit controls from seeing this press: it is a drag of the handle.
    viewport.controls.enabled = false;
    event.stopPropagation();
    event.preventDefault();
    // A tangent belongs to its point: grabbing it selects the point (the inspector shows both).
    editor.select({ curveId: handle.curveId, pointIndex: handle.index });
    const plane = event.shiftKey
      ? cameraFacingPlane(viewport.camera, point)
      : workPlaneThrough(store.scene.view.workPlane, point);
    viewport.pointerToNdc(event.clientX, event.clientY, ndc);
    const hit = pointerOnPlane(viewport.camera, ndc, plane);
    gestures += 1;
    drag = {
      pointerId: event.pointerId,
      curveId: handle.curveId,
      index: handle.index,
      kind: handle.kind,
      plane,
      offset: hit ? [point[0] - hit[0], point[1] - hit[1], point[2] - hit[2]] : [0, 0, 0],
      key: `drag-${gestures}`,
      moved: false,
    };
    canvas.setPointerCapture(event.pointerId);
  };

  const onPointerMove = (event: PointerEvent): void => {
    if (drag === null || event.pointerId !== drag.pointerId) return;
    viewport.pointerToNdc(event.clientX, event.clientY, ndc);
    const hit = pointerOnPlane(viewport.camera, ndc, drag.plane);
    if (hit === null) return;
    const point: Vec3 = [hit[0] + drag.offset[0], hit[1] + drag.offset[1], hit[2] + drag.offset[2]];
    if (point.some((c) => Math.abs(c) > SCENE_LIMITS.coordinate)) return;
    const { curveId, index, key } = drag;
    if (drag.kind === 'tangent') {
      const base = store.scene.curves.find((c) => c.id === curveId)?.points[index];
      if (base === undefined) return;
      const tangent: Vec3 = [
        3 * (point[0] - base[0]),
        3 * (point[1] - base[1]),
        3 * (point[2] - base[2]),
      ];
      if (tangent.some((c) => Math.abs(c) > SCENE_LIMITS.coordinate)) return;
      drag.moved = true;
      store.update((scene) => setTangent(scene, curveId, index, tangent), { coalesce: key });
      return;
    }
    drag.moved = true;
    store.update((scene) => movePoint(scene, curveId, index, point), { coalesce: key });
  };

  const endDrag = (event: PointerEvent): void => {
    if (drag === null || event.pointerId !== drag.pointerId) return;
    if (canvas.hasPointerCapture(event.pointerId)) canvas.releasePointerCapture(event.pointerId);
    drag = null;
    viewport.controls.enabled = true;
    store.endGesture();
  };

  const onPointerUp = (event: PointerEvent): void => {
    if (drag !== null) {
      endDrag(event);
      return;
    }
    if (press === null || press.pointerId !== event.pointerId) return;
    const moved = Math.hypot(event.clientX - press.x, event.clientY - press.y);
    press = null;
    if (moved > CLICK_SLOP_PIXELS) return;
    if (!editor.drawMode) {
      editor.select({ pointIndex: null });
      return;
    }
    const through = editor.planeThroughSelected ? selectedPoint() : null;
    const plane = workPlaneThrough(store.scene.view.workPlane, through);
    viewport.pointerToNdc(event.clientX, event.clientY, ndc);
    const hit = pointerOnPlane(viewport.camera, ndc, plane);
    if (hit === null) {
      notify('The work plane is edge-on from here: turn the view, or choose another plane.');
      return;
    }
    const added = addPoint(store.scene, editor.selection.curveId, hit);
    if (added === null) {
      notify(`A curve holds at most ${SCENE_LIMITS.pointsPerCurve} points.`, 'error');
      return;
    }
    store.commit(added.scene);
    editor.select({ curveId: added.curveId, pointIndex: added.index });
  };

  const onPointerCancel = (event: PointerEvent): void => {
    press = null;
    endDrag(event);
  };

  const container = canvas.parentElement ?? canvas;
  // Capture phase on the container: decide before OrbitControls (on the canvas) sees the press.
  container.addEventListener('pointerdown', onPointerDown, { capture: true });
  canvas.addEventListener('pointermove', onPointerMove);
  canvas.addEventListener('pointerup', onPointerUp);
  canvas.addEventListener('pointercancel', onPointerCancel);
  const updateCursor = (): void => {
    canvas.classList.toggle('viewport__canvas--draw', editor.drawMode);
  };
  const unsubscribe = editor.subscribe(updateCursor);
  updateCursor();

  return () => {
    unsubscribe();
    container.removeEventListener('pointerdown', onPointerDown, { capture: true });
    canvas.removeEventListener('pointermove', onPointerMove);
    canvas.removeEventListener('pointerup', onPointerUp);
    canvas.removeEventListener('pointercancel', onPointerCancel);
  };
}
