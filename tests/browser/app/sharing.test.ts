// The link follows the scene; a scene the schema refuses is reported and never written.
import { afterEach, describe, expect, it } from 'vitest';
import { startSharing, type Sharing } from '../../../src/app/sharing';
import { decodeScene } from '../../../src/sim/codec';
import { defaultScene } from '../../../src/sim/default-scene';
import { parseHash } from '../../../src/sim/link';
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

  it('reports a scene the schema refuses and keeps the previous link', async () => {
    const { store, notices, sharing } = await start();
    const before = location.hash;
    store.update((s) => ({ ...s, timeline: { ...s.timeline, fps: Number.NaN } }));
    await sharing.link();
    expect(location.hash).toBe(before);
    expect(notices.errors.some((m) => /cannot be shared/.test(m) && /fps/.test(m))).toBe(true);
  });
});
