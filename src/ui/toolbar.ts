/**
 * The toolbar: the active curve's family and options (Catmull-Rom tension, B-spline order and
 * clamping), open/closed, the work plane, draw mode, point insert/delete, undo/redo and sharing.
 * Every control has a label or an accessible name, and a tooltip that names its shortcut. What
 * the controls show and what a family choice does are toolbar-model.ts (tested in Node).
 */
import type { Scene } from '../sim/scene';
import type { CommitResult, SceneStore } from '../sim/store';
import { sampleScenes, type SampleScene } from '../sim/default-scene';
import type { Panel } from './context';
import { button, element, labelled, select } from './dom';
import type { EditorState } from './editor-state';
import { createNumberField } from './fields/number-field';
import { chooseVariant, toolbarView } from './toolbar-model';
import {
  CURVE_VARIANTS,
  setBsplineClamped,
  setBsplineOrder,
  setClosed,
  setTension,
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

/**
 * The curve family select. A family the curve cannot take (one Bézier above the cap) is refused
 * here, with the alternative offered as a button, instead of freezing the tab or failing silently.
 */
function buildCurveType(store: SceneStore, editor: EditorState, rerender: () => void) {
  const typeMessage = element('span', {
    className: 'field__message',
    attributes: { role: 'alert', 'data-test': 'curve-type-message' },
  });
  const typeOffer = button('', '', () => undefined, { ariaLabel: null });
  typeOffer.dataset.test = 'curve-type-offer';
  typeOffer.hidden = true;
  let offered: Scene | null = null;
  typeOffer.addEventListener('click', () => {
    if (offered !== null) store.commit(offered);
    clearTypeMessage();
  });
  const clearTypeMessage = (): void => {
    typeMessage.textContent = '';
    typeOffer.hidden = true;
    offered = null;
  };
  const type = select(CURVE_VARIANTS, (variant) => {
    const choice = chooseVariant(store.scene, editor.selection, variant);
    clearTypeMessage();
    if (choice.kind === 'edit') {
      const result = store.commit(choice.scene);
      if (!result.ok) typeMessage.textContent = result.message;
    } else if (choice.kind === 'refused') {
      typeMessage.textContent = choice.message;
      typeOffer.textContent = choice.offer.label;
      typeOffer.hidden = false;
      offered = choice.offer.scene;
    }
    rerender();
  });
  return { select: type, message: typeMessage, offer: typeOffer };
}

/** The example scenes of the lessons, opened as one undoable step. */
function buildExamples(actions: ToolbarActions): HTMLSelectElement {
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

  return examples;
}

/** The toolbar's buttons, each with its shortcut in the tooltip. */
function buildButtons(editor: EditorState, actions: ToolbarActions) {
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
  return { draw, newCurve, deleteCurve, insert, remove, undo, redo, copyLink, copyEmbed };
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
  const editCurve = (
    change: (scene: Scene, id: string) => Scene,
    coalesce?: string,
  ): CommitResult | undefined => {
    const id = curveId();
    if (id === null) return undefined;
    return store.update((scene) => change(scene, id), coalesce ? { coalesce } : undefined);
  };

  const curveType = buildCurveType(store, editor, () => render());
  const type = curveType.select;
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
  const tensionField = labelled('Tension', tension, { id: 'toolbar-tension' });
  tensionField.append(tensionValue);

  const orderField = createNumberField({
    label: 'Order k',
    id: 'toolbar-order',
    labelClass: 'field',
    inputClass: 'input input--short',
    integer: true,
    apply: (k) => editCurve((scene, id) => setBsplineOrder(scene, id, k)),
  });
  const clamped = element('input', { attributes: { type: 'checkbox' } });
  clamped.addEventListener('change', () =>
    editCurve((scene, id) => setBsplineClamped(scene, id, clamped.checked)),
  );
  const clampedField = labelled('Clamped', clamped, { id: 'toolbar-clamped' });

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

  const { draw, newCurve, deleteCurve, insert, remove, undo, redo, copyLink, copyEmbed } =
    buildButtons(editor, actions);
  const examples = buildExamples(actions);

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
      labelled('Curve', type, { id: 'toolbar-curve-type' }),
      curveType.message,
      curveType.offer,
      tensionField,
      orderField.element,
      clampedField,
      labelled('Closed', closed, { id: 'toolbar-closed' }),
    ),
    group(
      'Drawing',
      labelled('Plane', plane, { id: 'toolbar-plane' }),
      labelled('Through selected point', through, { id: 'toolbar-through' }),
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
    const view = toolbarView(store.scene, editor.selection);
    for (const control of [type, closed, tension, orderField.input, clamped])
      control.disabled = !view.hasCurve;
    if (view.variant !== null) {
      type.value = view.variant;
      closed.checked = view.closed;
      tension.value = String(view.tension);
      tensionValue.textContent = view.tensionText;
      orderField.setLimits({ min: view.orderMin, max: view.orderMax });
      orderField.show(view.order);
      clamped.checked = view.clamped;
    }
    tensionField.hidden = !view.showTension;
    orderField.element.hidden = !view.showBspline;
    clampedField.hidden = !view.showBspline;
    plane.value = view.workPlane;
    through.checked = editor.planeThroughSelected;
    draw.setAttribute('aria-pressed', String(editor.drawMode));
    insert.disabled = !view.hasPoint;
    remove.disabled = !view.hasPoint;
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
