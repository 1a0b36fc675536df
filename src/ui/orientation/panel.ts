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
 * This file is the DOM part, as small builders; the texts and what each key input does are the
 * view model, model.ts. Every change is one commit to the store: undoable, and part of the link.
 */
import type { MovingObject, OrientationMethod, OrientationSpec } from '../../sim/scene';
import { clampFrame } from '../../sim/timeline';
import {
  GHOST_METHODS,
  METHOD_COLORS,
  METHOD_DESCRIPTIONS,
  METHOD_LABELS,
  ORIENTATION_METHODS,
} from '../../sim/orientation/palette';
import type { AppContext, Panel } from '../context';
import { button, checkbox, element, labelled, PANEL_BUTTON, PANEL_LABEL } from '../dom';
import {
  moveKey,
  panelObject,
  setField,
  setKeyRotation,
  withOrientation,
} from '../../sim/orientation/edits';
import { createKeyEditor } from './key-editor';
import { createOrientationPlots, orientationCurves, type OrientationCurves } from './plots';
import { ORIENTATION_PRESETS, type OrientationPreset } from '../../sim/orientation/presets';
import {
  addKeyAction,
  deleteKeyAction,
  keptSelection,
  keyItems,
  plotHint,
  readoutText,
  type KeyAction,
} from './model';

type Change = (edit: Parameters<typeof withOrientation>[2]) => void;

function selectOf<V extends string>(
  entries: readonly (readonly [V, string])[],
  onChange: (value: V) => void,
): HTMLSelectElement {
  const select = element('select');
  for (const [value, label] of entries) {
    const option = element('option', { text: label });
    option.value = value;
    select.append(option);
  }
  select.addEventListener('change', () => onChange(select.value as V));
  return select;
}

function ghostLegend(): HTMLElement {
  const legend = element('ul', {
    className: 'orientation-legend',
    attributes: { 'aria-label': 'Ghost colours' },
  });
  for (const method of GHOST_METHODS) {
    const swatch = element('span', { className: 'ml-swatch' });
    // The colour is the sim palette's (the ghosts in the 3D view use the same).
    swatch.style.setProperty('--swatch', METHOD_COLORS[method]);
    legend.append(
      element('li', {
        children: [
          swatch,
          element('strong', { text: `${METHOD_LABELS[method]}: ` }),
          element('span', { text: METHOD_DESCRIPTIONS[method], className: 'ml-note' }),
        ],
      }),
    );
  }
  return legend;
}

/** Mode, method, path and ghosts. */
function interpolationControls(change: Change) {
  const modeSelect = selectOf(
    [
      ['keys', 'Interpolate orientation keys'],
      ['tangent', 'Face along the path (tangent)'],
    ] as const,
    (mode) => change((spec) => setField(spec, 'mode', mode)),
  );
  const methodSelect = selectOf<OrientationMethod>(
    ORIENTATION_METHODS.map((method) => [method, METHOD_LABELS[method]] as const),
    (method) => change((spec) => setField(spec, 'method', method)),
  );
  const methodNote = element('p', { className: 'ml-note' });
  const longPath = checkbox((checked) => change((spec) => setField(spec, 'longPath', checked)));
  const ghosts = checkbox((checked) => change((spec) => setField(spec, 'ghosts', checked)));
  const legend = ghostLegend();
  const controls = element('div', {
    className: 'ml-stack',
    children: [
      labelled('Mode ', modeSelect, PANEL_LABEL),
      labelled('Method ', methodSelect, PANEL_LABEL),
      methodNote,
      labelled(' Take the long way round (q₂ → −q₂)', longPath, PANEL_LABEL),
      labelled(' Show lerp, nlerp and slerp ghosts', ghosts, PANEL_LABEL),
      legend,
    ],
  });
  // The checkbox goes before its text.
  for (const input of [longPath, ghosts]) input.parentElement?.prepend(input);
  return {
    element: controls,
    show(spec: OrientationSpec): void {
      modeSelect.value = spec.mode;
      methodSelect.value = spec.method;
      methodNote.textContent = METHOD_DESCRIPTIONS[spec.method];
      longPath.checked = spec.longPath;
      ghosts.checked = spec.ghosts;
      legend.hidden = !spec.ghosts;
    },
  };
}

function presetRow(apply: (preset: OrientationPreset) => void): HTMLElement {
  return element('div', {
    className: 'ml-row',
    attributes: { role: 'group', 'aria-label': 'Presets' },
    children: ORIENTATION_PRESETS.map((preset) =>
      button(preset.label, preset.description, () => apply(preset), PANEL_BUTTON),
    ),
  });
}

type GizmoKey = { objectId: string; frame: number } | null;

/** The rotate gizmo's switch and axes, and the key it turns (told only when it changed). */
function gizmoControls(gizmo: AppContext['orientationGizmo']) {
  const gizmoOn = checkbox((checked) => gizmo?.setEnabled(checked));
  const gizmoSpace = selectOf(
    [
      ['local', 'the key’s own axes'],
      ['world', 'the world’s x, y, z'],
    ] as const,
    (space) => gizmo?.setSpace(space),
  );
  gizmoSpace.setAttribute('aria-label', 'Gizmo axes');
  const controls = element('div', {
    className: 'orientation-gizmo-controls ml-stack',
    children: [
      labelled(' Rotate gizmo in the 3D view (R; Esc leaves it)', gizmoOn, PANEL_LABEL),
      labelled('Rings about ', gizmoSpace, PANEL_LABEL),
      element('p', {
        text: 'Drag a ring to turn the selected key about that axis, the outer ring to turn it about the line of sight, inside the rings to turn it freely. The gizmo sits where the object is at the key’s frame. One drag is one undo step.',
        className: 'ml-note',
      }),
    ],
  });
  gizmoOn.parentElement?.prepend(gizmoOn);
  controls.hidden = gizmo === undefined;
  const show = (): void => {
    if (!gizmo) return;
    gizmoOn.checked = gizmo.enabled;
    gizmoSpace.value = gizmo.space;
    gizmoSpace.disabled = !gizmo.enabled;
  };
  show();
  let gizmoKey: GizmoKey = null;
  return {
    element: controls,
    show,
    selectKey(next: GizmoKey): void {
      if (next?.objectId === gizmoKey?.objectId && next?.frame === gizmoKey?.frame) return;
      gizmoKey = next;
      gizmo?.selectKey(next);
    },
  };
}

/** The key list's items: a toggle button per key (pressed when selected), or 'No keys yet.'. */
function keyListItems(
  spec: OrientationSpec,
  selected: number | null,
  pick: (frame: number) => void,
): HTMLLIElement[] {
  if (spec.keys.length === 0)
    return [element('li', { text: 'No keys yet.', className: 'ml-note' })];
  return keyItems(spec).map((item) => {
    const node = button(
      item.label,
      `Select the key at frame ${item.frame}`,
      () => pick(item.frame),
      PANEL_BUTTON,
    );
    node.setAttribute('aria-pressed', String(item.frame === selected));
    return element('li', { children: [node] });
  });
}

/** The selected key's editor: a move to a frame that has a key is refused with a message. */
function keyEditorOf(
  currentSpec: () => OrientationSpec | null,
  select: (frame: number) => void,
  change: Change,
) {
  return createKeyEditor({
    moveKey(from, to) {
      const spec = currentSpec();
      if (!spec) return null;
      const moved = moveKey(spec, from, to);
      if (moved === null)
        return `There is already a key at frame ${to}: delete it first or pick another frame.`;
      select(to);
      change(() => moved);
      return null;
    },
    setRotation: (frame, q) => change((spec) => setKeyRotation(spec, frame, q)),
  });
}

export function mountOrientationPanel(container: HTMLElement, ctx: AppContext): Panel {
  const objectLine = element('p', { className: 'ml-note' });
  const empty = element('p', {
    text: 'There is no moving object yet: add one to the scene to key its orientation.',
    className: 'ml-note',
  });
  const body = element('div', { className: 'ml-contents' });
  const root = element('section', {
    className: 'ml-panel orientation-panel',
    attributes: { 'aria-label': 'Orientation' },
    children: [element('h2', { text: 'Orientation' }), objectLine, empty, body],
  });
  container.append(root);

  let object: MovingObject | null = null;
  let selectedFrame: number | null = null;
  const change: Change = (edit) => {
    if (!object) return;
    const id = object.id;
    ctx.store.update((scene) => withOrientation(scene, id, edit));
  };
  const act = (action: KeyAction | null): void => {
    if (!action) return;
    selectedFrame = action.selected;
    change(action.edit);
    keyNote.textContent = action.note;
  };

  const interpolation = interpolationControls(change);
  const presetNote = element('p', { className: 'ml-note' });
  const presets = presetRow((preset) => {
    if (!object) return;
    const frames = ctx.store.scene.timeline.frames;
    selectedFrame = null;
    change(() => preset.spec(frames));
    render();
    presetNote.textContent = preset.description;
    ctx.notify(`Preset: ${preset.label}`, 'info');
  });
  const keyList = element('ol', {
    className: 'orientation-keys',
    attributes: { 'aria-label': 'Orientation keys' },
  });
  const addButton = button(
    'Add key at current frame',
    'Add an orientation key at the current frame, from the object’s orientation now',
    () => object && act(addKeyAction(ctx.store.scene, object, ctx.getFrame())),
    PANEL_BUTTON,
  );
  const deleteButton = button(
    'Delete selected key',
    'Delete the selected orientation key',
    () => object && act(deleteKeyAction(object.orientation, selectedFrame)),
    PANEL_BUTTON,
  );
  const keyNote = element('p', { className: 'ml-note' });
  const editor = keyEditorOf(
    () => object?.orientation ?? null,
    (frame) => (selectedFrame = frame),
    change,
  );
  const gizmo = gizmoControls(ctx.orientationGizmo);
  const readout = element('p', { className: 'orientation-readout' });
  const plotsHost = element('div');
  const plots = createOrientationPlots(plotsHost);
  const plotHintLine = element('p', { className: 'ml-note' });

  body.append(
    element('h3', { text: 'Interpolation' }),
    interpolation.element,
    element('h3', { text: 'Presets' }),
    presets,
    presetNote,
    element('h3', { text: 'Keys' }),
    keyList,
    element('div', { className: 'ml-row', children: [addButton, deleteButton] }),
    keyNote,
    editor.element,
    gizmo.element,
    element('h3', { text: 'Compare the methods' }),
    readout,
    plotHintLine,
    plotsHost,
  );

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
      gizmo.selectKey(null);
      return;
    }
    const spec = object.orientation;
    const frames = scene.timeline.frames;
    objectLine.textContent = `Object: ${object.name}`;
    interpolation.show(spec);
    selectedFrame = keptSelection(spec, selectedFrame);
    keyList.replaceChildren(
      ...keyListItems(spec, selectedFrame, (frame) => {
        selectedFrame = frame;
        render();
      }),
    );
    deleteButton.disabled = selectedFrame === null;
    gizmo.selectKey(selectedFrame === null ? null : { objectId: object.id, frame: selectedFrame });
    editor.show(spec.keys.find((k) => k.frame === selectedFrame) ?? null, frames);
    if (!curvesFor || curvesFor.spec !== spec || curvesFor.frames !== frames) {
      curvesFor = { spec, frames };
      curves = spec.keys.length >= 2 ? orientationCurves(spec, frames) : null;
      plots.setCurves(
        curves,
        frames,
        spec.keys.map((k) => k.frame),
      );
    }
    plotHintLine.textContent = plotHint(spec);
    renderFrame(ctx.getFrame());
  }

  function renderFrame(frame: number): void {
    plots.setCursor(frame);
    readout.textContent =
      object && curves
        ? readoutText(object.orientation, clampFrame(ctx.store.scene.timeline, frame))
        : '';
  }

  const unsubscribe = [
    ctx.store.subscribe(() => render()),
    ctx.onSelection(() => render()),
    ctx.onFrame((frame) => renderFrame(frame)),
    ctx.orientationGizmo?.onChange(gizmo.show) ?? (() => undefined),
  ];
  render();

  return {
    dispose() {
      for (const stop of unsubscribe) stop();
      // The gizmo turns the panel's selected key: with the panel closed there is none.
      gizmo.selectKey(null);
      plots.dispose();
      root.remove();
    },
  };
}
