// Numeric entry of a point's coordinates: what the user types is read as a number or refused
// with a message that says why; the panel shows it next to the field and changes nothing.
import { afterEach, describe, expect, it } from 'vitest';
import { defaultScene } from '../../../../src/sim/default-scene';
import { SceneStore } from '../../../../src/sim/store';
import { EditorState } from '../../../../src/ui/editor-state';
import { mountPointInspector, parseCoordinate } from '../../../../src/ui/curves/point-inspector';
import { catmullRomTangents } from '../../../../src/core/curves/catmull-rom';
import type { Scene } from '../../../../src/sim/scene';

afterEach(() => document.body.replaceChildren());

describe('parseCoordinate', () => {
  it('reads decimal, signed and exponent forms exactly', () => {
    expect(parseCoordinate('1.5', 'x')).toEqual({ ok: true, value: 1.5 });
    expect(parseCoordinate(' -0.25 ', 'x')).toEqual({ ok: true, value: -0.25 });
    expect(parseCoordinate('+2e-3', 'x')).toEqual({ ok: true, value: 0.002 });
    expect(parseCoordinate('0.1234567890123456', 'x')).toEqual({
      ok: true,
      value: 0.1234567890123456,
    });
  });

  it('refuses NaN, text, Infinity, overflow, empty input and values beyond the scene range', () => {
    for (const text of ['NaN', 'abc', 'Infinity', '1e999', '1,5', '0x', '']) {
      const result = parseCoordinate(text, 'y');
      expect(result.ok, text).toBe(false);
      if (!result.ok) expect(result.message).toMatch(/^y/);
    }
    expect(parseCoordinate('2e6', 'z').ok).toBe(false);
  });
});

describe('point inspector', () => {
  it('shows the message inline and leaves the scene unchanged on NaN, then takes a number', () => {
    const store = new SceneStore(defaultScene());
    const editor = new EditorState();
    const container = document.createElement('div');
    document.body.append(container);
    mountPointInspector(container, store, editor, {
      insertPoint: () => undefined,
      deletePoint: () => undefined,
    });
    editor.select({ curveId: 'curve-1', pointIndex: 1 });
    const x = container.querySelector<HTMLInputElement>('[data-test="inspector-x"]')!;
    const message = container.querySelector<HTMLElement>('[data-test="inspector-message"]')!;
    expect(x.value).toBe(String(store.scene.curves[0]!.points[1]![0]));
    const before = store.scene;
    x.value = 'NaN';
    x.dispatchEvent(new Event('change'));
    expect(message.textContent).toMatch(/“NaN” is not a number/);
    expect(message.getAttribute('role')).toBe('alert');
    expect(x.getAttribute('aria-invalid')).toBe('true');
    expect(store.scene).toBe(before);
    x.value = '2.5';
    x.dispatchEvent(new Event('change'));
    expect(store.scene.curves[0]!.points[1]![0]).toBe(2.5);
    expect(message.textContent).toBe('');
    expect(store.canUndo).toBe(true);
  });

  it('renders the curve name as text, never as HTML', () => {
    const scene = defaultScene();
    const hostile = {
      ...scene,
      curves: [{ ...scene.curves[0]!, name: '<img src=x onerror=alert(1)>' }],
    };
    const store = new SceneStore(hostile);
    const editor = new EditorState();
    const container = document.createElement('div');
    document.body.append(container);
    mountPointInspector(container, store, editor, {
      insertPoint: () => undefined,
      deletePoint: () => undefined,
    });
    editor.select({ curveId: 'curve-1', pointIndex: 0 });
    expect(container.querySelector('img')).toBeNull();
    expect(container.textContent).toContain('<img src=x onerror=alert(1)>');
  });
});

/** The default scene with its curve as a Hermite curve whose tangents are derived. */
function hermiteScene(): Scene {
  const scene = defaultScene();
  return { ...scene, curves: [{ ...scene.curves[0]!, type: 'hermite', tangents: [] }] };
}

function mountTangents(scene: Scene, pointIndex = 1) {
  const store = new SceneStore(scene);
  const editor = new EditorState();
  const container = document.createElement('div');
  document.body.append(container);
  mountPointInspector(container, store, editor, {
    insertPoint: () => undefined,
    deletePoint: () => undefined,
  });
  editor.select({ curveId: 'curve-1', pointIndex });
  const field = (axis: string) =>
    container.querySelector<HTMLInputElement>(`[data-test="inspector-tangent-${axis}"]`)!;
  const derive = container.querySelector<HTMLButtonElement>(
    '[data-test="inspector-derive-tangents"]',
  )!;
  const message = container.querySelector<HTMLElement>('[data-test="inspector-message"]')!;
  const source = container.querySelector<HTMLElement>('[data-test="inspector-tangent-source"]')!;
  return { store, editor, container, field, derive, message, source };
}

describe('point inspector: Hermite tangent', () => {
  it('shows the derived tangent of the selected point, labelled for screen readers', () => {
    const scene = hermiteScene();
    const { container, field, derive, source } = mountTangents(scene, 2);
    const spec = scene.curves[0]!;
    const derived = catmullRomTangents(spec.points, false, spec.catmullRom.tension)[2]!;
    ['x', 'y', 'z'].forEach((axis, i) => {
      expect(Number(field(axis).value)).toBeCloseTo(derived[i]!, 10);
      expect(field(axis).getAttribute('aria-label')).toBe(
        `${axis} component of the selected point's tangent`,
      );
      expect(container.querySelector(`label[for="${field(axis).id}"]`)).not.toBeNull();
    });
    expect(source.textContent).toMatch(/Derived from the neighbouring points/);
    expect(derive.textContent).toBe('Derive tangents');
    expect(derive.getAttribute('aria-label')).toMatch(/Catmull-Rom/);
    expect(derive.disabled).toBe(true);
  });

  it('hides the tangent fields for a curve of another family', () => {
    const { field } = mountTangents(defaultScene());
    expect(field('x').closest<HTMLElement>('.inspector__tangent')!.hidden).toBe(true);
  });

  it('refuses NaN and text with a message and keeps the old tangent, then takes a number', () => {
    const scene = hermiteScene();
    const { store, field, message } = mountTangents(scene, 1);
    const tx = field('x');
    for (const bad of ['NaN', 'abc', '1e999', '']) {
      tx.value = bad;
      tx.dispatchEvent(new Event('change'));
      expect(message.textContent).toMatch(/^tangent x/);
      expect(tx.getAttribute('aria-invalid')).toBe('true');
      expect(store.scene).toBe(scene);
    }
    const before = catmullRomTangents(
      scene.curves[0]!.points,
      false,
      scene.curves[0]!.catmullRom.tension,
    );
    tx.value = '3.25';
    tx.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter' }));
    const tangents = store.scene.curves[0]!.tangents;
    expect(message.textContent).toBe('');
    expect(tx.hasAttribute('aria-invalid')).toBe(false);
    // Only the entered component of this tangent changed; the others were written as derived.
    expect(tangents).toHaveLength(before.length);
    tangents.forEach((t, i) =>
      expect(t).toEqual(i === 1 ? [3.25, before[1]![1], before[1]![2]] : before[i]),
    );
    store.undo();
    expect(store.scene).toBe(scene);
  });

  it('derives the tangents again with the button: an empty list, one undo step', () => {
    const { store, field, derive, source } = mountTangents(hermiteScene(), 0);
    const tz = field('z');
    tz.value = '-4';
    tz.dispatchEvent(new Event('change'));
    expect(store.scene.curves[0]!.tangents[0]![2]).toBe(-4);
    expect(source.textContent).toMatch(/Set by hand/);
    expect(derive.disabled).toBe(false);
    const edited = store.scene;
    derive.focus();
    derive.click();
    expect(store.scene.curves[0]!.tangents).toEqual([]);
    expect(Number(tz.value)).not.toBe(-4);
    expect(derive.disabled).toBe(true);
    // The keyboard focus stays in the tangent section instead of falling to the page.
    expect(document.activeElement).toBe(field('x'));
    store.undo();
    expect(store.scene).toBe(edited);
  });
});
