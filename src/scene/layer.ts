/**
 * A part of the 3D view that is a function of the scene and the current frame (the motion trail,
 * orientation ghosts, a fitted curve...). The viewport owns the three.js scene and calls
 * `update` whenever the scene value or the frame changes.
 */
import type { Object3D } from 'three';
import type { Scene } from '../sim/scene';

export interface LayerContext {
  /** The selected object id, if any (UI state, not part of the scene). */
  readonly selectedObjectId: string | null;
  readonly selectedCurveId: string | null;
}

export interface SceneLayer {
  readonly object: Object3D;
  update(scene: Scene, frame: number, context: LayerContext): void;
  dispose(): void;
}
