/**
 * The "Scene" tab: title and notes (plain text, shown with textContent everywhere), the bead
 * counts of the lecture's first picture, and what the view shows (control polygon, grid, axes).
 */
import type { SceneStore } from '../sim/store';
import { SCENE_LIMITS } from '../sim/schema';
import type { AppContext, Panel } from './context';
import { element, labelled } from './dom';
import { setBeads, setText, setView } from '../sim/edits';
import { parseBounded } from './timeline-bar';

export function mountSceneSettings(container: HTMLElement, context: AppContext): Panel {
  const store: SceneStore = context.store;
  const root = element('div', { className: 'settings' });
  const title = element('input', {
    className: 'input',
    attributes: { type: 'text', maxlength: String(SCENE_LIMITS.titleCharacters) },
  });
  title.addEventListener('input', () =>
    store.update((scene) => setText(scene, { title: title.value }), { coalesce: 'title' }),
  );
  title.addEventListener('change', () => store.endGesture());
  const notes = element('textarea', {
    className: 'input input--area',
    attributes: { rows: '4', maxlength: String(SCENE_LIMITS.notesCharacters) },
  });
  notes.addEventListener('input', () =>
    store.update((scene) => setText(scene, { notes: notes.value }), { coalesce: 'notes' }),
  );
  notes.addEventListener('change', () => store.endGesture());

  const count = element('input', {
    className: 'input input--short',
    attributes: { type: 'text', inputmode: 'numeric', autocomplete: 'off' },
  });
  const countMessage = element('span', {
    className: 'field__message',
    attributes: { role: 'alert', 'aria-live': 'assertive' },
  });
  count.addEventListener('change', () => {
    const parsed = parseBounded(count.value, 0, SCENE_LIMITS.beads, true);
    if (!parsed.ok) {
      countMessage.textContent = `Beads: ${parsed.message}`;
      count.setAttribute('aria-invalid', 'true');
      return;
    }
    countMessage.textContent = '';
    count.removeAttribute('aria-invalid');
    store.update((scene) => setBeads(scene, { count: parsed.value }));
  });

  const checkbox = (onChange: (checked: boolean) => void): HTMLInputElement => {
    const input = element('input', { attributes: { type: 'checkbox' } });
    input.addEventListener('change', () => onChange(input.checked));
    return input;
  };
  const equalU = checkbox((on) => store.update((scene) => setBeads(scene, { equalU: on })));
  const equalS = checkbox((on) => store.update((scene) => setBeads(scene, { equalS: on })));
  const polygon = checkbox((on) => store.update((scene) => setView(scene, { controlPolygon: on })));
  const grid = checkbox((on) => store.update((scene) => setView(scene, { grid: on })));
  const axes = checkbox((on) => store.update((scene) => setView(scene, { axes: on })));

  root.append(
    labelled('Title', title, { id: 'scene-title' }),
    labelled('Notes', notes, { id: 'scene-notes' }),
    element('fieldset', {
      className: 'fieldset',
      children: [
        element('legend', { text: 'Beads (the lecture’s first picture)' }),
        labelled('Beads per curve', count, { id: 'scene-bead-count' }),
        countMessage,
        labelled('Equal Δu (parameter steps)', equalU, { id: 'scene-equal-u' }),
        labelled('Equal Δs (arc-length steps)', equalS, { id: 'scene-equal-s' }),
      ],
    }),
    element('fieldset', {
      className: 'fieldset',
      children: [
        element('legend', { text: 'Show' }),
        labelled('Control polygon', polygon, { id: 'scene-polygon' }),
        labelled('Grid', grid, { id: 'scene-grid' }),
        labelled('Axes', axes, { id: 'scene-axes' }),
      ],
    }),
  );
  container.append(root);

  const render = (): void => {
    const scene = store.scene;
    if (document.activeElement !== title) title.value = scene.title;
    if (document.activeElement !== notes) notes.value = scene.notes;
    if (document.activeElement !== count && !count.hasAttribute('aria-invalid')) {
      count.value = String(scene.view.beads.count);
    }
    equalU.checked = scene.view.beads.equalU;
    equalS.checked = scene.view.beads.equalS;
    polygon.checked = scene.view.controlPolygon;
    grid.checked = scene.view.grid;
    axes.checked = scene.view.axes;
  };
  render();
  const unsubscribe = store.subscribe(render);
  return {
    dispose() {
      unsubscribe();
      root.remove();
    },
  };
}
