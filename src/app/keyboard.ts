/**
 * Keyboard shortcuts of the whole app. None fires while the user types in a text field; Space on
 * a focused button stays that button's own (the accessible default).
 *
 * Space play/pause · ←/→ step a frame · Home/End first/last frame · Ctrl+Z undo ·
 * Ctrl+Shift+Z or Ctrl+Y redo · Delete/Backspace delete the selected point · I insert a point
 * after it · D draw mode · N new curve · R the rotate gizmo of the selected orientation key on /
 * off · Escape leave the rotate gizmo (a drag in progress snaps back), then draw mode, then clear
 * the selection.
 */
import { isTyping } from '../ui/dom';

export interface ShortcutActions {
  togglePlay(): void;
  step(delta: number): void;
  first(): void;
  last(): void;
  undo(): void;
  redo(): void;
  deletePoint(): void;
  insertPoint(): void;
  toggleDrawMode(): void;
  newCurve(): void;
  toggleRotateGizmo(): void;
  escape(): void;
}

export const SHORTCUTS: readonly { readonly keys: string; readonly action: string }[] = [
  { keys: 'Space', action: 'Play / pause' },
  { keys: '← / →', action: 'Previous / next frame' },
  { keys: 'Home / End', action: 'First / last frame' },
  { keys: 'Ctrl+Z', action: 'Undo' },
  { keys: 'Ctrl+Shift+Z, Ctrl+Y', action: 'Redo' },
  { keys: 'D', action: 'Draw mode on / off' },
  { keys: 'N', action: 'New curve (then click to place its points)' },
  { keys: 'I', action: 'Insert a point after the selected one' },
  { keys: 'Delete, Backspace', action: 'Delete the selected point' },
  { keys: 'R', action: 'Rotate gizmo on / off for the selected orientation key' },
  { keys: 'Esc', action: 'Leave the rotate gizmo, then draw mode, then clear the selection' },
  { keys: 'Shift + drag', action: 'Move a point towards or away from the camera' },
];

/** The action a key press maps to, or null (pure, for tests). */
export function shortcutFor(
  event: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'shiftKey' | 'altKey'>,
): keyof ShortcutActions | null {
  const command = event.ctrlKey || event.metaKey;
  const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
  if (command) {
    if (key === 'z') return event.shiftKey ? 'redo' : 'undo';
    if (key === 'y') return 'redo';
    return null;
  }
  if (event.altKey) return null;
  switch (key) {
    case ' ':
      return 'togglePlay';
    case 'ArrowLeft':
    case 'ArrowRight':
      return 'step';
    case 'Home':
      return 'first';
    case 'End':
      return 'last';
    case 'Delete':
    case 'Backspace':
      return 'deletePoint';
    case 'i':
      return 'insertPoint';
    case 'd':
      return 'toggleDrawMode';
    case 'n':
      return 'newCurve';
    case 'r':
      return 'toggleRotateGizmo';
    case 'Escape':
      return 'escape';
    default:
      return null;
  }
}

export function attachKeyboard(target: Window, actions: ShortcutActions): () => void {
  const onKeyDown = (event: KeyboardEvent): void => {
    if (event.defaultPrevented || isTyping(event.target)) return;
    const shortcut = shortcutFor(event);
    if (shortcut === null) return;
    const onButton = event.target instanceof HTMLButtonElement;
    if (onButton && (shortcut === 'togglePlay' || event.key === 'Enter')) return;
    // Arrow keys inside a tab list move between tabs; leave them to it.
    if (
      shortcut === 'step' &&
      event.target instanceof HTMLElement &&
      event.target.closest('[role="tablist"]')
    ) {
      return;
    }
    event.preventDefault();
    if (shortcut === 'step') actions.step(event.key === 'ArrowLeft' ? -1 : 1);
    else actions[shortcut]();
  };
  target.addEventListener('keydown', onKeyDown);
  return () => target.removeEventListener('keydown', onKeyDown);
}
