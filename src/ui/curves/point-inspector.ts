/**
 * Numeric entry of the selected point: x, y and z as text fields. A value is committed on Enter
 * or when the field loses focus; anything that is not a finite number in the scene's coordinate
 * range (NaN, "abc", 1e999) shows an inline message next to the field and changes nothing.
 *
 * On a Hermite curve the point's tangent T (dP/du in the segments' own parameter; its handle in
 * the view sits at P + T/3) is entered the same way, with the same refusals. Setting one tangent
 * of a curve whose tangents are derived writes the derived ones first, so only that one changes;
 * "Derive tangents" returns the whole curve to the Catmull-Rom tangents (an empty list).
 */
import { hermiteTangentsOf } from '../../core/curves/spline';
import type { Vec3 } from '../../core/vector';
import type { SceneStore } from '../../sim/store';
import { SCENE_LIMITS } from '../../sim/schema';
import type { Panel } from '../context';
import { button, element } from '../dom';
import type { EditorState } from '../editor-state';
import { deriveTangents, movePoint, setTangent } from '../../sim/curves/edits';

const AXES = ['x', 'y', 'z'] as const;

export type CoordinateParse = { ok: true; value: number } | { ok: false; message: string };

/** Reads one coordinate typed by the user. Accepts what `Number` accepts, nothing non-finite. */
export function parseCoordinate(text: string, axis: string): CoordinateParse {
  const trimmed = text.trim().replace(/^\+/, '');
  if (trimmed === '') return { ok: false, message: `${axis} is empty: type a number such as 1.5.` };
  const value = Number(trimmed);
  if (!Number.isFinite(value)) {
    return {
      ok: false,
      message: `${axis}: “${trimmed}” is not a number. Type a number such as 1.5.`,
    };
  }
  if (Math.abs(value) > SCENE_LIMITS.coordinate) {
    return {
      ok: false,
      message: `${axis} must be between −${SCENE_LIMITS.coordinate} and ${SCENE_LIMITS.coordinate}.`,
    };
  }
  return { ok: true, value };
}

/** Shortest text that reads back as the same number, trimmed of float noise for display. */
const formatCoordinate = (value: number): string => String(Number(value.toPrecision(12)));

/** A labelled text field for one number, appended to `container` (`parseCoordinate` reads it). */
function numberField(
  container: HTMLElement,
  id: string,
  label: string,
  description: string,
): HTMLInputElement {
  const input = element('input', {
    className: 'input',
    attributes: {
      type: 'text',
      inputmode: 'decimal',
      autocomplete: 'off',
      spellcheck: 'false',
      id,
      'aria-label': description,
      'data-test': id,
    },
  });
  container.append(
    element('label', {
      className: 'field',
      attributes: { for: id },
      children: [element('span', { className: 'field__label', text: label }), input],
    }),
  );
  return input;
}

/** Enter or leaving the field commits; Escape gives up the entry. */
function listenForCommit(input: HTMLInputElement, onCommit: () => void, onEscape: () => void) {
  input.addEventListener('change', onCommit);
  input.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') onCommit();
    if (event.key === 'Escape') onEscape();
  });
}

export interface InspectorActions {
  insertPoint(): void;
  deletePoint(): void;
}

/** The selected point, when there is one. */
function selectedPointOf(
  store: SceneStore,
  editor: EditorState,
): { curveId: string; index: number; point: Vec3 } | null {
  const { curveId, pointIndex } = editor.selection;
  if (curveId === null || pointIndex === null) return null;
  const point = store.scene.curves.find((c) => c.id === curveId)?.points[pointIndex];
  return point ? { curveId, index: pointIndex, point } : null;
}

/** The selected point's curve when it is a Hermite curve with a tangent to show, else null. */
function selectedTangentOf(
  store: SceneStore,
  editor: EditorState,
): { curveId: string; index: number; tangent: Vec3 } | null {
  const selected = selectedPointOf(store, editor);
  if (selected === null) return null;
  const curve = store.scene.curves.find((c) => c.id === selected.curveId)!;
  if (curve.type !== 'hermite' || curve.points.length < 2) return null;
  const tangent = hermiteTangentsOf(curve)[selected.index]!;
  return { curveId: selected.curveId, index: selected.index, tangent };
}

/** Where the selected tangent comes from, in words. */
function tangentSourceText(curve: { tangents: readonly unknown[]; points: readonly unknown[] }) {
  if (curve.tangents.length >= curve.points.length)
    return 'Set by hand. The handle in the view is at P + T/3.';
  return curve.tangents.length === 0
    ? 'Derived from the neighbouring points (Catmull-Rom). Drag its handle or type to set it.'
    : 'Partly derived from the neighbouring points (Catmull-Rom), partly set by hand.';
}

/** Never overwrite what the user is typing (or an invalid entry they are fixing). */
function showValues(inputs: readonly HTMLInputElement[], values: Vec3, force: boolean): void {
  inputs.forEach((input, i) => {
    if (!force && (document.activeElement === input || input.hasAttribute('aria-invalid'))) return;
    input.value = formatCoordinate(values[i]!);
  });
}

function showTangent(
  store: SceneStore,
  editor: EditorState,
  parts: ReturnType<typeof buildTangentSection>,
  force: boolean,
): void {
  const selected = selectedTangentOf(store, editor);
  parts.section.hidden = selected === null;
  if (selected === null) return;
  const curve = store.scene.curves.find((c) => c.id === selected.curveId)!;
  parts.source.textContent = tangentSourceText(curve);
  parts.derive.disabled = curve.tangents.length === 0;
  showValues(parts.inputs, selected.tangent, force);
}

/** The tangent section: heading, source line, three fields and the reset button. */
function buildTangentSection(onDerive: () => void) {
  const heading = element('h3', {
    className: 'section__heading',
    text: 'Tangent',
    attributes: { id: 'inspector-tangent-heading' },
  });
  const source = element('p', {
    className: 'hint',
    attributes: { 'data-test': 'inspector-tangent-source', 'aria-live': 'polite' },
  });
  const fields = element('div', { className: 'inspector__fields' });
  const inputs = AXES.map((axis) =>
    numberField(
      fields,
      `inspector-tangent-${axis}`,
      `T${axis}`,
      `${axis} component of the selected point's tangent`,
    ),
  );
  const derive = button(
    'Derive tangents',
    'Reset every tangent of this curve to the Catmull-Rom tangents, derived from the neighbouring points',
    onDerive,
  );
  derive.setAttribute('data-test', 'inspector-derive-tangents');
  const section = element('div', {
    className: 'inspector__tangent',
    attributes: { role: 'group', 'aria-labelledby': 'inspector-tangent-heading' },
    children: [
      heading,
      source,
      fields,
      element('div', { className: 'inspector__buttons', children: [derive] }),
    ],
  });
  return { section, source, inputs, derive };
}

/** Insert after and delete the selected point. */
function buildButtons(actions: InspectorActions): HTMLElement {
  return element('div', {
    className: 'inspector__buttons',
    children: [
      button('Insert after', 'Insert a point after the selected one (I)', () =>
        actions.insertPoint(),
      ),
      button('Delete point', 'Delete the selected point (Delete)', () => actions.deletePoint()),
    ],
  });
}

export function mountPointInspector(
  container: HTMLElement,
  store: SceneStore,
  editor: EditorState,
  actions: InspectorActions,
): Panel {
  const root = element('section', {
    className: 'inspector',
    attributes: { 'aria-labelledby': 'inspector-heading' },
  });
  const heading = element('h2', {
    className: 'section__heading',
    text: 'Point',
    attributes: { id: 'inspector-heading' },
  });
  const hint = element('p', {
    className: 'hint',
    text: 'Select a point by clicking its handle, or press Draw and click the plane to add points.',
  });
  const fields = element('div', { className: 'inspector__fields' });
  const message = element('p', {
    className: 'field__message',
    attributes: {
      id: 'inspector-message',
      role: 'alert',
      'aria-live': 'assertive',
      'data-test': 'inspector-message',
    },
  });
  const inputs = AXES.map((axis) =>
    numberField(fields, `inspector-${axis}`, axis, `${axis} coordinate of the selected point`),
  );
  const buttons = buildButtons(actions);
  // The Hermite tangent of the selected point: three fields, where it comes from, and a reset.
  const tangent = buildTangentSection(() => {
    const selected = selectedPoint();
    if (selected === null) return;
    store.update((scene) => deriveTangents(scene, selected.curveId));
    clearMessage();
    render(true);
    // The button is now disabled and would drop the keyboard focus: keep it in the section.
    if (document.activeElement === tangent.derive || document.activeElement === document.body)
      tangentInputs[0]!.focus();
  });
  const { section: tangentSection, inputs: tangentInputs } = tangent;
  root.append(heading, hint, fields, tangentSection, message, buttons);
  container.append(root);

  const selectedPoint = () => selectedPointOf(store, editor);
  const selectedTangent = () => selectedTangentOf(store, editor);

  const allInputs = [...inputs, ...tangentInputs];
  const clearMessage = (): void => {
    message.textContent = '';
    for (const input of allInputs) input.removeAttribute('aria-invalid');
  };

  /** Reads a field; on a refusal shows the message, marks the field, and returns null. */
  const read = (input: HTMLInputElement, name: string): number | null => {
    const parsed = parseCoordinate(input.value, name);
    if (!parsed.ok) {
      message.textContent = parsed.message;
      input.setAttribute('aria-invalid', 'true');
      input.setAttribute('aria-describedby', 'inspector-message');
      return null;
    }
    message.textContent = '';
    input.removeAttribute('aria-invalid');
    return parsed.value;
  };

  /** An edit the store's gate refused (issue 13, item 4): its message at the field. */
  const refuse = (input: HTMLInputElement, name: string, reason: string, kept: number): void => {
    message.textContent = `${name}: refused, ${reason}; kept ${formatCoordinate(kept)}`;
    input.setAttribute('aria-invalid', 'true');
    input.setAttribute('aria-describedby', 'inspector-message');
    input.value = formatCoordinate(kept);
  };

  const commit = (axisIndex: number): void => {
    const selected = selectedPoint();
    if (selected === null) return;
    const value = read(inputs[axisIndex]!, AXES[axisIndex]!);
    if (value === null) return;
    const point = selected.point.slice() as [number, number, number];
    point[axisIndex] = value;
    const result = store.update((scene) =>
      movePoint(scene, selected.curveId, selected.index, point),
    );
    if (!result.ok)
      refuse(inputs[axisIndex]!, AXES[axisIndex]!, result.message, selected.point[axisIndex]!);
    render();
  };

  const commitTangent = (axisIndex: number): void => {
    const selected = selectedTangent();
    if (selected === null) return;
    const value = read(tangentInputs[axisIndex]!, `tangent ${AXES[axisIndex]!}`);
    if (value === null) return;
    const tangent = selected.tangent.slice() as [number, number, number];
    tangent[axisIndex] = value;
    const result = store.update((scene) =>
      setTangent(scene, selected.curveId, selected.index, tangent),
    );
    if (!result.ok)
      refuse(
        tangentInputs[axisIndex]!,
        `tangent ${AXES[axisIndex]!}`,
        result.message,
        selected.tangent[axisIndex]!,
      );
    render();
  };

  const listen = (input: HTMLInputElement, onCommit: () => void): void =>
    listenForCommit(input, onCommit, () => {
      message.textContent = '';
      input.removeAttribute('aria-invalid');
      render(true);
      input.blur();
    });
  inputs.forEach((input, i) => listen(input, () => commit(i)));
  tangentInputs.forEach((input, i) => listen(input, () => commitTangent(i)));

  function render(force = false): void {
    const selected = selectedPoint();
    hint.hidden = selected !== null;
    fields.hidden = selected === null;
    buttons.hidden = selected === null;
    renderTangent(force);
    if (selected === null) {
      heading.textContent = 'Point';
      message.textContent = '';
      return;
    }
    const curve = store.scene.curves.find((c) => c.id === selected.curveId)!;
    heading.textContent = `Point ${selected.index + 1} of ${curve.points.length} · ${curve.name}`;
    showValues(inputs, selected.point, force);
  }
  const renderTangent = (force: boolean) => showTangent(store, editor, tangent, force);

  render();
  let lastSelection = editor.selection;
  const unsubscribers = [
    store.subscribe(() => render()),
    editor.subscribe(() => {
      const changed = editor.selection !== lastSelection;
      lastSelection = editor.selection;
      if (changed) clearMessage();
      render(changed);
    }),
  ];
  return {
    dispose() {
      for (const unsubscribe of unsubscribers) unsubscribe();
      root.remove();
    },
  };
}
