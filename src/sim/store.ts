/**
 * The single source of truth of the app: the current scene value plus its undo and redo history.
 * Scenes are immutable, so history is a list of values (no diffs, no commands to invert).
 *
 * A continuous gesture (dragging a point, a slider) passes the same `coalesce` key on every
 * change; consecutive changes with one key make a single undo step.
 */
import type { Scene } from './scene';

export interface CommitOptions {
  /** Changes with the same key in a row merge into one undo step (a drag, a slider). */
  readonly coalesce?: string;
}

export type SceneListener = (scene: Scene, previous: Scene) => void;

export const HISTORY_LIMIT = 200;

export class SceneStore {
  #scene: Scene;
  #undo: Scene[] = [];
  #redo: Scene[] = [];
  #lastCoalesce: string | undefined;
  #listeners = new Set<SceneListener>();

  constructor(initial: Scene) {
    this.#scene = initial;
  }

  get scene(): Scene {
    return this.#scene;
  }

  get canUndo(): boolean {
    return this.#undo.length > 0;
  }

  get canRedo(): boolean {
    return this.#redo.length > 0;
  }

  /** Make `next` the current scene, recording the current one for undo. */
  commit(next: Scene, options: CommitOptions = {}): void {
    if (next === this.#scene) return;
    const merge = options.coalesce !== undefined && options.coalesce === this.#lastCoalesce;
    if (!merge) {
      this.#undo.push(this.#scene);
      if (this.#undo.length > HISTORY_LIMIT) this.#undo.shift();
    }
    this.#redo = [];
    this.#lastCoalesce = options.coalesce;
    this.#set(next);
  }

  update(change: (scene: Scene) => Scene, options?: CommitOptions): void {
    this.commit(change(this.#scene), options);
  }

  /** End a coalesced gesture so the next change starts a new undo step. */
  endGesture(): void {
    this.#lastCoalesce = undefined;
  }

  /** Replace the scene without an undo step (e.g. opening a link); history is kept. */
  replace(next: Scene): void {
    this.#lastCoalesce = undefined;
    this.#set(next);
  }

  undo(): boolean {
    const previous = this.#undo.pop();
    if (previous === undefined) return false;
    this.#redo.push(this.#scene);
    this.#lastCoalesce = undefined;
    this.#set(previous);
    return true;
  }

  redo(): boolean {
    const next = this.#redo.pop();
    if (next === undefined) return false;
    this.#undo.push(this.#scene);
    this.#lastCoalesce = undefined;
    this.#set(next);
    return true;
  }

  subscribe(listener: SceneListener): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  #set(next: Scene): void {
    const previous = this.#scene;
    this.#scene = next;
    for (const listener of this.#listeners) listener(next, previous);
  }
}
