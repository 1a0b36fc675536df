/**
 * Numeric entry of the selected point: x, y and z as text fields. A value is committed on Enter
 * or when the field loses focus; anything that is not a finite number in the scene's coordinate
 * range (NaN, "abc", 1e999) shows an inline message next to the field and changes nothing.
 */
import type { Vec3 } from '../core/vector';
import type { SceneStore } from '../sim/store';
import { SCENE_LIMITS } from '../sim/schema';
import type { Panel } from './context';
import { button, element } from './dom';
import type { EditorState } from './editor-state';
import { movePoint } from './scene-edits';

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

export interface InspectorActions {
  insertPoint(): void;
  deletePoint(): void;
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
    attributes: { role: 'alert', 'aria-live': 'assertive', 'data-test': 'inspector-message' },
  });
  const inputs = AXES.map((axis) => {
    const input = element('input', {
      className: 'input',
      attributes: {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        id: `inspector-${axis}`,
        'aria-label': `${axis} coordinate of the selected point`,
        'data-test': `inspector-${axis}`,
      },
    });
    const label = element('label', {
      className: 'field',
      attributes: { for: input.id },
      children: [element('span', { className: 'field__label', text: axis }), input],
    });
    fields.append(label);
    return input;
  });
  const buttons = element('div', {
    className: 'inspector__buttons',
    children: [
      button('Insert after', 'Insert a point after the selected one (I)', () =>
        actions.insertPoint(),
      ),
      button('Delete point', 'Delete the selected point (Delete)', () => actions.deletePoint()),
    ],
  });
  root.append(heading, hint, fields, message, buttons);
  container.append(root);

  const selectedPoint = (): { curveId: string; index: number; point: Vec3 } | null => {
    const { curveId, pointIndex } = editor.selection;
    if (curveId === null || pointIndex === null) return null;
    const point = store.scene.curves.find((c) => c.id === curveId)?.points[pointIndex];
    return point ? { curveId, index: pointIndex, point } : null;
  };

  const commit = (axisIndex: number): void => {
    const selected = selectedPoint();
    const input = inputs[axisIndex]!;
    if (selected === null) return;
    const parsed = parseCoordinate(input.value, AXES[axisIndex]!);
    if (!parsed.ok) {
      message.textContent = parsed.message;
      input.setAttribute('aria-invalid', 'true');
      input.setAttribute('aria-describedby', 'inspector-message');
      return;
    }
    message.textContent = '';
    input.removeAttribute('aria-invalid');
    const point = selected.point.slice() as [number, number, number];
    point[axisIndex] = parsed.value;
    store.update((scene) => movePoint(scene, selected.curveId, selected.index, point));
    render();
  };
  message.id = 'inspector-message';
  inputs.forEach((input, i) => {
    input.addEventListener('change', () => commit(i));
    input.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') commit(i);
      if (event.key === 'Escape') {
        message.textContent = '';
        input.removeAttribute('aria-invalid');
        render(true);
        input.blur();
      }
    });
  });

  function render(force = false): void {
    const selected = selectedPoint();
    hint.hidden = selected !== null;
    fields.hidden = selected === null;
    buttons.hidden = selected === null;
    if (selected === null) {
      heading.textContent = 'Point';
      message.textContent = '';
      return;
    }
    const curve = store.scene.curves.find((c) => c.id === selected.curveId)!;
    heading.textContent = `Point ${selected.index + 1} of ${curve.points.length} · ${curve.name}`;
    inputs.forEach((input, i) => {
      // Never overwrite what the user is typing (or an invalid entry they are fixing).
      if (!force && (document.activeElement === input || input.hasAttribute('aria-invalid')))
        return;
      input.value = formatCoordinate(selected.point[i]!);
    });
  }
  render();
  let lastSelection = editor.selection;
  const unsubscribers = [
    store.subscribe(() => render()),
    editor.subscribe(() => {
      const changed = editor.selection !== lastSelection;
      lastSelection = editor.selection;
      if (changed) {
        message.textContent = '';
        for (const input of inputs) input.removeAttribute('aria-invalid');
      }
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
