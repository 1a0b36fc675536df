/**
 * What every panel of the app is given. Panels read the scene from the store, change it only
 * through the store (so every edit is undoable and ends up in the link), and follow the shared
 * current frame (the vertical cursor of all plots and the 3D timeline).
 */
import type { FitTracker } from '../sim/fitting/fit-tracker';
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
  /** The 3D view's rotate gizmo for orientation keys; absent where there is no view (tests, embeds). */
  readonly orientationGizmo?: OrientationGizmoControl;
  /**
   * Where the scene's fit is computed (large fits in the heavy-work worker, with progress); absent
   * in tests and embeds without it, where panels fit on the calling thread.
   */
  readonly fits?: FitTracker;
}

/** One orientation key of one object, named by the object's id and the key's frame. */
export interface OrientationKeyRef {
  readonly objectId: string;
  readonly frame: number;
}

/**
 * What the Orientation panel tells the rotate gizmo and reads from it. The gizmo turns the key
 * the panel has selected (the panel says null when nothing is selected or it closes) and writes
 * the key through the store, so the panel only follows the store as it does for every edit.
 */
export interface OrientationGizmoControl {
  selectKey(key: OrientationKeyRef | null): void;
  /** The user's switch (R, Escape, the panel's checkbox). */
  readonly enabled: boolean;
  setEnabled(enabled: boolean): void;
  /** The rings' axes: the key's own body axes, or the world's. */
  readonly space: 'local' | 'world';
  setSpace(space: 'local' | 'world'): void;
  /** Called when `enabled` or `space` change; returns an unsubscribe. */
  onChange(listener: () => void): () => void;
}

/** A panel mounted into a container. `dispose` removes its listeners and DOM. */
export interface Panel {
  dispose(): void;
}
