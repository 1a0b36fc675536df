/**
 * The orientation panel: how the selected object (else the first) turns as it moves. The user
 * picks the mode (interpolate keys, or face along the path), the interpolation method (lerp,
 * nlerp, slerp, squad, Bézier), the short or the long path, and whether lerp / nlerp / slerp
 * ghosts are shown beside the object; adds keys at the current frame (from the object's current
 * orientation), selects, edits (key-editor.ts) and deletes them; applies the
 * lecture's demonstrations as presets; and reads the plots of angle, angular speed and |q|
 * against frames, with the shared cursor at the current frame. The selected key can also be
 * turned with the rotate gizmo in the 3D view (the context's `orientationGizmo`): the panel tells
 * it which key is selected, and offers its on/off switch and its axes.
 *
 * Every change is one commit to the store: undoable, and part of the link.
 */
import { evaluateObject } from '../../sim/evaluate';
import type { MovingObject, OrientationMethod } from '../../sim/scene';
import { clampFrame } from '../../sim/timeline';
import {
  GHOST_METHODS,
  METHOD_COLORS,
  METHOD_DESCRIPTIONS,
  METHOD_LABELS,
  ORIENTATION_METHODS,
} from '../../sim/orientation/palette';
import { angleFrom } from '../../core/rotation/rotation-vector';
import { orientationAt } from '../../sim/orientation/paths';
import type { AppContext, Panel } from '../context';
import { button, checkbox, element, labelled, PANEL_BUTTON, PANEL_LABEL } from '../dom';
import {
  moveKey,
  panelObject,
  putKey,
  removeKey,
  setField,
  setKeyRotation,
  withOrientation,
} from '../../sim/orientation/edits';
import { createKeyEditor } from './key-editor';
import { createOrientationPlots, orientationCurves, type OrientationCurves } from './plots';
import { ORIENTATION_PRESETS } from '../../sim/orientation/presets';

const DEGREES_PER_RADIAN = 180 / Math.PI;

export function mountOrientationPanel(container: HTMLElement, ctx: AppContext): Panel {
  const root = element('section', { className: 'ml-panel orientation-panel' });
  root.setAttribute('aria-label', 'Orientation');
  const heading = element('h2', { text: 'Orientation' });
  const objectLine = element('p', { className: 'ml-note' });
  const empty = element('p', {
    text: 'There is no moving object yet: add one to the scene to key its orientation.',
    className: 'ml-note',
  });
  const body = element('div');
  body.classList.add('ml-contents');
  root.append(heading, objectLine, empty, body);
  container.append(root);

  let object: MovingObject | null = null;
  let selectedFrame: number | null = null;

  const change = (edit: Parameters<typeof withOrientation>[2]): void => {
    if (!object) return;
    const id = object.id;
    ctx.store.update((scene) => withOrientation(scene, id, edit));
  };

  // Mode, method, path, ghosts.
  const modeSelect = element('select');
  for (const [value, label] of [
    ['keys', 'Interpolate orientation keys'],
    ['tangent', 'Face along the path (tangent)'],
  ] as const) {
    const option = element('option', { text: label });
    option.value = value;
    modeSelect.append(option);
  }
  modeSelect.addEventListener('change', () =>
    change((spec) => setField(spec, 'mode', modeSelect.value as 'keys' | 'tangent')),
  );
  const methodSelect = element('select');
  for (const method of ORIENTATION_METHODS) {
    const option = element('option', { text: METHOD_LABELS[method] });
    option.value = method;
    methodSelect.append(option);
  }
  methodSelect.addEventListener('change', () =>
    change((spec) => setField(spec, 'method', methodSelect.value as OrientationMethod)),
  );
  const methodNote = element('p', { className: 'ml-note' });
  const longPath = checkbox((checked) => change((spec) => setField(spec, 'longPath', checked)));
  const ghosts = checkbox((checked) => change((spec) => setField(spec, 'ghosts', checked)));
  const legend = element('ul', { className: 'orientation-legend' });
  legend.setAttribute('aria-label', 'Ghost colours');
  for (const method of GHOST_METHODS) {
    const item = element('li');
    const swatch = element('span');
    swatch.classList.add('ml-swatch');
    // The colour is the sim palette's (the ghosts in the 3D view use the same).
    swatch.style.setProperty('--swatch', METHOD_COLORS[method]);
    item.append(
      swatch,
      element('strong', { text: `${METHOD_LABELS[method]}: ` }),
      element('span', { text: METHOD_DESCRIPTIONS[method], className: 'ml-note' }),
    );
    legend.append(item);
  }
  const controls = element('div');
  controls.classList.add('ml-stack');
  controls.append(
    labelled('Mode ', modeSelect, PANEL_LABEL),
    labelled('Method ', methodSelect, PANEL_LABEL),
    methodNote,
    labelled(' Take the long way round (q₂ → −q₂)', longPath, PANEL_LABEL),
    labelled(' Show lerp, nlerp and slerp ghosts', ghosts, PANEL_LABEL),
    legend,
  );
  // The checkbox goes before its text.
  for (const input of [longPath, ghosts]) input.parentElement?.prepend(input);

  // Presets.
  const presets = element('div', { className: 'ml-row' });
  presets.setAttribute('role', 'group');
  presets.setAttribute('aria-label', 'Presets');
  const presetNote = element('p', { className: 'ml-note' });
  for (const preset of ORIENTATION_PRESETS) {
    const node = button(
      preset.label,
      preset.description,
      () => {
        if (!object) return;
        const frames = ctx.store.scene.timeline.frames;
        selectedFrame = null;
        change(() => preset.spec(frames));
        render();
        presetNote.textContent = preset.description;
        ctx.notify(`Preset: ${preset.label}`, 'info');
      },
      PANEL_BUTTON,
    );
    presets.append(node);
  }

  // Keys.
  const keyList = element('ol', { className: 'orientation-keys' });
  keyList.setAttribute('aria-label', 'Orientation keys');
  const addButton = button(
    'Add key at current frame',
    'Add an orientation key at the current frame, from the object’s orientation now',
    () => addKey(),
    PANEL_BUTTON,
  );
  const deleteButton = button(
    'Delete selected key',
    'Delete the selected orientation key',
    () => deleteKey(),
    PANEL_BUTTON,
  );
  const keyButtons = element('div', { className: 'ml-row' });
  keyButtons.append(addButton, deleteButton);
  const keyNote = element('p', { className: 'ml-note' });

  const editor = createKeyEditor({
    moveKey(from, to) {
      if (!object) return null;
      const moved = moveKey(object.orientation, from, to);
      if (moved === null)
        return `There is already a key at frame ${to}: delete it first or pick another frame.`;
      selectedFrame = to;
      change(() => moved);
      return null;
    },
    setRotation(frame, q) {
      change((spec) => setKeyRotation(spec, frame, q));
    },
  });

  // The rotate gizmo in the 3D view, when the app has one.
  const gizmo = ctx.orientationGizmo;
  const gizmoOn = checkbox((checked) => gizmo?.setEnabled(checked));
  const gizmoSpace = element('select');
  gizmoSpace.setAttribute('aria-label', 'Gizmo axes');
  for (const [value, label] of [
    ['local', 'the key’s own axes'],
    ['world', 'the world’s x, y, z'],
  ] as const) {
    const option = element('option', { text: label });
    option.value = value;
    gizmoSpace.append(option);
  }
  gizmoSpace.addEventListener('change', () =>
    gizmo?.setSpace(gizmoSpace.value as 'local' | 'world'),
  );
  const gizmoControls = element('div', { className: 'orientation-gizmo-controls' });
  gizmoControls.classList.add('ml-stack');
  gizmoControls.append(
    labelled(' Rotate gizmo in the 3D view (R; Esc leaves it)', gizmoOn, PANEL_LABEL),
    labelled('Rings about ', gizmoSpace, PANEL_LABEL),
    element('p', {
      text: 'Drag a ring to turn the selected key about that axis, the outer ring to turn it about the line of sight, inside the rings to turn it freely. The gizmo sits where the object is at the key’s frame. One drag is one undo step.',
      className: 'ml-note',
    }),
  );
  gizmoOn.parentElement?.prepend(gizmoOn);
  gizmoControls.hidden = gizmo === undefined;
  const showGizmo = (): void => {
    if (!gizmo) return;
    gizmoOn.checked = gizmo.enabled;
    gizmoSpace.value = gizmo.space;
    gizmoSpace.disabled = !gizmo.enabled;
  };
  showGizmo();
  let gizmoKey: { objectId: string; frame: number } | null = null;
  /** Tells the gizmo the selected key, when it changed. */
  const selectGizmoKey = (next: { objectId: string; frame: number } | null): void => {
    if (next?.objectId === gizmoKey?.objectId && next?.frame === gizmoKey?.frame) return;
    gizmoKey = next;
    gizmo?.selectKey(next);
  };

  const readout = element('p', { className: 'orientation-readout' });
  const plotsHost = element('div');
  const plots = createOrientationPlots(plotsHost);
  const plotHint = element('p', { className: 'ml-note' });

  body.append(
    element('h3', { text: 'Interpolation' }),
    controls,
    element('h3', { text: 'Presets' }),
    presets,
    presetNote,
    element('h3', { text: 'Keys' }),
    keyList,
    keyButtons,
    keyNote,
    editor.element,
    gizmoControls,
    element('h3', { text: 'Compare the methods' }),
    readout,
    plotHint,
    plotsHost,
  );

  function addKey(): void {
    if (!object) return;
    const scene = ctx.store.scene;
    const frame = Math.round(clampFrame(scene.timeline, ctx.getFrame()));
    const spec = object.orientation;
    const keyed = spec.mode === 'keys' && spec.keys.length > 0;
    // The object's orientation now: interpolated between its keys, or facing along the path.
    const q = keyed
      ? orientationAt(spec, frame, spec.method)!.rotation
      : evaluateObject(scene, object, frame).orientation;
    const existed = spec.keys.some((k) => k.frame === frame);
    selectedFrame = frame;
    change((current) => setField(putKey(current, { frame, q }), 'mode', 'keys'));
    keyNote.textContent = existed
      ? `Key at frame ${frame} set to the orientation now.`
      : `Key added at frame ${frame}.`;
  }

  function deleteKey(): void {
    if (!object || selectedFrame === null) return;
    const keys = object.orientation.keys;
    const index = keys.findIndex((k) => k.frame === selectedFrame);
    if (index < 0) return;
    const frame = selectedFrame;
    selectedFrame = keys[index + 1]?.frame ?? keys[index - 1]?.frame ?? null;
    change((spec) => removeKey(spec, frame));
    keyNote.textContent = `Key at frame ${frame} deleted.`;
  }

  let curves: OrientationCurves | null = null;
  let curvesFor: { spec: unknown; frames: number } | null = null;

  function render(): void {
    const scene = ctx.store.scene;
    const previousId = object?.id ?? null;
    object = panelObject(scene, ctx.getSelection().objectId);
    // Another object: its keys are other keys.
    if ((object?.id ?? null) !== previousId) selectedFrame = null;
    empty.hidden = object !== null;
    body.hidden = object === null;
    if (!object) {
      objectLine.textContent = '';
      selectGizmoKey(null);
      return;
    }
    const spec = object.orientation;
    objectLine.textContent = `Object: ${object.name}`;
    modeSelect.value = spec.mode;
    methodSelect.value = spec.method;
    methodNote.textContent = METHOD_DESCRIPTIONS[spec.method];
    longPath.checked = spec.longPath;
    ghosts.checked = spec.ghosts;
    legend.hidden = !spec.ghosts;

    if (selectedFrame !== null && !spec.keys.some((k) => k.frame === selectedFrame))
      selectedFrame = null;
    keyList.replaceChildren(
      ...spec.keys.map((key, i) => {
        const item = element('li');
        const angle = angleFrom(spec.keys[0]!.q, key.q) * DEGREES_PER_RADIAN;
        const pick = button(
          `frame ${key.frame}${i === 0 ? ' (first key)' : ` · ${angle.toFixed(1)}° from the first`}`,
          `Select the key at frame ${key.frame}`,
          () => {
            selectedFrame = key.frame;
            render();
          },
          PANEL_BUTTON,
        );
        pick.setAttribute('aria-pressed', String(key.frame === selectedFrame));
        item.append(pick);
        return item;
      }),
    );
    if (spec.keys.length === 0)
      keyList.append(element('li', { text: 'No keys yet.', className: 'ml-note' }));
    deleteButton.disabled = selectedFrame === null;
    selectGizmoKey(selectedFrame === null ? null : { objectId: object.id, frame: selectedFrame });
    editor.show(spec.keys.find((k) => k.frame === selectedFrame) ?? null, scene.timeline.frames);

    if (!curvesFor || curvesFor.spec !== spec || curvesFor.frames !== scene.timeline.frames) {
      curvesFor = { spec, frames: scene.timeline.frames };
      curves = spec.keys.length >= 2 ? orientationCurves(spec, scene.timeline.frames) : null;
      plots.setCurves(
        curves,
        scene.timeline.frames,
        spec.keys.map((k) => k.frame),
      );
    }
    plotHint.textContent =
      spec.mode !== 'keys'
        ? 'The object faces along the path; switch the mode to keys (or add a key) to interpolate.'
        : spec.keys.length < 2
          ? 'Add at least two keys to compare the methods.'
          : 'All methods on the same keys; the object itself uses the method chosen above.';
    renderFrame(ctx.getFrame());
  }

  function renderFrame(frame: number): void {
    plots.setCursor(frame);
    if (!object || !curves) {
      readout.textContent = '';
      return;
    }
    const spec = object.orientation;
    const at = clampFrame(ctx.store.scene.timeline, frame);
    const first = spec.keys[0]!.q;
    const parts = GHOST_METHODS.map((method) => {
      const state = orientationAt(spec, at, method)!;
      return `${METHOD_LABELS[method]} ${(angleFrom(first, state.rotation) * DEGREES_PER_RADIAN).toFixed(1)}°`;
    });
    const lerp = orientationAt(spec, at, 'lerp')!;
    readout.textContent = `Frame ${at.toFixed(0)}, angle from the first key: ${parts.join(', ')}; |q| of lerp ${lerp.norm.toFixed(3)}.`;
  }

  const unsubscribe = [
    ctx.store.subscribe(() => render()),
    ctx.onSelection(() => render()),
    ctx.onFrame((frame) => renderFrame(frame)),
    gizmo?.onChange(showGizmo) ?? (() => undefined),
  ];
  render();

  return {
    dispose() {
      for (const stop of unsubscribe) stop();
      // The gizmo turns the panel's selected key: with the panel closed there is none.
      selectGizmoKey(null);
      plots.dispose();
      root.remove();
    },
  };
}
