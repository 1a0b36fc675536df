// Numeric entry of a point's coordinates: what the user types is read as a number or refused
// with a message that says why; the panel shows it next to the field and changes nothing.
import { afterEach, describe, expect, it } from 'vitest';
import { defaultScene } from '../../../src/sim/default-scene';
import { SceneStore } from '../../../src/sim/store';
import { EditorState } from '../../../src/ui/editor-state';
import { mountPointInspector, parseCoordinate } from '../../../src/ui/point-inspector';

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
