// Keyboard shortcuts: the mapping, and that none fires while the user types in a field.
import { afterEach, describe, expect, it } from 'vitest';
import { attachKeyboard, shortcutFor, type ShortcutActions } from '../../../src/app/keyboard';

const key = (k: string, modifiers: Partial<KeyboardEvent> = {}) => ({
  key: k,
  ctrlKey: false,
  metaKey: false,
  shiftKey: false,
  altKey: false,
  ...modifiers,
});

afterEach(() => document.body.replaceChildren());

describe('shortcutFor', () => {
  it('maps the documented keys', () => {
    expect(shortcutFor(key(' '))).toBe('togglePlay');
    expect(shortcutFor(key('ArrowLeft'))).toBe('step');
    expect(shortcutFor(key('Home'))).toBe('first');
    expect(shortcutFor(key('End'))).toBe('last');
    expect(shortcutFor(key('z', { ctrlKey: true }))).toBe('undo');
    expect(shortcutFor(key('Z', { ctrlKey: true, shiftKey: true }))).toBe('redo');
    expect(shortcutFor(key('y', { ctrlKey: true }))).toBe('redo');
    expect(shortcutFor(key('z', { metaKey: true }))).toBe('undo');
    expect(shortcutFor(key('Delete'))).toBe('deletePoint');
    expect(shortcutFor(key('Backspace'))).toBe('deletePoint');
    expect(shortcutFor(key('I'))).toBe('insertPoint');
    expect(shortcutFor(key('d'))).toBe('toggleDrawMode');
    expect(shortcutFor(key('n'))).toBe('newCurve');
    expect(shortcutFor(key('Escape'))).toBe('escape');
    expect(shortcutFor(key('r'))).toBe('toggleRotateGizmo');
    expect(shortcutFor(key('R'))).toBe('toggleRotateGizmo');
    expect(shortcutFor(key('r', { ctrlKey: true }))).toBeNull();
    expect(shortcutFor(key('q'))).toBeNull();
    expect(shortcutFor(key('c', { ctrlKey: true }))).toBeNull();
  });
});

describe('attachKeyboard', () => {
  const record = () => {
    const calls: string[] = [];
    const actions = new Proxy({} as ShortcutActions, {
      get: (_, name: string) => (arg?: number) =>
        calls.push(arg === undefined ? name : `${name}(${arg})`),
    });
    return { calls, actions };
  };

  it('runs the action for a key on the page and none while typing in a field', () => {
    const { calls, actions } = record();
    const detach = attachKeyboard(window, actions);
    const input = document.createElement('input');
    const textarea = document.createElement('textarea');
    const checkbox = document.createElement('input');
    checkbox.type = 'checkbox';
    document.body.append(input, textarea, checkbox);
    const press = (target: EventTarget, k: string, init: KeyboardEventInit = {}) =>
      target.dispatchEvent(
        new KeyboardEvent('keydown', { key: k, bubbles: true, cancelable: true, ...init }),
      );
    press(document.body, ' ');
    press(document.body, 'ArrowRight');
    press(document.body, 'z', { ctrlKey: true });
    press(input, ' ');
    press(input, 'Delete');
    press(textarea, 'z', { ctrlKey: true });
    press(checkbox, 'ArrowLeft');
    detach();
    press(document.body, ' ');
    expect(calls).toEqual(['togglePlay', 'step(1)', 'undo', 'step(-1)']);
  });

  it('leaves Space on a focused button to the button', () => {
    const { calls, actions } = record();
    const detach = attachKeyboard(window, actions);
    const button = document.createElement('button');
    document.body.append(button);
    button.dispatchEvent(
      new KeyboardEvent('keydown', { key: ' ', bubbles: true, cancelable: true }),
    );
    detach();
    expect(calls).toEqual([]);
  });
});
