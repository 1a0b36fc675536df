/**
 * The Keyframes panel: a 2D drawing plane (a canvas) where key shapes are drawn and edited at
 * frames of the timeline, with onion skins of the inbetweens, the mode switch, the alignment
 * override and Reeves's moving points drawn as paths with draggable via handles. Pointer events
 * (mouse, pen and touch alike); every change is an edit of sim/inbetween/edits.ts committed
 * through the store (undo, link). What is drawn comes from model.ts.
 */
import type { Point2 } from '../../core/inbetween';
import {
  addKeyPoint,
  addKeyShape,
  addMovingPoint,
  keyframesOf,
  moveKeyPoint,
  nearestFraction,
  removeKeyShape,
  setAlignment,
  setInbetweenMode,
  setKeyClosed,
  setOnion,
  updateMovingPoint,
} from '../../sim/inbetween/edits';
import { KEYFRAME_LIMITS } from '../../sim/inbetween/limits';
import type { InbetweenMode } from '../../sim/inbetween/types';
import type { Scene } from '../../sim/scene';
import type { AppContext, Panel } from '../context';
import {
  button,
  checkbox,
  element,
  frameThrottle,
  labelled,
  PANEL_BUTTON,
  PANEL_LABEL,
  select,
} from '../dom';
import { createNumberField } from '../fields/number-field';
import { activeKeyIndex, hitTest, keyframesPicture, planeTransform, snap } from './model';
import { paintPicture } from './paint';

const MODES: readonly { value: InbetweenMode; label: string }[] = [
  { value: 'linear', label: 'Linear (same count)' },
  { value: 'control-points', label: 'Control points (smooth in time)' },
  { value: 'resampled', label: 'Resampled by arc length' },
  { value: 'reeves', label: 'Reeves (moving points)' },
];

type Gesture =
  | { kind: 'none' }
  | { kind: 'drag-point'; key: number; point: number; id: number }
  | { kind: 'drag-via'; movingPoint: number; via: number; id: number }
  | { kind: 'pick-a' }
  | { kind: 'pick-b'; onA: number; at: Point2 };

let gestureCount = 0;

export function mountKeyframesPanel(container: HTMLElement, context: AppContext): Panel {
  const { store } = context;
  const canvas = element('canvas', {
    className: 'keyframes__canvas',
    attributes: {
      'aria-label': 'Key shape drawing plane',
      role: 'img',
      width: '360',
      height: '360',
    },
  });
  const status = element('p', {
    className: 'keyframes__status',
    attributes: { 'aria-live': 'polite' },
  });
  const transform = planeTransform(360);
  let gesture: Gesture = { kind: 'none' };
  const frame = (): number => Math.round(context.getFrame());
  const commit = (next: Scene, coalesce?: string): void => {
    if (next === store.scene) return;
    const result = store.commit(next, coalesce ? { coalesce } : {});
    if (!result.ok) context.notify(result.message, 'error');
  };
  const controls = mountControls(context, commit, () => {
    gesture = { kind: 'pick-a' };
    draw.schedule();
  });
  container.append(
    element('p', {
      className: 'ml-hint',
      text: 'Add a key at this frame, then click the plane to place its points; drag a point to move it.',
    }),
    controls.element,
    canvas,
    status,
  );

  const pointer = (event: PointerEvent): Point2 => {
    const rect = canvas.getBoundingClientRect();
    return [
      ((event.clientX - rect.left) * transform.size) / rect.width,
      ((event.clientY - rect.top) * transform.size) / rect.height,
    ];
  };
  canvas.addEventListener('pointerdown', (event) => {
    const at = pointer(event);
    const plane = snap(transform.toPlane(at));
    const spec = keyframesOf(store.scene);
    const picture = keyframesPicture(spec, context.getFrame());
    if (gesture.kind === 'pick-a' || gesture.kind === 'pick-b') {
      gesture = pickMovingPoint(gesture, plane, context, commit);
      draw.schedule();
      return;
    }
    const via = hitTest(
      picture.viaHandles.map((h) => h.point),
      at,
      transform,
    );
    if (via !== null) {
      const handle = picture.viaHandles[via]!;
      const first = picture.viaHandles.findIndex((h) => h.movingPoint === handle.movingPoint);
      gesture = {
        kind: 'drag-via',
        movingPoint: handle.movingPoint,
        via: via - first,
        id: ++gestureCount,
      };
    } else {
      const key = activeKeyIndex(spec, context.getFrame());
      if (key === null || (picture.handles.length === 0 && spec.keys[key]!.frame !== frame())) {
        context.notify('Add a key at this frame first (the button above the plane).');
        return;
      }
      const hit = hitTest(picture.handles, at, transform);
      if (hit !== null) gesture = { kind: 'drag-point', key, point: hit, id: ++gestureCount };
      else commit(addKeyPoint(store.scene, key, plane));
    }
    canvas.setPointerCapture(event.pointerId);
    event.preventDefault();
  });
  canvas.addEventListener('pointermove', (event) => {
    const plane = snap(transform.toPlane(pointer(event)));
    if (gesture.kind === 'drag-point') {
      commit(
        moveKeyPoint(store.scene, gesture.key, gesture.point, plane),
        `key-point-${gesture.id}`,
      );
    } else if (gesture.kind === 'drag-via') {
      const m = keyframesOf(store.scene).movingPoints[gesture.movingPoint];
      if (m === undefined) return;
      const via = m.via.map((p, i) => (i === (gesture as { via: number }).via ? plane : p));
      commit(updateMovingPoint(store.scene, gesture.movingPoint, { via }), `via-${gesture.id}`);
    }
  });
  const end = (): void => {
    if (gesture.kind === 'drag-point' || gesture.kind === 'drag-via') gesture = { kind: 'none' };
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);

  const draw = frameThrottle(() => {
    const spec = keyframesOf(store.scene);
    const picture = keyframesPicture(spec, context.getFrame());
    const context2d = canvas.getContext('2d');
    if (context2d) paintPicture(context2d, picture, transform);
    const picking =
      gesture.kind === 'pick-a'
        ? ' Click the first key shape where the moving point starts.'
        : gesture.kind === 'pick-b'
          ? ' Now click the second key shape where it ends.'
          : '';
    status.textContent = picture.status + picking;
    controls.update(store.scene, context.getFrame());
  });
  draw.schedule();
  const unsubscribeStore = store.subscribe(() => draw.schedule());
  const unsubscribeFrame = context.onFrame(() => draw.schedule());
  return {
    dispose() {
      draw.cancel();
      unsubscribeStore();
      unsubscribeFrame();
      container.replaceChildren();
    },
  };
}

/** The two clicks of "add moving point": a place on the pair's first key, then on its second. */
function pickMovingPoint(
  gesture: Extract<Gesture, { kind: 'pick-a' | 'pick-b' }>,
  plane: Point2,
  context: AppContext,
  commit: (next: Scene) => void,
): Gesture {
  const scene = context.store.scene;
  const spec = keyframesOf(scene);
  const pair = Math.min(activeKeyIndex(spec, context.getFrame()) ?? 0, spec.keys.length - 2);
  if (pair < 0) {
    context.notify('A moving point joins two key shapes: add a second key first.');
    return { kind: 'none' };
  }
  if (gesture.kind === 'pick-a') {
    const near = nearestFraction(spec.keys[pair]!, plane);
    return near === null
      ? { kind: 'none' }
      : { kind: 'pick-b', onA: near.fraction, at: near.point };
  }
  const near = nearestFraction(spec.keys[pair + 1]!, plane);
  if (near === null) return { kind: 'none' };
  let next = addMovingPoint(scene, pair, gesture.onA, near.fraction);
  const index = keyframesOf(next).movingPoints.length - 1;
  const middle = snap([(gesture.at[0] + near.point[0]) / 2, (gesture.at[1] + near.point[1]) / 2]);
  next = updateMovingPoint(next, index, { via: [middle] });
  if (keyframesOf(next).mode !== 'reeves') next = setInbetweenMode(next, 'reeves');
  commit(next);
  context.notify('Moving point added: drag its middle handle to bend its path.');
  return { kind: 'none' };
}

interface Controls {
  readonly element: HTMLElement;
  update(scene: Scene, frame: number): void;
}

function mountControls(
  context: AppContext,
  commit: (next: Scene, coalesce?: string) => void,
  startMovingPoint: () => void,
): Controls {
  const { store } = context;
  const frame = (): number => Math.round(context.getFrame());
  const mode = select(MODES, (value) => commit(setInbetweenMode(store.scene, value)), 'ml-select');
  mode.dataset['field'] = 'inbetween-mode';
  const closed = checkbox((value) => {
    const key = activeKeyIndex(keyframesOf(store.scene), context.getFrame());
    if (key !== null) commit(setKeyClosed(store.scene, key, value));
  });
  const addKey = button(
    'Key at this frame',
    'Add a key shape at the current frame',
    () => commit(addKeyShape(store.scene, frame())),
    PANEL_BUTTON,
  );
  const removeKey = button(
    'Delete key',
    'Delete the key shape at the current frame',
    () => {
      const spec = keyframesOf(store.scene);
      const index = spec.keys.findIndex((k) => k.frame === frame());
      if (index >= 0) commit(removeKeyShape(store.scene, index));
    },
    PANEL_BUTTON,
  );
  const moving = button(
    'Add moving point',
    'Pair a point of this key with one of the next',
    startMovingPoint,
    PANEL_BUTTON,
  );
  const shift = button(
    'Shift start',
    'Pair the first key’s start with the next point of the second',
    () => {
      const spec = keyframesOf(store.scene);
      const current = spec.alignment ?? { offset: 0, reversed: false };
      commit(
        setAlignment(store.scene, { ...current, offset: (current.offset + 1) % spec.samples }),
      );
    },
    PANEL_BUTTON,
  );
  const reverse = button(
    'Reverse',
    'Walk the second key the other way round',
    () => {
      const current = keyframesOf(store.scene).alignment ?? { offset: 0, reversed: false };
      commit(setAlignment(store.scene, { ...current, reversed: !current.reversed }));
    },
    PANEL_BUTTON,
  );
  const auto = button(
    'Least squares',
    'Use the alignment of least squared distance',
    () => commit(setAlignment(store.scene, null)),
    PANEL_BUTTON,
  );
  const onionCount = createNumberField({
    label: 'onion skins',
    field: 'onion-count',
    min: 0,
    max: KEYFRAME_LIMITS.onionSkins,
    integer: true,
    apply: (count) =>
      store.commit(setOnion(store.scene, { ...keyframesOf(store.scene).onion, count })),
  });
  const faintness = createNumberField({
    label: 'faintness',
    field: 'onion-faintness',
    min: 0,
    max: 1,
    apply: (value) =>
      store.commit(setOnion(store.scene, { ...keyframesOf(store.scene).onion, faintness: value })),
  });
  const root = element('div', {
    className: 'keyframes__controls',
    children: [
      labelled('mode', mode, PANEL_LABEL),
      element('div', {
        className: 'ml-row',
        children: [addKey, removeKey, labelled('closed', closed, PANEL_LABEL)],
      }),
      element('div', { className: 'ml-row', children: [moving, shift, reverse, auto] }),
      element('div', { className: 'ml-row', children: [onionCount.element, faintness.element] }),
    ],
  });
  return {
    element: root,
    update(scene, at) {
      const spec = keyframesOf(scene);
      mode.value = spec.mode;
      const key = activeKeyIndex(spec, at);
      closed.checked = key !== null && spec.keys[key]!.closed;
      closed.disabled = key === null;
      removeKey.disabled = !spec.keys.some((k) => k.frame === Math.round(at));
      onionCount.show(spec.onion.count);
      faintness.show(spec.onion.faintness);
    },
  };
}
