/**
 * What every panel of the app is given. Panels read the scene from the store, change it only
 * through the store (so every edit is undoable and ends up in the link), and follow the shared
 * current frame (the vertical cursor of all plots and the 3D timeline).
 */
import type { SceneStore } from '../sim/store';

export interface AppContext {
  readonly store: SceneStore;
  /** The current frame (may be fractional during playback). */
  getFrame(): number;
  setFrame(frame: number): void;
  /** Called on every frame change (playback, scrubbing, stepping); returns an unsubscribe. */
  onFrame(listener: (frame: number) => void): () => void;
  /** The selected curve and object ids, UI state that is not part of the scene. */
  getSelection(): { curveId: string | null; objectId: string | null; pointIndex: number | null };
  onSelection(listener: () => void): () => void;
  /** Show a message to the user (errors from bad input, confirmations). */
  notify(message: string, kind?: 'info' | 'error'): void;
}

/** A panel mounted into a container. `dispose` removes its listeners and DOM. */
export interface Panel {
  dispose(): void;
}
