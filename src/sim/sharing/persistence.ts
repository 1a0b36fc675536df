/**
 * The last good scene, kept in a Storage (localStorage in the app, a Map-backed object in tests)
 * as the user works, so a broken link or a reload never loses what they made. What is stored is
 * the scene's exact JSON text; what is loaded goes through the same migration and validation as
 * a link (migrate.ts `readScene`), so a corrupted or hand-edited store cannot break the page: it
 * falls back to the default scene with a message.
 */
import { defaultScene } from '../default-scene';
import { shapeRefusal } from './codec';
import { checkJsonShape, toJsonText } from './json-text';
import { SCENE_LIMITS } from '../limits';
import { readScene } from '../migrate';
import type { Scene } from '../scene';
import type { SceneError } from '../scene-error';
import { validateScene } from '../schema';

/** The part of the Web Storage interface used here. */
export type SceneStorage = Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>;

export const LAST_GOOD_SCENE_KEY = 'motion-lab:last-good-scene';

/** Longest stored text read back (characters); as large as a link's scene may be. */
export const MAX_STORED_CHARACTERS = 1024 * 1024;

export type LoadResult =
  | { readonly ok: true; readonly scene: Scene }
  | {
      readonly ok: false;
      /** The scene to open instead: the default one. */
      readonly scene: Scene;
      /** Why nothing usable was stored; null when nothing was stored at all (a first visit). */
      readonly error: SceneError | null;
      /** A sentence for the user, or null when there is nothing to say (a first visit). */
      readonly message: string | null;
    };

/**
 * Save `scene` as the last good one. Returns false (never throws) when the scene breaks the
 * schema (a bug upstream: it is not good, and the one saved before is kept) or when the storage
 * refuses: full, disabled, or blocked in a sandboxed iframe — the link still holds the scene.
 */
export function saveLastGoodScene(
  storage: SceneStorage,
  scene: Scene,
  key = LAST_GOOD_SCENE_KEY,
): boolean {
  if (!validateScene(scene).ok) return false;
  try {
    storage.setItem(key, toJsonText(scene));
    return true;
  } catch {
    return false;
  }
}

function fallback(error: SceneError | null, message: string | null): LoadResult {
  return { ok: false, scene: defaultScene(), error, message };
}

/** The last good scene, validated; otherwise the default scene and why. Never throws. */
export function loadLastGoodScene(storage: SceneStorage, key = LAST_GOOD_SCENE_KEY): LoadResult {
  let text: string | null;
  try {
    text = storage.getItem(key);
  } catch {
    return fallback(
      null,
      'The saved scene could not be read (storage is blocked); opened the default scene.',
    );
  }
  if (text === null) return fallback(null, null);
  if (text.length > MAX_STORED_CHARACTERS) {
    const error: SceneError = {
      code: 'too-large',
      message: 'The saved scene is too large to open.',
    };
    return fallback(error, `${error.message} Opened the default scene.`);
  }
  const shape = checkJsonShape(text, SCENE_LIMITS.nestingDepth, SCENE_LIMITS.listItems);
  if (shape !== null) {
    const error = shapeRefusal(shape).error;
    return fallback(
      error,
      `The saved scene could not be opened: ${error.message} Opened the default scene.`,
    );
  }
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    const error: SceneError = {
      code: 'not-json',
      message: 'The saved scene is damaged (not JSON).',
    };
    return fallback(error, `${error.message} Opened the default scene.`);
  }
  const result = readScene(value);
  if (result.ok) return result;
  return fallback(
    result.error,
    `The saved scene could not be opened: ${result.error.message} Opened the default scene.`,
  );
}

/** Forget the saved scene (e.g. a "reset" button). Never throws. */
export function clearLastGoodScene(storage: SceneStorage, key = LAST_GOOD_SCENE_KEY): void {
  try {
    storage.removeItem(key);
  } catch {
    // Nothing to do: a blocked storage holds nothing of ours.
  }
}
