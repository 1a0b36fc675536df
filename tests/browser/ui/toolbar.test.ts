// The toolbar edits the active curve through the store (undoable) and shows only the options of
// its family: tension for Catmull-Rom, order k and clamping for B-splines.
import { afterEach, describe, expect, it } from 'vitest';
import { defaultScene } from '../../../src/sim/default-scene';
import { SceneStore } from '../../../src/sim/store';
import { SCENE_LIMITS } from '../../../src/sim/limits';
import { EditorState } from '../../../src/ui/editor-state';
import { mountToolbar, type ToolbarActions } from '../../../src/ui/toolbar';

afterEach(() => document.body.replaceChildren());

const noActions: ToolbarActions = {
  openExample: () => undefined,
  newCurve: () => undefined,
  deleteCurve: () => undefined,
  undo: () => undefined,
  redo: () => undefined,
  insertPoint: () => undefined,
  deletePoint: () => undefined,
  copyLink: () => undefined,
  copyEmbedCode: () => undefined,
};

function setUp() {
  const store = new SceneStore(defaultScene());
  const editor = new EditorState();
  mountToolbar(document.body, store, editor, noActions);
  const byId = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
  return { store, editor, byId };
}

describe('toolbar', () => {
  it('switches the family as one undoable edit and shows that family’s options', () => {
    const { store, byId } = setUp();
    const type = byId<HTMLSelectElement>('toolbar-curve-type');
    expect(type.value).toBe('catmull-rom-centripetal');
    expect(byId('toolbar-tension').closest('label')!.hidden).toBe(false);
    expect(byId('toolbar-order').closest<HTMLElement>('.number-field')!.hidden).toBe(true);
    type.value = 'bspline';
    type.dispatchEvent(new Event('change'));
    expect(store.scene.curves[0]!.type).toBe('bspline');
    expect(store.canUndo).toBe(true);
    expect(byId('toolbar-order').closest<HTMLElement>('.number-field')!.hidden).toBe(false);
    expect(byId('toolbar-tension').closest('label')!.hidden).toBe(true);
    const order = byId<HTMLInputElement>('toolbar-order');
    order.value = '3';
    order.dispatchEvent(new Event('change'));
    expect(store.scene.curves[0]!.bspline.order).toBe(3);
    // Issue 13, item 5: an order above the cap is replaced by the cap, visibly and with a
    // reason; words restore the order in use, with a message.
    const message = order.closest('.number-field')!.querySelector('.number-field__message')!;
    order.value = '99';
    order.dispatchEvent(new Event('change'));
    expect(store.scene.curves[0]!.bspline.order).toBe(10);
    expect(order.value).toBe('10');
    expect(message.textContent).toBe('Order k: at most 10; using 10');
    order.value = 'three';
    order.dispatchEvent(new Event('change'));
    expect(store.scene.curves[0]!.bspline.order).toBe(10);
    expect(order.value).toBe('10');
    expect(message.textContent).toBe('Order k: “three” is not a number; kept 10');
    expect(order.getAttribute('aria-invalid')).toBe('true');
  });

  it('refuses one Bézier above the cap with a message naming it and offers piecewise cubic', () => {
    const { store, editor, byId } = setUp();
    const points = Array.from(
      { length: SCENE_LIMITS.singleBezierPoints + 1 },
      (_, i) => [i, 0, Math.sin(i)] as const,
    );
    store.update((scene) => ({
      ...scene,
      curves: scene.curves.map((c, i) => (i === 0 ? { ...c, points } : c)),
    }));
    editor.select({ curveId: store.scene.curves[0]!.id });
    const before = store.scene;
    const type = byId<HTMLSelectElement>('toolbar-curve-type');
    type.value = 'bezier-single';
    type.dispatchEvent(new Event('change'));
    expect(store.scene).toBe(before);
    expect(type.value).toBe('catmull-rom-centripetal');
    const message = document.querySelector('[data-test="curve-type-message"]')!;
    expect(message.textContent).toContain('at most 41 points (degree 40)');
    expect(message.textContent).toContain('42 points would have degree 41');
    const offer = document.querySelector<HTMLButtonElement>('[data-test="curve-type-offer"]')!;
    expect(offer.hidden).toBe(false);
    expect(offer.textContent).toBe('Use piecewise cubic Bézier');
    offer.click();
    expect(store.scene.curves[0]!.type).toBe('bezier');
    expect(store.scene.curves[0]!.bezier.mode).toBe('piecewise-cubic');
    expect(type.value).toBe('bezier-piecewise-cubic');
    expect(offer.hidden).toBe(true);
    expect(message.textContent).toBe('');
  });

  it('coalesces a tension drag into one undo step', () => {
    const { store, byId } = setUp();
    const tension = byId<HTMLInputElement>('toolbar-tension');
    for (const value of ['0.3', '0.2', '0.1']) {
      tension.value = value;
      tension.dispatchEvent(new Event('input'));
    }
    tension.dispatchEvent(new Event('change'));
    expect(store.scene.curves[0]!.catmullRom.tension).toBe(0.1);
    store.undo();
    expect(store.scene.curves[0]!.catmullRom.tension).toBe(0.5);
    expect(store.canUndo).toBe(false);
  });

  it('closes the curve, sets the work plane and reflects draw mode and history', () => {
    const { store, editor, byId } = setUp();
    const closed = byId<HTMLInputElement>('toolbar-closed');
    closed.checked = true;
    closed.dispatchEvent(new Event('change'));
    expect(store.scene.curves[0]!.closed).toBe(true);
    const plane = byId<HTMLSelectElement>('toolbar-plane');
    plane.value = 'yz';
    plane.dispatchEvent(new Event('change'));
    expect(store.scene.view.workPlane).toBe('yz');
    const draw = document.querySelector('[data-test="draw"]')!;
    expect(draw.getAttribute('aria-pressed')).toBe('false');
    editor.setDrawMode(true);
    expect(draw.getAttribute('aria-pressed')).toBe('true');
    const undo = document.querySelector('button[title="Undo (Ctrl+Z)"]') as HTMLButtonElement;
    expect(undo.disabled).toBe(false);
    store.undo();
    store.undo();
    expect(undo.disabled).toBe(true);
  });
});
