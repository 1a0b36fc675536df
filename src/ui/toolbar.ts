/**
 * The toolbar: the active curve's family and options (Catmull-Rom tension, B-spline order and
 * clamping), open/closed, the work plane, draw mode, point insert/delete, undo/redo and sharing.
 * Every control has a label or an accessible name, and a tooltip that names its shortcut.
 */
import type { Scene } from '../sim/scene';
import type { SceneStore } from '../sim/store';
import { SCENE_LIMITS } from '../sim/schema';
import { sampleScenes, type SampleScene } from '../sim/default-scene';
import type { Panel } from './context';
import { button, element, labelled, select } from './dom';
import type { EditorState } from './editor-state';
import {
  CURVE_VARIANTS,
  setBsplineClamped,
  setBsplineOrder,
  setClosed,
  setCurveVariant,
  setTension,
  variantOf,
  activeCurveId,
} from '../sim/curves/edits';
import { setWorkPlane } from '../sim/edits';

export interface ToolbarActions {
  /** Opens a lesson's example scene (one undo step). */
  openExample(example: SampleScene): void;
  newCurve(): void;
  /** Deletes the active curve and its objects (one undo step). */
  deleteCurve(): void;
  undo(): void;
  redo(): void;
  insertPoint(): void;
  deletePoint(): void;
  copyLink(): void;
  copyEmbedCode(): void;
}

export function mountToolbar(
  container: HTMLElement,
  store: SceneStore,
  editor: EditorState,
  actions: ToolbarActions,
): Panel {
  const root = element('div', {
    className: 'toolbar',
    attributes: { role: 'toolbar', 'aria-label': 'Editor tools' },
  });
  const curveId = (): string | null => activeCurveId(store.scene, editor.selection.curveId);
  const editCurve = (change: (scene: Scene, id: string) => Scene, coalesce?: string): void => {
    const id = curveId();
    if (id === null) return;
    store.update((scene) => change(scene, id), coalesce ? { coalesce } : undefined);
  };

  const type = select(CURVE_VARIANTS, (variant) =>
    editCurve((scene, id) => setCurveVariant(scene, id, variant)),
  );
  const closed = element('input', { attributes: { type: 'checkbox' } });
  closed.addEventListener('change', () =>
    editCurve((scene, id) => setClosed(scene, id, closed.checked)),
  );

  const tension = element('input', {
    className: 'range',
    attributes: { type: 'range', min: '0', max: '1', step: '0.05' },
  });
  const tensionValue = element('output', { className: 'field__value' });
  tension.addEventListener('input', () =>
    editCurve((scene, id) => setTension(scene, id, Number(tension.value)), 'tension'),
  );
  tension.addEventListener('change', () => store.endGesture());
  const tensionField = labelled('Tension', tension, 'toolbar-tension');
  tensionField.append(tensionValue);

  const order = element('input', {
    className: 'input input--short',
    attributes: {
      type: 'number',
      min: String(SCENE_LIMITS.orderMin),
      max: String(SCENE_LIMITS.orderMax),
      step: '1',
    },
  });
  order.addEventListener('change', () => {
    const k = Number(order.value);
    if (Number.isInteger(k) && k >= SCENE_LIMITS.orderMin && k <= SCENE_LIMITS.orderMax) {
      editCurve((scene, id) => setBsplineOrder(scene, id, k));
    } else {
      render();
    }
  });
  const clamped = element('input', { attributes: { type: 'checkbox' } });
  clamped.addEventListener('change', () =>
    editCurve((scene, id) => setBsplineClamped(scene, id, clamped.checked)),
  );
  const orderField = labelled('Order k', order, 'toolbar-order');
  const clampedField = labelled('Clamped', clamped, 'toolbar-clamped');

  const plane = select(
    [
      { value: 'xz', label: 'XZ (ground)' },
      { value: 'xy', label: 'XY (front)' },
      { value: 'yz', label: 'YZ (side)' },
    ] as const,
    (value) => store.update((scene) => setWorkPlane(scene, value)),
  );
  const through = element('input', { attributes: { type: 'checkbox' } });
  through.addEventListener('change', () => editor.setPlaneThroughSelected(through.checked));

  const draw = button(
    'Draw',
    'Draw mode: click the work plane to add points (D, Esc to leave)',
    () => editor.setDrawMode(!editor.drawMode),
    { className: 'button button--toggle' },
  );
  draw.dataset.test = 'draw';
  const newCurve = button('New curve', 'Start a new curve and draw its points (N)', () =>
    actions.newCurve(),
  );
  newCurve.dataset.test = 'new-curve';
  const deleteCurve = button('Delete curve', 'Delete this curve and the objects on it', () =>
    actions.deleteCurve(),
  );
  const insert = button('Insert', 'Insert a point after the selected one (I)', () =>
    actions.insertPoint(),
  );
  const remove = button('Delete', 'Delete the selected point (Delete)', () =>
    actions.deletePoint(),
  );
  const undo = button('Undo', 'Undo (Ctrl+Z)', () => actions.undo());
  const redo = button('Redo', 'Redo (Ctrl+Shift+Z or Ctrl+Y)', () => actions.redo());
  const copyLink = button('Copy link', 'Copy a link to this exact scene', () => actions.copyLink());
  copyLink.dataset.test = 'copy-link';
  const copyEmbed = button('Embed', 'Copy the <iframe> code that embeds this scene', () =>
    actions.copyEmbedCode(),
  );

  const examples = element('select', {
    className: 'select',
    attributes: {
      'aria-label': 'Open an example scene',
      title: 'Open an example scene (undoable)',
    },
    children: [
      element('option', { text: 'Examples…', attributes: { value: '' } }),
      ...sampleScenes.map((example) =>
        element('option', {
          text: example.title,
          attributes: { value: example.id, title: example.description },
        }),
      ),
    ],
  });
  examples.addEventListener('change', () => {
    const example = sampleScenes.find((e) => e.id === examples.value);
    examples.value = '';
    if (example) actions.openExample(example);
  });

  const group = (label: string, ...children: HTMLElement[]): HTMLElement =>
    element('div', {
      className: 'toolbar__group',
      attributes: { role: 'group', 'aria-label': label },
      children,
    });

  root.append(
    element('h1', { className: 'toolbar__title', text: 'Motion Lab' }),
    examples,
    group(
      'Curve',
      labelled('Curve', type, 'toolbar-curve-type'),
      tensionField,
      orderField,
      clampedField,
      labelled('Closed', closed, 'toolbar-closed'),
    ),
    group(
      'Drawing',
      labelled('Plane', plane, 'toolbar-plane'),
      labelled('Through selected point', through, 'toolbar-through'),
      draw,
      newCurve,
      deleteCurve,
      insert,
      remove,
    ),
    group('History', undo, redo),
    group('Share', copyLink, copyEmbed),
  );
  container.append(root);

  function render(): void {
    const scene = store.scene;
    const id = curveId();
    const curve = scene.curves.find((c) => c.id === id) ?? null;
    for (const control of [type, closed, tension, order, clamped])
      control.disabled = curve === null;
    if (curve !== null) {
      type.value = variantOf(curve);
      closed.checked = curve.closed;
      tension.value = String(curve.catmullRom.tension);
      tensionValue.textContent = curve.catmullRom.tension.toFixed(2);
      order.value = String(curve.bspline.order);
      clamped.checked = curve.bspline.clamped;
    }
    tensionField.hidden = curve?.type !== 'catmull-rom';
    orderField.hidden = curve?.type !== 'bspline';
    clampedField.hidden = curve?.type !== 'bspline';
    plane.value = scene.view.workPlane;
    through.checked = editor.planeThroughSelected;
    draw.setAttribute('aria-pressed', String(editor.drawMode));
    const hasPoint = editor.selection.pointIndex !== null;
    insert.disabled = !hasPoint;
    remove.disabled = !hasPoint;
    undo.disabled = !store.canUndo;
    redo.disabled = !store.canRedo;
  }
  render();
  const unsubscribers = [store.subscribe(render), editor.subscribe(render)];
  return {
    dispose() {
      for (const unsubscribe of unsubscribers) unsubscribe();
      root.remove();
    },
  };
}
