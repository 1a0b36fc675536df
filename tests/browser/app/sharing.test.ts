// The link follows the scene; a scene the schema refuses never becomes the scene, so the link
// never disagrees with the screen.
import { afterEach, describe, expect, it } from 'vitest';
import { startSharing, type Sharing } from '../../../src/app/sharing';
import { decodeScene } from '../../../src/sim/sharing/codec';
import { defaultScene } from '../../../src/sim/default-scene';
import { parseHash } from '../../../src/sim/sharing/link';
import { SceneStore } from '../../../src/sim/store';
import { createNotices } from '../../../src/ui/notices';

let sharing: Sharing | undefined;
afterEach(() => {
  sharing?.dispose();
  sharing = undefined;
  history.replaceState(null, '', location.pathname + location.search);
  document.body.replaceChildren();
});

async function start() {
  history.replaceState(null, '', location.pathname + location.search);
  const store = new SceneStore(defaultScene());
  const notices = createNotices(document.body);
  sharing = await startSharing({ store, storage: null, notices, onLoad: () => undefined });
  await sharing.settled();
  return { store, notices, sharing };
}

const sceneInHash = async () => {
  const encoded = parseHash(location.hash).scene;
  if (encoded === null) return null;
  const decoded = await decodeScene(encoded);
  return decoded.ok ? decoded.scene : null;
};

describe('sharing', () => {
  it('writes every edit into the hash', async () => {
    const { store, sharing } = await start();
    store.update((s) => ({ ...s, title: 'Edited' }));
    await sharing.link();
    expect((await sceneInHash())?.title).toBe('Edited');
  });

  it('refuses a scene the schema refuses and keeps the link on the scene shown', async () => {
    const { store, sharing } = await start();
    const before = location.hash;
    const shown = store.scene;
    const result = store.update((s) => ({ ...s, timeline: { ...s.timeline, fps: Number.NaN } }));
    expect(result).toMatchObject({ ok: false, path: 'timeline.fps' });
    expect(store.scene).toBe(shown);
    await sharing.link();
    expect(location.hash).toBe(before);
    expect((await sceneInHash())?.timeline.fps).toBe(shown.timeline.fps);
  });
});
