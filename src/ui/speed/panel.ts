/**
 * The speed panel: the ease-curve editor of the selected object's distance–time function s(t)
 * (the lecture's "Speed control" to "General distance-time functions").
 *
 * - The editor plots s(t) with frames on the horizontal axis and the fraction of the path on the
 *   vertical. A keyed curve shows its keys (drag them; double-click adds one; select and press
 *   Delete or the button to remove one) and their tangent handles (the velocity at the key). The
 *   presets with split times show t₁ and t₂ handles; the CSS ease shows its two control points.
 * - Presets for every function of the core: constant speed, sine, sine with a constant-speed
 *   middle, constant acceleration, the lecture's example (accelerate to frame 20, cruise to 35,
 *   stop at 60), CSS cubic-bezier (import and export of the CSS text) and free keys.
 * - Linked plots of v(t) and a(t) with units; the current-frame cursor in all three plots.
 * - A warning when the keys make the object run backwards, with the one-click Fritsch–Carlson
 *   fix; "Pin here" puts a key at the current frame (the distance–time curve goes through every
 *   pin), and `pinPathPoint` lets the 3D view pin a point the user clicked on the path.
 *
 * Every change is a store commit: undoable, and part of the link. What the panel shows and the
 * spec each gesture gives are editor-model.ts and model.ts (plain TypeScript, tested in Node);
 * this file builds the DOM and wires it.
 */
import { SPEED_PRESETS, type SpeedPreset } from '../../core/speed/presets';
import { parameter } from '../../core/units';
import { distanceTimeOf, parametrizationOf } from '../../sim/build-curve';
import type { MovingObject, Scene, SpeedSpec } from '../../sim/scene';
import {
  addKey,
  asKeys,
  deleteKey,
  makeMonotone,
  pinSpeedKey,
  setKeyVelocity,
  setTrail,
  snapToFrame,
  withSpeed,
} from '../../sim/speed/edits';
import type { CommitResult, SceneStore } from '../../sim/store';
import type { AppContext, Panel } from '../context';
import {
  button,
  checkbox,
  element,
  frameThrottle,
  labelled,
  PANEL_BUTTON,
  PANEL_LABEL,
  setInputValue,
  text,
} from '../dom';
import { createNumberField, type NumberField } from '../fields/number-field';
import { createPlot, type HandleDragEvent, type Plot } from '../plot/plot';
import { formatCssEasing } from '../../core/speed/css-text';
import { createCssCopy, type CssCopy } from './css-copy';
import {
  backwardWarning,
  draggedSpec,
  editorView,
  importedCss,
  keyFieldSpec,
  keyOfHandle,
  keyRowView,
  linkedPoints,
  presetScene,
  pressedPresets,
  SPEED_COLORS,
  splitSpec,
} from './editor-model';
import { describeSpeed, speedFacts, UNIT_LABELS, type VelocityUnit } from './model';

const DRAG_GESTURE = 'speed-editor-drag';

/** L, the length of the object's path in scene units (0 when its curve is missing or empty). */
function pathLength(scene: Scene, object: MovingObject): number {
  const curve = scene.curves.find((c) => c.id === object.curveId);
  if (!curve || curve.points.length < 2) return 0;
  try {
    return parametrizationOf(curve).length;
  } catch {
    return 0;
  }
}

/** The object the panel edits: the selected one, else the first. */
function editedObject(scene: Scene, context: AppContext): MovingObject | null {
  const selected = context.getSelection().objectId;
  return scene.objects.find((o) => o.id === selected) ?? scene.objects[0] ?? null;
}

/**
 * Pin "position at frame" from outside the panel (the 3D view, when the user clicks a point on
 * the path): a key at `frame` with the distance `fraction` ∈ [0, 1] of the path, as one undo step.
 */
export function pinPathPoint(
  store: SceneStore,
  objectId: string,
  frame: number,
  fraction: number,
): void {
  store.update((scene) => pinSpeedKey(scene, objectId, frame, fraction));
}

/**
 * The same for a point picked on the path by its curve parameter u (what a 3D pick gives): the
 * fraction is the arc length G(u) over the path length L. Does nothing when the object or its
 * curve is missing or the curve has no length.
 */
export function pinPathParameter(
  store: SceneStore,
  objectId: string,
  frame: number,
  u: number,
): void {
  const scene = store.scene;
  const object = scene.objects.find((o) => o.id === objectId);
  const curve = object && scene.curves.find((c) => c.id === object.curveId);
  if (!curve || curve.points.length < 2 || !Number.isFinite(u)) return;
  const parametrization = parametrizationOf(curve);
  if (!(parametrization.length > 0)) return;
  const s = parametrization.arcLengthAt(parameter(Math.min(1, Math.max(0, u))));
  pinPathPoint(store, objectId, frame, s / parametrization.length);
}

/** The panel's own state: not part of the scene. */
interface PanelState {
  selectedKey: number | null;
  unit: VelocityUnit;
  snap: boolean;
}

/** Every change the panel makes, each through the store (undoable, in the link). */
function createEdits(context: AppContext, state: PanelState) {
  const store = context.store;
  const object = () => editedObject(store.scene, context);
  const currentSpec = (): SpeedSpec | null => object()?.speed ?? null;
  const frames = () => store.scene.timeline.frames;
  const commit = (spec: SpeedSpec | null, coalesce?: string): CommitResult | undefined => {
    const edited = object();
    if (!edited || spec === null) return undefined;
    return store.update((scene) => withSpeed(scene, edited.id, spec), coalesce ? { coalesce } : {});
  };
  return {
    currentSpec,
    commit,
    applyPreset(preset: SpeedPreset): void {
      const edited = object();
      if (!edited) return;
      state.selectedKey = null;
      const result = presetScene(store.scene, edited.id, preset);
      store.commit(result.scene);
      if (result.notice !== null) context.notify(result.notice);
    },
    asKeys(): void {
      const spec = currentSpec();
      if (spec && spec.kind !== 'keys') commit(asKeys(spec));
    },
    setSplit(which: 't1' | 't2', frame: number): CommitResult | undefined {
      const spec = currentSpec();
      return spec ? commit(splitSpec(spec, which, frame, frames(), state.snap)) : undefined;
    },
    editSelectedKey(change: { frame?: number; s?: number; v?: number }): CommitResult | undefined {
      const spec = currentSpec();
      if (!spec) return undefined;
      return commit(keyFieldSpec(spec, state.selectedKey, change, frames(), state.snap));
    },
    dragHandle(event: HandleDragEvent): void {
      const spec = currentSpec();
      if (!spec) return;
      const F = frames();
      if (event.phase !== 'start') {
        const next = draggedSpec(spec, event.id, event.x / F, event.y, F, state.snap);
        if (next?.selectedKey !== undefined) state.selectedKey = next.selectedKey;
        if (next) commit(next.spec, DRAG_GESTURE);
      }
      if (event.phase === 'end') store.endGesture();
    },
    addKeyAt(x: number, y: number): void {
      const spec = currentSpec();
      if (!spec) return;
      const F = frames();
      const keyed = asKeys(spec);
      const t = state.snap ? snapToFrame(x / F, F) : x / F;
      const added = addKey(keyed.keys, t, y);
      state.selectedKey = added.index;
      commit({ ...keyed, keys: added.keys });
    },
    removeSelectedKey(): void {
      const spec = currentSpec();
      if (spec?.kind !== 'keys' || state.selectedKey === null) return;
      const keys = deleteKey(spec.keys, state.selectedKey);
      if (!keys) {
        context.notify('A distance–time curve needs at least two keys', 'error');
        return;
      }
      state.selectedKey = null;
      commit({ ...spec, keys });
    },
    autoTangent(): void {
      const spec = currentSpec();
      if (spec?.kind !== 'keys' || state.selectedKey === null) return;
      commit({ ...spec, keys: setKeyVelocity(spec.keys, state.selectedKey, null) });
    },
    setMonotone(on: boolean): void {
      const spec = currentSpec();
      if (spec?.kind === 'keys') commit({ ...spec, monotone: on });
    },
    makeMonotone(): void {
      const spec = currentSpec();
      if (spec?.kind === 'keys') commit(makeMonotone(spec));
    },
    setTrail(on: boolean): void {
      const edited = object();
      if (edited) store.update((scene) => setTrail(scene, edited.id, on));
    },
    pinHere(): void {
      const edited = object();
      if (!edited) return;
      const F = frames();
      const frame = state.snap ? Math.round(context.getFrame()) : context.getFrame();
      const ease = distanceTimeOf(edited.speed);
      const fraction = ease.position(Math.min(1, Math.max(0, frame / F)));
      store.update((scene) => pinSpeedKey(scene, edited.id, frame, fraction));
      const spec = currentSpec();
      if (spec?.kind === 'keys')
        state.selectedKey = spec.keys.findIndex((k) => k.t === Math.min(1, frame / F));
    },
  };
}

type Edits = ReturnType<typeof createEdits>;

function buildPresets(edits: Edits) {
  const row = element('div', {
    className: 'ml-row',
    attributes: { role: 'group', 'aria-label': 'Distance–time function' },
  });
  const buttons = new Map<string, HTMLButtonElement>();
  for (const preset of SPEED_PRESETS) {
    const node = button(
      preset.name,
      preset.description,
      () => edits.applyPreset(preset),
      PANEL_BUTTON,
    );
    node.dataset.preset = preset.id;
    buttons.set(preset.id, node);
    row.append(node);
  }
  const asKeysButton = button(
    'Edit as keys',
    'Turn the current function into keys ⟨t, s, v⟩ you can drag',
    () => edits.asKeys(),
    PANEL_BUTTON,
  );
  asKeysButton.dataset.preset = 'as-keys';
  row.append(asKeysButton);
  return { row, buttons, asKeysButton };
}

function buildSplitRow(edits: Edits) {
  const t1 = createNumberField({
    label: 't₁ (frame)',
    quantity: 't₁',
    field: 't1',
    min: 0,
    apply: (value) => edits.setSplit('t1', value),
  });
  const t2 = createNumberField({
    label: 't₂ (frame)',
    quantity: 't₂',
    field: 't2',
    min: 0,
    apply: (value) => edits.setSplit('t2', value),
  });
  const row = element('div', { className: 'ml-row', children: [t1.element, t2.element] });
  return { row, t1, t2 };
}

function buildCssRow(edits: Edits, context: AppContext) {
  const input = element('input', {
    attributes: { type: 'text', spellcheck: 'false' },
    data: { field: 'css' },
  });
  const error = element('p', { className: 'ml-error', attributes: { role: 'alert' } });
  const importCss = (): void => {
    const imported = importedCss(input.value);
    error.textContent = imported.ok ? '' : imported.message;
    if (imported.ok) edits.commit(imported.spec);
  };
  input.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') importCss();
  });
  const copy = (): void => {
    void navigator.clipboard
      ?.writeText(input.value)
      .then(() => context.notify(`Copied ${input.value}`))
      .catch(() => context.notify('Could not copy: select the text and copy it', 'error'));
  };
  const row = element('div', {
    className: 'ml-row',
    children: [
      labelled('CSS', input, PANEL_LABEL),
      button('Import', '', importCss, PANEL_BUTTON),
      button('Copy CSS', '', copy, PANEL_BUTTON),
    ],
  });
  return { row, input, error };
}

function buildEditor(edits: Edits, state: PanelState, schedule: () => void) {
  const host = element('div');
  const plot = createPlot(host, {
    title: 'Distance–time curve s(t)',
    x: { label: 't', unit: 'frames' },
    y: { label: 's', unit: 'fraction of the path' },
    height: 220,
    onHandleDrag: (event) => edits.dragHandle(event),
    onHandleSelect: (id) => {
      // A key or its tangent selects that key; nothing selects none; t₁, t₂, p₁, p₂ keep it.
      const key = id === null ? null : keyOfHandle(id);
      if (id === null || key !== null) state.selectedKey = key;
      schedule();
    },
    onDoubleClick: (x, y) => edits.addKeyAt(x, y),
    onKeyDown: (event) => {
      if ((event.key === 'Delete' || event.key === 'Backspace') && state.selectedKey !== null) {
        event.preventDefault();
        edits.removeSelectedKey();
      }
    },
  });
  return { host, plot };
}

function buildTools(edits: Edits, state: PanelState) {
  const snapBox = checkbox((checked) => {
    state.snap = checked;
  });
  snapBox.checked = true;
  const monotoneBox = checkbox((checked) => edits.setMonotone(checked));
  const deleteButton = button(
    'Delete key',
    'Delete the selected key',
    () => edits.removeSelectedKey(),
    PANEL_BUTTON,
  );
  const autoButton = button(
    'Auto tangent',
    'Let the curve choose the velocity at the selected key',
    () => edits.autoTangent(),
    PANEL_BUTTON,
  );
  const pinButton = button(
    'Pin here',
    'Add a key at the current frame at the object’s current distance',
    () => edits.pinHere(),
    PANEL_BUTTON,
  );
  const row = element('div', {
    className: 'ml-row',
    children: [
      labelled('Snap to frames', snapBox, PANEL_LABEL),
      labelled('Keep monotone', monotoneBox, PANEL_LABEL),
      deleteButton,
      autoButton,
      pinButton,
    ],
  });
  return { row, monotoneBox, deleteButton, autoButton };
}

function buildKeyRow(edits: Edits) {
  const label = element('span');
  const frame = createNumberField({
    label: 'frame',
    quantity: 'Key frame',
    field: 'key-frame',
    min: 0,
    apply: (value) => edits.editSelectedKey({ frame: value }),
  });
  const distance = createNumberField({
    label: 's',
    quantity: 'Key s',
    field: 'key-s',
    min: 0,
    max: 1,
    apply: (value) => edits.editSelectedKey({ s: value }),
  });
  const velocity = createNumberField({
    label: 'v (path / timeline)',
    quantity: 'Key v',
    field: 'key-v',
    apply: (value) => edits.editSelectedKey({ v: value }),
  });
  const row = element('div', {
    className: 'ml-row',
    children: [label, frame.element, distance.element, velocity.element],
  });
  return { row, label, frame, distance, velocity };
}

function buildWarning(edits: Edits) {
  const box = element('div', {
    className: 'ml-warning',
    attributes: { role: 'status', 'aria-live': 'polite' },
  });
  const message = element('span');
  const fix = button(
    'Make monotone',
    'Fritsch–Carlson: shrink the tangents so the curve never goes back',
    () => edits.makeMonotone(),
    PANEL_BUTTON,
  );
  return { box, message, fix };
}

function buildLinked(edits: Edits, state: PanelState, schedule: () => void) {
  const unitSelect = element('select');
  for (const [value, labels] of Object.entries(UNIT_LABELS)) {
    unitSelect.append(
      element('option', { text: `${labels.v}, ${labels.a}`, attributes: { value } }),
    );
  }
  unitSelect.addEventListener('change', () => {
    state.unit = unitSelect.value as VelocityUnit;
    schedule();
  });
  const trailBox = checkbox((checked) => edits.setTrail(checked));
  trailBox.dataset.field = 'trail';
  const unitRow = element('div', {
    className: 'ml-row',
    children: [
      labelled('Units', unitSelect, PANEL_LABEL),
      labelled('Motion trail (a dot per frame)', trailBox, PANEL_LABEL),
    ],
  });
  const host = element('div');
  const velocityPlot = createPlot(host, {
    title: 'Velocity v(t) = ds/dt',
    x: { label: 't', unit: 'frames' },
    y: { label: 'v', unit: UNIT_LABELS[state.unit].v },
    height: 150,
  });
  const accelerationPlot = createPlot(host, {
    title: 'Acceleration a(t) = d²s/dt²',
    x: { label: 't', unit: 'frames' },
    y: { label: 'a', unit: UNIT_LABELS[state.unit].a },
    height: 150,
  });
  const facts = element('p', { className: 'ml-note', data: { test: 'speed-facts' } });
  return { unitRow, trailBox, host, velocityPlot, accelerationPlot, facts };
}

interface Parts {
  readonly root: HTMLElement;
  readonly heading: HTMLElement;
  readonly empty: HTMLElement;
  readonly presets: ReturnType<typeof buildPresets>;
  readonly split: ReturnType<typeof buildSplitRow>;
  readonly css: ReturnType<typeof buildCssRow>;
  readonly editor: ReturnType<typeof buildEditor>;
  readonly tools: ReturnType<typeof buildTools>;
  readonly keys: ReturnType<typeof buildKeyRow>;
  readonly warning: ReturnType<typeof buildWarning>;
  readonly linked: ReturnType<typeof buildLinked>;
  readonly cssCopy: CssCopy;
  readonly help: HTMLElement;
}

function buildPanel(context: AppContext, state: PanelState, edits: Edits, schedule: () => void) {
  const parts: Parts = {
    root: element('section', {
      className: 'ml-panel ml-speed-panel',
      attributes: { 'aria-label': 'Speed: the distance–time curve' },
    }),
    heading: element('p', { className: 'ml-note' }),
    empty: element('p', { text: 'No moving object in the scene: add one to shape its speed.' }),
    presets: buildPresets(edits),
    split: buildSplitRow(edits),
    css: buildCssRow(edits, context),
    editor: buildEditor(edits, state, schedule),
    tools: buildTools(edits, state),
    keys: buildKeyRow(edits),
    warning: buildWarning(edits),
    linked: buildLinked(edits, state, schedule),
    cssCopy: createCssCopy(
      () => {
        const spec = edits.currentSpec();
        return spec === null ? null : distanceTimeOf(spec);
      },
      (message, kind) => context.notify(message, kind),
    ),
    help: element('p', {
      text:
        'Drag keys and tangent handles; double-click adds a key; Delete removes the selected one. ' +
        'With the editor focused, the arrow keys move the selected handle and N / P pick the next ' +
        'or previous one.',
      className: 'ml-note',
    }),
  };
  parts.root.append(
    parts.heading,
    parts.empty,
    parts.presets.row,
    parts.split.row,
    parts.css.row,
    parts.css.error,
    parts.editor.host,
    parts.tools.row,
    parts.keys.row,
    parts.warning.box,
    parts.linked.unitRow,
    parts.linked.host,
    parts.linked.facts,
    parts.cssCopy.element,
    parts.help,
  );
  return parts;
}

/** The controls above and below the editor for `spec` (presets, split times, CSS, tools). */
function renderControls(parts: Parts, state: PanelState, object: MovingObject, F: number): void {
  const spec = object.speed;
  parts.heading.textContent = `${object.name}: ${describeSpeed(spec, F)}`;
  const pressed = pressedPresets(spec, F);
  for (const [id, node] of parts.presets.buttons) {
    node.setAttribute('aria-pressed', String(pressed.has(id)));
  }
  parts.presets.asKeysButton.disabled = spec.kind === 'keys';
  const split = spec.kind === 'sine-cruise' || spec.kind === 'parabolic';
  parts.split.row.hidden = !split;
  if (split) {
    // t₁ ≤ t₂: each split time is bounded by the other, and both by the timeline.
    parts.split.t1.setLimits({ min: 0, max: spec.t2 * F, maxReason: 't₂' });
    parts.split.t2.setLimits({
      min: spec.t1 * F,
      minReason: 't₁',
      max: F,
      maxReason: 'the last frame',
    });
    parts.split.t1.show(spec.t1 * F);
    parts.split.t2.show(spec.t2 * F);
  }
  parts.css.row.hidden = spec.kind !== 'css';
  if (spec.kind === 'css') {
    setInputValue(parts.css.input, formatCssEasing(spec, { decimals: 4, preferKeyword: false }));
  } else parts.css.error.textContent = '';
  parts.tools.monotoneBox.checked = spec.kind === 'keys' && spec.monotone;
  parts.tools.monotoneBox.disabled = spec.kind !== 'keys';
  parts.linked.trailBox.checked = object.trail;
  if (
    spec.kind !== 'keys' ||
    (state.selectedKey !== null && state.selectedKey >= spec.keys.length)
  ) {
    state.selectedKey = null;
  }
  parts.tools.deleteButton.disabled = state.selectedKey === null;
  parts.tools.autoButton.disabled = state.selectedKey === null;
}

function renderKeyRow(parts: Parts, spec: SpeedSpec, F: number, selectedKey: number | null): void {
  const { row, label, frame, distance, velocity } = parts.keys;
  row.hidden = spec.kind !== 'keys';
  if (spec.kind !== 'keys') return;
  const view = keyRowView(spec, F, selectedKey);
  label.textContent = view.label;
  for (const field of [frame, distance, velocity] as NumberField[]) {
    field.setDisabled(view.values === null);
  }
  if (view.values === null) return;
  frame.setLimits({ min: 0, max: F, maxReason: 'the last frame' });
  frame.show(view.values.frame);
  distance.show(view.values.s);
  velocity.show(view.values.v);
  velocity.setPlaceholder(view.automatic ? 'auto' : '');
}

function renderWarning(parts: Parts, spec: SpeedSpec, F: number): void {
  const warning = backwardWarning(spec, F);
  const { box, message, fix } = parts.warning;
  if (warning === null) {
    box.replaceChildren();
    return;
  }
  message.textContent = warning.text;
  box.replaceChildren(message, ...(warning.offerFix ? [text(' '), fix] : []));
}

function renderPlots(
  parts: Parts,
  state: PanelState,
  scene: Scene,
  object: MovingObject,
  copied: { spec: SpeedSpec | null },
): void {
  const F = scene.timeline.frames;
  const spec = object.speed;
  let ease;
  try {
    ease = distanceTimeOf(spec);
  } catch (error) {
    parts.warning.box.replaceChildren(
      element('span', { text: `This speed cannot be evaluated: ${String(error)}` }),
    );
    return;
  }
  if (spec !== copied.spec) {
    // The copied CSS text was of the previous function.
    copied.spec = spec;
    parts.cssCopy.reset();
  }
  const view = editorView(spec, ease, F, state.selectedKey);
  const editor = parts.editor.plot;
  editor.setAxes({ min: 0, max: F }, view.yRange);
  editor.setSeries(view.series);
  editor.setHandles(view.handles);
  editor.setSummary(view.summary);
  const length = pathLength(scene, object);
  const points = linkedPoints(ease, state.unit, F, scene.timeline.fps, length);
  const { velocityPlot, accelerationPlot, facts } = parts.linked;
  velocityPlot.setAxes({ min: 0, max: F }, { unit: UNIT_LABELS[state.unit].v });
  accelerationPlot.setAxes({ min: 0, max: F }, { unit: UNIT_LABELS[state.unit].a });
  velocityPlot.setSeries([
    { id: 'v', label: 'v(t)', color: SPEED_COLORS.velocity, points: points.velocity },
  ]);
  accelerationPlot.setSeries([
    { id: 'a', label: 'a(t)', color: SPEED_COLORS.acceleration, points: points.acceleration },
  ]);
  facts.textContent = speedFacts(ease, state.unit, F, scene.timeline.fps, length);
  renderKeyRow(parts, spec, F, state.selectedKey);
  renderWarning(parts, spec, F);
}

export function mountSpeedPanel(container: HTMLElement, context: AppContext): Panel {
  const store = context.store;
  const state: PanelState = { selectedKey: null, unit: 'path-per-frame', snap: true };
  const edits = createEdits(context, state);
  const draw = frameThrottle(() => render());
  const parts = buildPanel(context, state, edits, () => draw.schedule());
  container.append(parts.root);
  const plots: Plot[] = [
    parts.editor.plot,
    parts.linked.velocityPlot,
    parts.linked.accelerationPlot,
  ];
  const copied = { spec: null as SpeedSpec | null };

  const setCursor = (frame: number): void => {
    for (const plot of plots) plot.setCursor(frame);
  };
  function render(): void {
    const scene = store.scene;
    const object = editedObject(scene, context);
    parts.empty.hidden = object !== null;
    for (const node of [
      parts.presets.row,
      parts.editor.host,
      parts.tools.row,
      parts.linked.unitRow,
      parts.linked.host,
      parts.linked.facts,
      parts.cssCopy.element,
      parts.help,
    ])
      node.hidden = object === null;
    if (!object) {
      parts.split.row.hidden = parts.css.row.hidden = parts.keys.row.hidden = true;
      parts.warning.box.replaceChildren();
      parts.heading.textContent = '';
      return;
    }
    renderControls(parts, state, object, scene.timeline.frames);
    renderPlots(parts, state, scene, object, copied);
    setCursor(context.getFrame());
  }

  const unsubscribers = [
    store.subscribe(() => draw.schedule()),
    context.onSelection(() => {
      state.selectedKey = null;
      draw.schedule();
    }),
    context.onFrame((frame) => setCursor(frame)),
  ];
  render();
  for (const plot of plots) plot.render();

  return {
    dispose() {
      draw.cancel();
      for (const unsubscribe of unsubscribers) unsubscribe();
      for (const plot of plots) plot.dispose();
      parts.root.remove();
    },
  };
}
