/**
 * The single source of truth of the app: the current scene value plus its undo and redo history.
 * Scenes are immutable, so history is a list of values (no diffs, no commands to invert).
 *
 * One gate: every scene that becomes current (`commit`, `update`, `replace`) passes the schema
 * first (schema.ts `validateScene`). A refused edit leaves the store as it was and returns the
 * schema's message and the field's path, so the panel that made it can show the message at the
 * field; the scene on screen is therefore always one a link can hold (issue 13, item 4: a speed
 * key v = 1e300 used to become the scene while the link kept the previous one). Curves and
 * objects an edit left unchanged are not checked again (schema.ts `createSceneValidator`).
 *
 * A continuous gesture (dragging a point, a slider) passes the same `coalesce` key on every
 * change; consecutive changes with one key make a single undo step.
 *
 * History is bounded twice: at most HISTORY_LIMIT steps, and at most HISTORY_BYTE_LIMIT
 * characters of scene text in all, where a part shared by several entries (a curve or an object
 * left unchanged by an edit, the same value by identity) counts once. The oldest steps go first.
 */
import { toJsonText } from './sharing/json-text';
import type { Scene } from './scene';
import { createSceneValidator } from './schema';

export interface CommitOptions {
  /** Changes with the same key in a row merge into one undo step (a drag, a slider). */
  readonly coalesce?: string;
}

/** What a change did: the scene is now current, or the schema refused it and nothing changed. */
export type CommitResult =
  | { readonly ok: true; readonly scene: Scene }
  | {
      readonly ok: false;
      /** The store's scene, unchanged (the one before the refused edit). */
      readonly scene: Scene;
      /** The field, in the scene text's notation: "objects[0].speed.keys[1].v". */
      readonly path: string;
      /** The schema's sentence: "objects[0].speed.keys[1].v must be at most 1000000". */
      readonly message: string;
    };

export type Refusal = Extract<CommitResult, { ok: false }>;

export type SceneListener = (scene: Scene, previous: Scene) => void;
export type RefusalListener = (refusal: Refusal) => void;

export const HISTORY_LIMIT = 200;

/**
 * Characters of scene text (JSON) the undo and redo history may hold, shared parts counted once:
 * 32 Mi. A maximal scene (the caps of limits.ts) is under 1 MiB of text, so even 32 steps that
 * each rewrote all of it fit; an edit of one 1,000-point curve adds ~70 K. Held as JS values the
 * text costs a few times more memory, ~100 MB at worst (it was 2.45 GB with steps alone).
 */
export const HISTORY_BYTE_LIMIT = 32 * 1024 * 1024;

/** The shareable parts of a scene: a part equal by identity in two entries is held once. */
/**
 * The parts of a scene that history entries share by identity: every item of a list field
 * (curves, objects, cameras) and every object field (timeline, view, fit, script, keyframes,
 * capture, surface, … — whatever the scene model grows, so a new topic's size is never left out).
 */
function partsOf(scene: Scene): readonly object[] {
  const parts: object[] = [];
  for (const value of Object.values(scene) as unknown[]) {
    if (Array.isArray(value)) {
      for (const item of value as unknown[]) {
        if (typeof item === 'object' && item !== null) parts.push(item);
      }
    } else if (typeof value === 'object' && value !== null) parts.push(value);
  }
  return parts;
}

const textSize = (value: unknown): number => {
  try {
    return toJsonText(value).length;
  } catch {
    return 0; // never for a validated scene (finite numbers only)
  }
};

/** Per-entry overhead besides its parts: title, notes, and the field names around them. */
const ownSize = (scene: Scene): number => 64 + scene.title.length + scene.notes.length;

/**
 * Bytes held by a set of history entries, each shared part counted once: parts are reference
 * counted by identity, and a part's size is computed once, when it first enters the history.
 */
class SharedSize {
  #parts = new Map<object, { readonly size: number; count: number }>();
  #total = 0;

  get total(): number {
    return this.#total;
  }

  add(scene: Scene): void {
    this.#total += ownSize(scene);
    for (const part of partsOf(scene)) {
      const held = this.#parts.get(part);
      if (held !== undefined) held.count++;
      else {
        const size = textSize(part);
        this.#parts.set(part, { size, count: 1 });
        this.#total += size;
      }
    }
  }

  remove(scene: Scene): void {
    this.#total -= ownSize(scene);
    for (const part of partsOf(scene)) {
      const held = this.#parts.get(part);
      if (held === undefined) continue;
      held.count--;
      if (held.count === 0) {
        this.#parts.delete(part);
        this.#total -= held.size;
      }
    }
  }
}

export interface StoreOptions {
  readonly historyLimit?: number;
  readonly historyByteLimit?: number;
}

export class SceneStore {
  #scene: Scene;
  #undo: Scene[] = [];
  #redo: Scene[] = [];
  #lastCoalesce: string | undefined;
  #listeners = new Set<SceneListener>();
  #refusalListeners = new Set<RefusalListener>();
  #size = new SharedSize();
  #validate = createSceneValidator();
  readonly historyLimit: number;
  readonly historyByteLimit: number;

  /** `initial` is trusted (the app's own default or an already decoded scene). */
  constructor(initial: Scene, options: StoreOptions = {}) {
    this.#scene = initial;
    this.historyLimit = options.historyLimit ?? HISTORY_LIMIT;
    this.historyByteLimit = options.historyByteLimit ?? HISTORY_BYTE_LIMIT;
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

  /** Undo steps held now. */
  get undoSteps(): number {
    return this.#undo.length;
  }

  /** Characters of scene text the history holds, shared parts once (see HISTORY_BYTE_LIMIT). */
  get historyBytes(): number {
    return this.#size.total;
  }

  /**
   * Make `next` the current scene, recording the current one for undo, if the schema accepts
   * it; otherwise nothing changes and the result says why (see CommitResult).
   */
  commit(next: Scene, options: CommitOptions = {}): CommitResult {
    if (next === this.#scene) return { ok: true, scene: next };
    const refused = this.#check(next);
    if (refused !== null) return refused;
    const merge = options.coalesce !== undefined && options.coalesce === this.#lastCoalesce;
    if (!merge) this.#pushUndo(this.#scene);
    this.#clearRedo();
    this.#lastCoalesce = options.coalesce;
    this.#set(next);
    this.#trim();
    return { ok: true, scene: next };
  }

  update(change: (scene: Scene) => Scene, options?: CommitOptions): CommitResult {
    return this.commit(change(this.#scene), options);
  }

  /** End a coalesced gesture so the next change starts a new undo step. */
  endGesture(): void {
    this.#lastCoalesce = undefined;
  }

  /**
   * Replace the scene without an undo step (opening a link, a hash change in embed mode);
   * history is kept. The same gate as `commit`.
   */
  replace(next: Scene): CommitResult {
    if (next === this.#scene) return { ok: true, scene: next };
    const refused = this.#check(next);
    if (refused !== null) return refused;
    this.#lastCoalesce = undefined;
    this.#set(next);
    return { ok: true, scene: next };
  }

  undo(): boolean {
    const previous = this.#undo.pop();
    if (previous === undefined) return false;
    this.#size.remove(previous);
    this.#redo.push(this.#scene);
    this.#size.add(this.#scene);
    this.#lastCoalesce = undefined;
    this.#set(previous);
    return true;
  }

  redo(): boolean {
    const next = this.#redo.pop();
    if (next === undefined) return false;
    this.#size.remove(next);
    this.#pushUndo(this.#scene);
    this.#lastCoalesce = undefined;
    this.#set(next);
    this.#trim();
    return true;
  }

  subscribe(listener: SceneListener): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  /** Called with every refused change (for a general notice where no field shows it). */
  subscribeRefusals(listener: RefusalListener): () => void {
    this.#refusalListeners.add(listener);
    return () => this.#refusalListeners.delete(listener);
  }

  #check(next: Scene): Refusal | null {
    const result = this.#validate(next);
    if (result.ok) return null;
    const issue = result.issues[0];
    const refusal: Refusal = {
      ok: false,
      scene: this.#scene,
      path: issue.path,
      message: issue.message,
    };
    for (const listener of this.#refusalListeners) listener(refusal);
    return refusal;
  }

  #pushUndo(scene: Scene): void {
    this.#undo.push(scene);
    this.#size.add(scene);
  }

  #clearRedo(): void {
    for (const scene of this.#redo) this.#size.remove(scene);
    this.#redo = [];
  }

  /** Drop the oldest undo steps past either limit; the newest step is always kept. */
  #trim(): void {
    while (
      this.#undo.length > this.historyLimit ||
      (this.#undo.length > 1 && this.#size.total > this.historyByteLimit)
    ) {
      this.#size.remove(this.#undo.shift()!);
    }
  }

  #set(next: Scene): void {
    const previous = this.#scene;
    this.#scene = next;
    for (const listener of this.#listeners) listener(next, previous);
  }
}
