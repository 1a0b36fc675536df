/**
 * The scene in the link. The URL's hash holds the encoded scene (sim/sharing/codec.ts: JSON,
 * deflate-raw, base64url; sim/sharing/link.ts: `#s=…&embed=1`), rewritten ~300 ms after the last
 * edit with `history.replaceState` (no history entry per drag). Opening a link restores the exact
 * scene; a link that does not decode shows a banner saying what was wrong and opens the last good
 * scene (sim/sharing/persistence.ts, kept in localStorage as the user works) or the default one. A
 * link pasted into the address bar (hashchange) opens as an undoable step, except in embed mode,
 * where the host page drives the hash and a change replaces the scene without a history entry.
 */
import { decodeScene, encodeScene, InvalidSceneError } from '../sim/sharing/codec';
import { defaultScene } from '../sim/default-scene';
import { buildEmbedCode, buildHash, parseHash } from '../sim/sharing/link';
import { loadLastGoodScene, saveLastGoodScene } from '../sim/sharing/persistence';
import type { Scene } from '../sim/scene';
import type { SceneStore } from '../sim/store';
import { button, element } from '../ui/dom';
import type { Notices } from '../ui/notices';

export const HASH_DEBOUNCE_MILLISECONDS = 300;

export interface SharingOptions {
  readonly store: SceneStore;
  readonly storage: Storage | null;
  readonly notices: Notices;
  /** Called when a scene is opened from a link or storage (not for the user's own edits). */
  onLoad(scene: Scene, frame: number | null): void;
  /** Where the copy-by-hand field appears when the clipboard is not available. */
  readonly fallbackContainer?: HTMLElement;
}

export interface Sharing {
  /** True when the page was opened with `embed=1`: only the canvas and the timeline. */
  readonly embed: boolean;
  /** The full link to the current scene (waits for a pending hash update). */
  link(): Promise<string>;
  copyLink(): Promise<void>;
  copyEmbedCode(): Promise<void>;
  /** Resolves once the hash and the saved scene match the current scene. */
  settled(): Promise<void>;
  dispose(): void;
}

export async function startSharing(options: SharingOptions): Promise<Sharing> {
  const { store, storage, notices } = options;
  const initial = parseHash(location.hash);
  const embed = initial.embed;

  const fallbackScene = (): { scene: Scene; from: string } => {
    if (storage !== null) {
      const saved = loadLastGoodScene(storage);
      if (saved.ok) return { scene: saved.scene, from: 'your last scene' };
    }
    return { scene: defaultScene(), from: 'the default scene' };
  };

  if (initial.scene !== null) {
    const decoded = await decodeScene(initial.scene);
    if (decoded.ok) {
      store.replace(decoded.scene);
    } else {
      const fallback = fallbackScene();
      store.replace(fallback.scene);
      notices.error(
        `This link could not be opened: ${decoded.error.message} Showing ${fallback.from} instead.`,
      );
    }
  } else if (storage !== null) {
    const saved = loadLastGoodScene(storage);
    if (saved.ok) store.replace(saved.scene);
    else if (saved.message !== null) notices.error(saved.message);
  }
  options.onLoad(store.scene, initial.frame);

  /** The hash we wrote last: a hashchange to it is our own echo, not a pasted link. */
  let writtenHash = location.hash;
  let timer: ReturnType<typeof setTimeout> | undefined;
  let writing: Promise<void> = Promise.resolve();
  let dirty = true;

  const write = async (): Promise<void> => {
    const scene = store.scene;
    let encoded: string;
    try {
      encoded = await encodeScene(scene);
    } catch (error) {
      // An edit the schema refuses must never happen; if one slips through, say so and keep the
      // last good link and saved copy rather than fail silently.
      if (!(error instanceof InvalidSceneError)) throw error;
      notices.error(`${error.message} The link keeps the previous scene; undo the last change.`);
      return;
    }
    if (scene !== store.scene) return; // a newer edit arrived while encoding; it writes itself
    const hash = buildHash({ scene: encoded, embed });
    if (hash !== location.hash) {
      history.replaceState(history.state, '', hash);
    }
    writtenHash = location.hash;
    // A full or blocked storage only loses the safety copy; the link still holds the scene.
    if (storage !== null) saveLastGoodScene(storage, scene);
  };

  const flush = (): Promise<void> => {
    clearTimeout(timer);
    timer = undefined;
    if (dirty) {
      dirty = false;
      writing = writing.then(write, write);
    }
    return writing;
  };
  const schedule = (): void => {
    dirty = true;
    clearTimeout(timer);
    timer = setTimeout(() => void flush(), HASH_DEBOUNCE_MILLISECONDS);
  };
  const unsubscribe = store.subscribe(schedule);
  // The opened scene gets its link right away (a broken link is replaced by the scene shown).
  void flush();

  const onHashChange = async (): Promise<void> => {
    if (location.hash === writtenHash) return;
    const parsed = parseHash(location.hash);
    if (parsed.scene === null) return;
    const decoded = await decodeScene(parsed.scene);
    if (!decoded.ok) {
      notices.error(
        `This link could not be opened: ${decoded.error.message} Your scene is unchanged.`,
      );
      writtenHash = '';
      schedule();
      return;
    }
    writtenHash = location.hash;
    // In an embed the page's host drives the hash (a lesson stepping through scenes): each
    // change replaces the scene and leaves no undo step. Elsewhere a pasted link is undoable.
    if (embed) store.replace(decoded.scene);
    else store.commit(decoded.scene);
    options.onLoad(decoded.scene, parsed.frame);
  };
  const hashListener = (): void => void onHashChange();
  window.addEventListener('hashchange', hashListener);

  let fallbackField: HTMLElement | null = null;
  const showCopyField = (text: string, label: string): void => {
    fallbackField?.remove();
    const input = element('input', {
      className: 'input',
      attributes: { type: 'text', readonly: '', 'aria-label': label, 'data-test': 'copy-field' },
    });
    input.value = text;
    const field = element('div', {
      className: 'share-field',
      attributes: { role: 'dialog', 'aria-label': label },
      children: [
        element('p', { className: 'hint', text: `${label}: press Ctrl+C (⌘C) to copy.` }),
        input,
        button('Close', 'Close', () => field.remove()),
      ],
    });
    (options.fallbackContainer ?? document.body).append(field);
    fallbackField = field;
    input.focus();
    input.select();
  };

  const copy = async (text: string, label: string, done: string): Promise<void> => {
    try {
      if (!navigator.clipboard) throw new Error('no clipboard');
      await navigator.clipboard.writeText(text);
      notices.info(done);
    } catch {
      // No clipboard permission (an iframe, plain http): let the user copy it by hand.
      showCopyField(text, label);
    }
  };

  const link = async (): Promise<string> => {
    await flush();
    return location.href;
  };

  return {
    embed,
    link,
    async copyLink() {
      await copy(await link(), 'Link to this scene', 'Link copied.');
    },
    async copyEmbedCode() {
      const url = await link();
      await copy(
        buildEmbedCode(url, { title: store.scene.title }),
        'Embed code',
        'Embed code copied.',
      );
    },
    settled: () => flush(),
    dispose() {
      unsubscribe();
      clearTimeout(timer);
      window.removeEventListener('hashchange', hashListener);
      fallbackField?.remove();
    },
  };
}
