/**
 * What a press in the 3D view does while a Capture or Surface panel asks for it: pick A or B on
 * the surface mesh, or record a path with the mouse or finger on the work plane. UI state, not
 * part of the scene (a link does not open in the middle of a recording). The panels set it; the
 * app's pointer handling (app/capture-surface.ts) reads it and clears it when the gesture ends.
 */
export type PointerToolMode = 'none' | 'pick-a' | 'pick-b' | 'record';

export interface PointerTool {
  readonly mode: PointerToolMode;
  set(mode: PointerToolMode): void;
  /** Called on every change; returns an unsubscribe. */
  onChange(listener: (mode: PointerToolMode) => void): () => void;
}

export function createPointerTool(): PointerTool {
  let mode: PointerToolMode = 'none';
  const listeners = new Set<(mode: PointerToolMode) => void>();
  return {
    get mode() {
      return mode;
    },
    set(next) {
      if (next === mode) return;
      mode = next;
      for (const listener of [...listeners]) listener(mode);
    },
    onChange(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}

/** The app's one pointer tool, shared by the Capture and Surface panels and the 3D view. */
export const pointerTool = createPointerTool();
