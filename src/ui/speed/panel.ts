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
 * Every change is a store commit: undoable, and part of the link.
 */
import type { BackwardInterval } from '../../core/speed/backward-motion';
import { formatCssEasing, parseCssEasing } from '../../core/speed/css-text';
import type { DistanceTime } from '../../core/speed/distance-time';
import { SPEED_PRESETS, type SpeedPreset } from '../../core/speed/presets';
import type { MovingObject, Scene, SpeedKey, SpeedSpec } from '../../sim/scene';
import { parameter } from '../../core/units';
import { distanceTimeOf, parametrizationOf } from '../../sim/build-curve';
import { SCENE_LIMITS } from '../../sim/schema';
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
} from '../dom';
import { createNumberField } from '../fields/number-field';
import { createCssCopy } from './css-copy';
import {
  describeSpeed,
  sameSpeedSpec,
  speedFacts,
  unitScale,
  UNIT_LABELS,
  type VelocityUnit,
} from './model';
import { createPlot, type HandleDragEvent, type PlotHandle, type PlotPoint } from '../plot/plot';
import { formatValue } from '../plot/ticks';
import {
  addKey,
  asKeys,
  backwardIntervals,
  deleteKey,
  makeMonotone,
  moveKey,
  pinSpeedKey,
  resolvedVelocities,
  sceneSpeedSpec,
  setKeyVelocity,
  snapToFrame,
  withSpeed,
} from '../../sim/speed/edits';

/** Length of a tangent handle in the editor's unit square (t and s both in [0, 1]). */
const TANGENT_HANDLE_LENGTH = 0.08;
/** Samples per plotted curve (plus both sides of every breakpoint). */
const PLOT_SAMPLES = 240;
const CURVE_COLOR = '#1f6feb';
const KEY_COLOR = '#212529';
const TANGENT_COLOR = '#ae3ec9';
const SPLIT_COLOR = '#2f9e44';
const BACKWARD_COLOR = '#d9480f';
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

/** Samples of f over [0, 1] with both sides of every breakpoint (a jump is drawn vertical). */
function sampleTimes(breakpoints: readonly number[]): number[] {
  const times: number[] = [];
  for (let i = 0; i <= PLOT_SAMPLES; i++) times.push(i / PLOT_SAMPLES);
  for (const b of breakpoints) {
    if (b > 0) times.push(b - 1e-9);
    times.push(b);
  }
  return times.filter((t) => t >= 0 && t <= 1).sort((a, b) => a - b);
}

export function mountSpeedPanel(container: HTMLElement, context: AppContext): Panel {
  const store = context.store;
  let selectedKey: number | null = null;
  let unit: VelocityUnit = 'path-per-frame';
  let snap = true;

  const root = element('section', { className: 'ml-panel ml-speed-panel' });
  root.setAttribute('aria-label', 'Speed: the distance–time curve');
  const heading = element('p', { className: 'ml-note' });
  const empty = element('p', {
    text: 'No moving object in the scene: add one to shape its speed.',
  });

  // Presets.
  const presetRow = element('div', { className: 'ml-row' });
  presetRow.setAttribute('role', 'group');
  presetRow.setAttribute('aria-label', 'Distance–time function');
  const presetButtons = new Map<string, HTMLButtonElement>();
  for (const preset of SPEED_PRESETS) {
    const node = button(preset.name, preset.description, () => applyPreset(preset), PANEL_BUTTON);
    node.dataset.preset = preset.id;
    presetButtons.set(preset.id, node);
    presetRow.append(node);
  }
  const asKeysButton = button(
    'Edit as keys',
    'Turn the current function into keys ⟨t, s, v⟩ you can drag',
    () => {
      const spec = currentSpec();
      if (spec && spec.kind !== 'keys') commit(asKeys(spec));
    },
    PANEL_BUTTON,
  );
  asKeysButton.dataset.preset = 'as-keys';
  presetRow.append(asKeysButton);

  // Split times (sine-cruise, parabolic).
  const splitRow = element('div', { className: 'ml-row' });
  const t1Field = createNumberField({
    label: 't₁ (frame)',
    quantity: 't₁',
    field: 't1',
    min: 0,
    apply: (value) => setSplit('t1', value),
  });
  const t2Field = createNumberField({
    label: 't₂ (frame)',
    quantity: 't₂',
    field: 't2',
    min: 0,
    apply: (value) => setSplit('t2', value),
  });
  splitRow.append(t1Field.element, t2Field.element);

  // CSS import / export.
  const cssRow = element('div', { className: 'ml-row' });
  const cssText = element('input');
  cssText.type = 'text';
  cssText.spellcheck = false;
  cssText.dataset.field = 'css';
  const cssError = element('p', { className: 'ml-error' });
  cssError.setAttribute('role', 'alert');
  const importCss = () => {
    const parsed = parseCssEasing(cssText.value.trim().replace(/;$/, ''));
    if (!parsed.ok) {
      cssError.textContent = parsed.message;
      return;
    }
    if (
      Math.abs(parsed.points.y1) > SCENE_LIMITS.cssBezierY ||
      Math.abs(parsed.points.y2) > SCENE_LIMITS.cssBezierY
    ) {
      cssError.textContent = `y1 and y2 must lie in [−${SCENE_LIMITS.cssBezierY}, ${SCENE_LIMITS.cssBezierY}]`;
      return;
    }
    cssError.textContent = '';
    commit({ kind: 'css', ...parsed.points });
  };
  cssText.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') importCss();
  });
  const copyCss = button(
    'Copy CSS',
    '',
    () => {
      void navigator.clipboard
        ?.writeText(cssText.value)
        .then(() => context.notify(`Copied ${cssText.value}`))
        .catch(() => context.notify('Could not copy: select the text and copy it', 'error'));
    },
    PANEL_BUTTON,
  );
  cssRow.append(
    labelled('CSS', cssText, PANEL_LABEL),
    button('Import', '', importCss, PANEL_BUTTON),
    copyCss,
  );

  // The editor.
  const editorHost = element('div');
  const editor = createPlot(editorHost, {
    title: 'Distance–time curve s(t)',
    x: { label: 't', unit: 'frames' },
    y: { label: 's', unit: 'fraction of the path' },
    height: 220,
    onHandleDrag: (event) => dragHandle(event),
    onHandleSelect: (id) => {
      const match = id === null ? null : /^key-(\d+)$/.exec(id);
      if (id === null || match) selectedKey = match ? Number(match[1]) : null;
      if (id !== null && /^tangent-(\d+)$/.test(id)) selectedKey = Number(id.slice(8));
      draw.schedule();
    },
    onDoubleClick: (x, y) => addKeyAt(x, y),
    onKeyDown: (event) => {
      if ((event.key === 'Delete' || event.key === 'Backspace') && selectedKey !== null) {
        event.preventDefault();
        removeSelectedKey();
      }
    },
  });

  // Key tools.
  const toolRow = element('div', { className: 'ml-row' });
  const snapBox = checkbox((checked) => {
    snap = checked;
  });
  snapBox.checked = true;
  const monotoneBox = checkbox((checked) => {
    const spec = currentSpec();
    if (spec?.kind === 'keys') commit({ ...spec, monotone: checked });
  });
  const deleteButton = button(
    'Delete key',
    'Delete the selected key',
    () => removeSelectedKey(),
    PANEL_BUTTON,
  );
  const autoButton = button(
    'Auto tangent',
    'Let the curve choose the velocity at the selected key',
    () => {
      const spec = currentSpec();
      if (spec?.kind !== 'keys' || selectedKey === null) return;
      commit({ ...spec, keys: setKeyVelocity(spec.keys, selectedKey, null) });
    },
    PANEL_BUTTON,
  );
  const pinButton = button(
    'Pin here',
    'Add a key at the current frame at the object’s current distance',
    () => pinHere(),
    PANEL_BUTTON,
  );
  toolRow.append(
    labelled('Snap to frames', snapBox, PANEL_LABEL),
    labelled('Keep monotone', monotoneBox, PANEL_LABEL),
    deleteButton,
    autoButton,
    pinButton,
  );

  // Numeric entry of the selected key.
  const keyRow = element('div', { className: 'ml-row' });
  const keyLabel = element('span');
  const keyFrame = createNumberField({
    label: 'frame',
    quantity: 'Key frame',
    field: 'key-frame',
    min: 0,
    apply: (value) => editSelectedKey({ frame: value }),
  });
  const keyDistance = createNumberField({
    label: 's',
    quantity: 'Key s',
    field: 'key-s',
    min: 0,
    max: 1,
    apply: (value) => editSelectedKey({ s: value }),
  });
  const keyVelocity = createNumberField({
    label: 'v (path / timeline)',
    quantity: 'Key v',
    field: 'key-v',
    apply: (value) => editSelectedKey({ v: value }),
  });
  keyRow.append(keyLabel, keyFrame.element, keyDistance.element, keyVelocity.element);

  // Warning and fix.
  const warning = element('div', { className: 'ml-warning' });
  warning.setAttribute('role', 'status');
  warning.setAttribute('aria-live', 'polite');
  const warningText = element('span');
  const fixButton = button(
    'Make monotone',
    '',
    () => {
      const spec = currentSpec();
      if (spec?.kind === 'keys') commit(makeMonotone(spec));
    },
    PANEL_BUTTON,
  );
  fixButton.title = 'Fritsch–Carlson: shrink the tangents so the curve never goes back';

  // Linked plots.
  const unitRow = element('div', { className: 'ml-row' });
  const unitSelect = element('select');
  for (const [value, labels] of Object.entries(UNIT_LABELS)) {
    const option = element('option', { text: `${labels.v}, ${labels.a}` });
    option.value = value;
    unitSelect.append(option);
  }
  unitSelect.addEventListener('change', () => {
    unit = unitSelect.value as VelocityUnit;
    draw.schedule();
  });
  const trailBox = checkbox((checked) => {
    const object = editedObject(store.scene, context);
    if (!object) return;
    store.update((scene) => ({
      ...scene,
      objects: scene.objects.map((o) => (o.id === object.id ? { ...o, trail: checked } : o)),
    }));
  });
  trailBox.dataset.field = 'trail';
  unitRow.append(
    labelled('Units', unitSelect, PANEL_LABEL),
    labelled('Motion trail (a dot per frame)', trailBox, PANEL_LABEL),
  );
  const linkedHost = element('div');
  const velocityPlot = createPlot(linkedHost, {
    title: 'Velocity v(t) = ds/dt',
    x: { label: 't', unit: 'frames' },
    y: { label: 'v', unit: UNIT_LABELS[unit].v },
    height: 150,
  });
  const accelerationPlot = createPlot(linkedHost, {
    title: 'Acceleration a(t) = d²s/dt²',
    x: { label: 't', unit: 'frames' },
    y: { label: 'a', unit: UNIT_LABELS[unit].a },
    height: 150,
  });
  const help = element('p', {
    text:
      'Drag keys and tangent handles; double-click adds a key; Delete removes the selected one. ' +
      'With the editor focused, the arrow keys move the selected handle and N / P pick the next ' +
      'or previous one.',
    className: 'ml-note',
  });

  const facts = element('p', { className: 'ml-note', data: { test: 'speed-facts' } });
  const cssCopy = createCssCopy(
    () => {
      const spec = currentSpec();
      return spec === null ? null : distanceTimeOf(spec);
    },
    (message, kind) => context.notify(message, kind),
  );
  let copiedSpec: SpeedSpec | null = null;

  root.append(
    heading,
    empty,
    presetRow,
    splitRow,
    cssRow,
    cssError,
    editorHost,
    toolRow,
    keyRow,
    warning,
    unitRow,
    linkedHost,
    facts,
    cssCopy.element,
    help,
  );
  container.append(root);

  // ---- edits -------------------------------------------------------------------------------

  function currentSpec(): SpeedSpec | null {
    return editedObject(store.scene, context)?.speed ?? null;
  }

  function frames(): number {
    return store.scene.timeline.frames;
  }

  function commit(spec: SpeedSpec, coalesce?: string): CommitResult | undefined {
    const object = editedObject(store.scene, context);
    if (!object) return undefined;
    return store.update((scene) => withSpeed(scene, object.id, spec), coalesce ? { coalesce } : {});
  }

  function applyPreset(preset: SpeedPreset): void {
    const object = editedObject(store.scene, context);
    if (!object) return;
    const current = object.speed;
    let spec: SpeedSpec = sceneSpeedSpec(preset.spec);
    // Switching between the two split-time eases keeps the user's t₁ and t₂.
    if (
      preset.frames === null &&
      (spec.kind === 'sine-cruise' || spec.kind === 'parabolic') &&
      (current.kind === 'sine-cruise' || current.kind === 'parabolic')
    ) {
      spec = { kind: spec.kind, t1: current.t1, t2: current.t2 };
    }
    selectedKey = null;
    const frames = preset.frames;
    if (frames === null || frames === store.scene.timeline.frames) {
      commit(spec);
      return;
    }
    // The preset speaks of frames (the lecture's 20, 35, 60): set the timeline in the same step.
    store.update((scene) =>
      withSpeed(
        {
          ...scene,
          timeline: { ...scene.timeline, frames, frame: Math.min(scene.timeline.frame, frames) },
        },
        object.id,
        spec,
      ),
    );
    context.notify(
      `The timeline is now ${frames} frames long, as the preset “${preset.name}” needs`,
    );
  }

  function setSplit(which: 't1' | 't2', frame: number): CommitResult | undefined {
    const spec = currentSpec();
    if (spec?.kind !== 'sine-cruise' && spec?.kind !== 'parabolic') return undefined;
    const t = Math.min(1, Math.max(0, (snap ? Math.round(frame) : frame) / frames()));
    const t1 = which === 't1' ? Math.min(t, spec.t2) : spec.t1;
    const t2 = which === 't2' ? Math.max(t, spec.t1) : spec.t2;
    return commit({ ...spec, t1, t2 });
  }

  function dragHandle(event: HandleDragEvent): void {
    const spec = currentSpec();
    if (!spec) return;
    const F = frames();
    const t = event.x / F;
    if (event.phase !== 'start') {
      const next = draggedSpec(spec, event.id, t, event.y, F);
      if (next) commit(next, DRAG_GESTURE);
    }
    if (event.phase === 'end') store.endGesture();
  }

  function draggedSpec(
    spec: SpeedSpec,
    id: string,
    t: number,
    y: number,
    F: number,
  ): SpeedSpec | null {
    const clampT = (x: number) => Math.min(1, Math.max(0, snap ? snapToFrame(x, F) : x));
    if (spec.kind === 'sine-cruise' || spec.kind === 'parabolic') {
      if (id === 't1') return { ...spec, t1: Math.min(clampT(t), spec.t2) };
      if (id === 't2') return { ...spec, t2: Math.max(clampT(t), spec.t1) };
      return null;
    }
    if (spec.kind === 'css') {
      const x = Math.min(1, Math.max(0, t));
      const yy = Math.round(y * 1e4) / 1e4;
      if (id === 'p1') return { ...spec, x1: Math.round(x * 1e4) / 1e4, y1: yy };
      if (id === 'p2') return { ...spec, x2: Math.round(x * 1e4) / 1e4, y2: yy };
      return null;
    }
    if (spec.kind !== 'keys') return null;
    const keyMatch = /^key-(\d+)$/.exec(id);
    if (keyMatch) {
      const index = Number(keyMatch[1]);
      selectedKey = index;
      return { ...spec, keys: moveKey(spec.keys, index, t, y, F, snap) };
    }
    const tangentMatch = /^tangent-(\d+)$/.exec(id);
    if (tangentMatch) {
      const index = Number(tangentMatch[1]);
      const key = spec.keys[index];
      if (!key) return null;
      const side = index === spec.keys.length - 1 ? -1 : 1;
      // The handle only sets a direction: keep it on its side of the key, never vertical.
      let dt = t - key.t;
      if (dt * side < 1e-3) dt = side * 1e-3;
      const v = (y - key.s) / dt;
      return { ...spec, keys: setKeyVelocity(spec.keys, index, Math.round(v * 1e6) / 1e6) };
    }
    return null;
  }

  function addKeyAt(x: number, y: number): void {
    const spec = currentSpec();
    if (!spec) return;
    const F = frames();
    const keyed = asKeys(spec);
    const t = snap ? snapToFrame(x / F, F) : x / F;
    const added = addKey(keyed.keys, t, y);
    selectedKey = added.index;
    commit({ ...keyed, keys: added.keys });
  }

  function removeSelectedKey(): void {
    const spec = currentSpec();
    if (spec?.kind !== 'keys' || selectedKey === null) return;
    const keys = deleteKey(spec.keys, selectedKey);
    if (!keys) {
      context.notify('A distance–time curve needs at least two keys', 'error');
      return;
    }
    selectedKey = null;
    commit({ ...spec, keys });
  }

  function editSelectedKey(change: {
    frame?: number;
    s?: number;
    v?: number;
  }): CommitResult | undefined {
    const spec = currentSpec();
    if (spec?.kind !== 'keys' || selectedKey === null) return undefined;
    const key = spec.keys[selectedKey];
    if (!key) return undefined;
    const F = frames();
    if (change.v !== undefined) {
      return commit({ ...spec, keys: setKeyVelocity(spec.keys, selectedKey, change.v) });
    }
    const t = change.frame !== undefined ? change.frame / F : key.t;
    const s = change.s !== undefined ? change.s : key.s;
    return commit({ ...spec, keys: moveKey(spec.keys, selectedKey, t, s, F, snap) });
  }

  function pinHere(): void {
    const object = editedObject(store.scene, context);
    if (!object) return;
    const F = frames();
    const frame = snap ? Math.round(context.getFrame()) : context.getFrame();
    const ease = distanceTimeOf(object.speed);
    const fraction = ease.position(Math.min(1, Math.max(0, frame / F)));
    store.update((scene) => pinSpeedKey(scene, object.id, frame, fraction));
    const spec = currentSpec();
    if (spec?.kind === 'keys')
      selectedKey = spec.keys.findIndex((k) => k.t === Math.min(1, frame / F));
  }

  // ---- drawing -----------------------------------------------------------------------------

  const draw = frameThrottle(() => render());

  function render(): void {
    const scene = store.scene;
    const object = editedObject(scene, context);
    const hasObject = object !== null;
    empty.hidden = hasObject;
    for (const node of [presetRow, editorHost, toolRow, unitRow, linkedHost, help])
      node.hidden = !hasObject;
    if (!object) {
      splitRow.hidden = cssRow.hidden = keyRow.hidden = true;
      warning.replaceChildren();
      heading.textContent = '';
      return;
    }
    const F = scene.timeline.frames;
    const spec = object.speed;
    if (spec !== copiedSpec) {
      // The copied text was of the previous function.
      copiedSpec = spec;
      cssCopy.reset();
    }
    heading.textContent = `${object.name}: ${describeSpeed(spec, F)}`;
    const matching = SPEED_PRESETS.filter(
      (p) => sameSpeedSpec(sceneSpeedSpec(p.spec), spec) && (p.frames === null || p.frames === F),
    );
    for (const preset of SPEED_PRESETS) {
      const pressed =
        matching.length > 0
          ? matching.includes(preset)
          : preset.spec.kind === spec.kind && spec.kind !== 'css';
      presetButtons.get(preset.id)!.setAttribute('aria-pressed', String(pressed));
    }
    asKeysButton.disabled = spec.kind === 'keys';
    splitRow.hidden = !(spec.kind === 'sine-cruise' || spec.kind === 'parabolic');
    if (spec.kind === 'sine-cruise' || spec.kind === 'parabolic') {
      // t₁ ≤ t₂: each split time is bounded by the other, and both by the timeline.
      t1Field.setLimits({ min: 0, max: spec.t2 * F, maxReason: 't₂' });
      t2Field.setLimits({ min: spec.t1 * F, minReason: 't₁', max: F, maxReason: 'the last frame' });
      t1Field.show(spec.t1 * F);
      t2Field.show(spec.t2 * F);
    }
    cssRow.hidden = spec.kind !== 'css';
    if (spec.kind === 'css') {
      setInputValue(cssText, formatCssEasing(spec, { decimals: 4, preferKeyword: false }));
    } else cssError.textContent = '';
    monotoneBox.checked = spec.kind === 'keys' && spec.monotone;
    monotoneBox.disabled = spec.kind !== 'keys';
    trailBox.checked = object.trail;
    if (spec.kind !== 'keys' || (selectedKey !== null && selectedKey >= spec.keys.length)) {
      selectedKey = null;
    }
    deleteButton.disabled = selectedKey === null;
    autoButton.disabled = selectedKey === null;

    let ease: DistanceTime;
    try {
      ease = distanceTimeOf(spec);
    } catch (error) {
      warning.replaceChildren(
        element('span', { text: `This speed cannot be evaluated: ${String(error)}` }),
      );
      return;
    }
    drawEditor(spec, ease, F);
    drawLinked(ease, F, scene.timeline.fps, pathLength(scene, object));
    drawKeyRow(spec, F);
    drawWarning(spec, F);
    setCursor(context.getFrame());
  }

  function drawEditor(spec: SpeedSpec, ease: DistanceTime, F: number): void {
    const times = sampleTimes(ease.breakpoints);
    const curve: PlotPoint[] = times.map((t) => [t * F, ease.position(t)]);
    const backward = backwardIntervals(spec);
    const series = [
      { id: 's', label: 's(t)', color: CURVE_COLOR, points: curve },
      ...backward.map((interval, i) => ({
        id: `backward-${i}`,
        label: i === 0 ? 'runs backwards' : '',
        color: BACKWARD_COLOR,
        width: 4,
        points: times
          .filter((t) => t >= interval.start && t <= interval.end)
          .map((t): PlotPoint => [t * F, ease.position(t)]),
      })),
    ];
    const handles: PlotHandle[] = [];
    if (spec.kind === 'sine-cruise' || spec.kind === 'parabolic') {
      for (const which of ['t1', 't2'] as const) {
        const t = spec[which];
        handles.push({
          id: which,
          x: t * F,
          y: ease.position(t),
          color: SPLIT_COLOR,
          shape: 'diamond',
          label: `${which === 't1' ? 't₁' : 't₂'} at frame ${formatValue(t * F)}`,
        });
      }
    } else if (spec.kind === 'css') {
      handles.push(
        {
          id: 'p1',
          x: spec.x1 * F,
          y: spec.y1,
          color: TANGENT_COLOR,
          shape: 'square',
          anchor: [0, 0],
          label: 'first control point',
        },
        {
          id: 'p2',
          x: spec.x2 * F,
          y: spec.y2,
          color: TANGENT_COLOR,
          shape: 'square',
          anchor: [F, 1],
          label: 'second control point',
        },
      );
    } else if (spec.kind === 'keys') {
      const velocities = resolvedVelocities(spec);
      spec.keys.forEach((key, i) => {
        const v = velocities[i] ?? 0;
        const side = i === spec.keys.length - 1 ? -1 : 1;
        const dt = (side * TANGENT_HANDLE_LENGTH) / Math.sqrt(1 + v * v);
        handles.push({
          id: `tangent-${i}`,
          x: (key.t + dt) * F,
          y: key.s + v * dt,
          color: TANGENT_COLOR,
          shape: 'square',
          anchor: [key.t * F, key.s],
          label: `tangent of key ${i + 1}${key.v === null ? ' (automatic)' : ''}`,
        });
      });
      spec.keys.forEach((key, i) =>
        handles.push({
          id: `key-${i}`,
          x: key.t * F,
          y: key.s,
          color: KEY_COLOR,
          selected: i === selectedKey,
          label: `key ${i + 1} at frame ${formatValue(key.t * F)}, ${formatValue(key.s * 100)} % of the path`,
        }),
      );
    }
    let low = 0;
    let high = 1;
    for (const [, y] of curve) {
      if (Number.isFinite(y)) {
        low = Math.min(low, y);
        high = Math.max(high, y);
      }
    }
    for (const h of handles) {
      low = Math.min(low, h.y);
      high = Math.max(high, h.y);
    }
    const pad = 0.04 * (high - low);
    editor.setAxes({ min: 0, max: F }, { min: low - pad, max: high + pad });
    editor.setSeries(series);
    editor.setHandles(handles);
    editor.setSummary(
      `Distance–time curve of ${describeSpeed(spec, F)}: s goes from ${formatValue(ease.position(0))} ` +
        `at frame 0 to ${formatValue(ease.position(1))} at frame ${F}. ${handles.length} handles.` +
        (backward.length > 0 ? ` Runs backwards in ${backward.length} interval(s).` : ''),
    );
  }

  function drawLinked(ease: DistanceTime, F: number, fps: number, length: number): void {
    const times = sampleTimes(ease.breakpoints);
    // v(t) is per unit of normalized time: divide by the duration in the chosen time unit, and
    // multiply by the path length L for scene units (the object's speed is v · L / T).
    const scale = unitScale(unit, F, fps, length);
    const v: PlotPoint[] = times.map((t) => [t * F, ease.velocity(t) * scale.velocity]);
    const a: PlotPoint[] = times.map((t) => [t * F, ease.acceleration(t) * scale.acceleration]);
    facts.textContent = speedFacts(ease, unit, F, fps, length);
    // Vertical tangents of a CSS ease give ±Infinity: the plot breaks the line there.
    velocityPlot.setAxes({ min: 0, max: F }, { unit: UNIT_LABELS[unit].v });
    accelerationPlot.setAxes({ min: 0, max: F }, { unit: UNIT_LABELS[unit].a });
    velocityPlot.setSeries([{ id: 'v', label: 'v(t)', color: '#0c8599', points: v }]);
    accelerationPlot.setSeries([{ id: 'a', label: 'a(t)', color: '#e67700', points: a }]);
  }

  function drawKeyRow(spec: SpeedSpec, F: number): void {
    keyRow.hidden = spec.kind !== 'keys';
    if (spec.kind !== 'keys') return;
    const key: SpeedKey | undefined = selectedKey === null ? undefined : spec.keys[selectedKey];
    for (const field of [keyFrame, keyDistance, keyVelocity]) field.setDisabled(key === undefined);
    if (!key) {
      keyLabel.textContent = `${spec.keys.length} keys; select one to edit it:`;
      return;
    }
    keyLabel.textContent = `Key ${selectedKey! + 1} of ${spec.keys.length}:`;
    keyFrame.setLimits({ min: 0, max: F, maxReason: 'the last frame' });
    keyFrame.show(Math.round(key.t * F * 1e6) / 1e6);
    keyDistance.show(Math.round(key.s * 1e6) / 1e6);
    const velocities = resolvedVelocities(spec);
    keyVelocity.show(Math.round((velocities[selectedKey!] ?? 0) * 1e6) / 1e6);
    keyVelocity.setPlaceholder(key.v === null ? 'auto' : '');
  }

  function drawWarning(spec: SpeedSpec, F: number): void {
    const intervals: readonly BackwardInterval[] = backwardIntervals(spec);
    if (intervals.length === 0) {
      warning.replaceChildren();
      return;
    }
    const frame = (t: number) => formatValue(t * F, 3);
    const parts = intervals.map((i) => `between frames ${frame(i.start)} and ${frame(i.end)}`);
    const byKeys = intervals.some((i) => i.cause === 'keys');
    const byVelocities = intervals.some((i) => i.cause === 'velocities');
    let text = `The object runs backwards ${parts.join(', ')}.`;
    if (byKeys) text += ' Some keys go back in distance: move them up, no tangent can avoid it.';
    if (byVelocities) text += ' The tangents overshoot:';
    warningText.textContent = text;
    warning.replaceChildren(
      warningText,
      ...(byVelocities ? [document.createTextNode(' '), fixButton] : []),
    );
  }

  function setCursor(frame: number): void {
    for (const plot of [editor, velocityPlot, accelerationPlot]) plot.setCursor(frame);
  }

  const unsubscribeStore = store.subscribe(() => draw.schedule());
  const unsubscribeSelection = context.onSelection(() => {
    selectedKey = null;
    draw.schedule();
  });
  const unsubscribeFrame = context.onFrame((frame) => setCursor(frame));
  render();
  editor.render();
  velocityPlot.render();
  accelerationPlot.render();

  return {
    dispose() {
      draw.cancel();
      unsubscribeStore();
      unsubscribeSelection();
      unsubscribeFrame();
      editor.dispose();
      velocityPlot.dispose();
      accelerationPlot.dispose();
      root.remove();
    },
  };
}
