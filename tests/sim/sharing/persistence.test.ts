import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultScene, sampleScenes } from '../../../src/sim/default-scene';
import {
  clearLastGoodScene,
  LAST_GOOD_SCENE_KEY,
  loadLastGoodScene,
  saveLastGoodScene,
  type SceneStorage,
} from '../../../src/sim/sharing/persistence';
import { sceneArbitrary } from '../scene-arbitrary';

/** A Storage backed by a Map, as localStorage behaves. */
function memoryStorage(initial: Record<string, string> = {}): SceneStorage & {
  readonly items: Map<string, string>;
} {
  const items = new Map(Object.entries(initial));
  return {
    items,
    getItem: (key) => items.get(key) ?? null,
    setItem: (key, value) => void items.set(key, String(value)),
    removeItem: (key) => void items.delete(key),
  };
}

const throwing: SceneStorage = {
  getItem: () => {
    throw new DOMException('blocked', 'SecurityError');
  },
  setItem: () => {
    throw new DOMException('full', 'QuotaExceededError');
  },
  removeItem: () => {
    throw new DOMException('blocked', 'SecurityError');
  },
};

describe('last good scene', () => {
  it('saves and loads a scene exactly', () => {
    const storage = memoryStorage();
    const scene = sampleScenes[3]!.scene;
    expect(saveLastGoodScene(storage, scene)).toBe(true);
    expect(loadLastGoodScene(storage)).toEqual({ ok: true, scene });
  });

  it('round-trips random valid scenes', () => {
    fc.assert(
      fc.property(sceneArbitrary, (scene) => {
        const storage = memoryStorage();
        saveLastGoodScene(storage, scene);
        expect(loadLastGoodScene(storage)).toEqual({ ok: true, scene });
      }),
      { numRuns: 100, seed: 5 },
    );
  });

  it('does not save an invalid scene, keeping the good one saved before', () => {
    const storage = memoryStorage();
    saveLastGoodScene(storage, defaultScene());
    const broken = { ...defaultScene(), timeline: { ...defaultScene().timeline, fps: 0 } };
    expect(saveLastGoodScene(storage, broken)).toBe(false);
    expect(loadLastGoodScene(storage)).toEqual({ ok: true, scene: defaultScene() });
  });

  it('a first visit (nothing stored) gives the default scene and no message', () => {
    expect(loadLastGoodScene(memoryStorage())).toEqual({
      ok: false,
      scene: defaultScene(),
      error: null,
      message: null,
    });
  });

  it('a corrupted store falls back to the default scene with a message', () => {
    const result = loadLastGoodScene(memoryStorage({ [LAST_GOOD_SCENE_KEY]: '{"version":1,' }));
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.scene).toEqual(defaultScene());
    expect(result.error?.code).toBe('not-json');
    expect(result.message).toBe('The saved scene is damaged (not JSON). Opened the default scene.');
  });

  it('an invalid stored scene falls back with the schema message', () => {
    const bad = JSON.stringify({ ...defaultScene(), timeline: { frames: -1 } });
    const result = loadLastGoodScene(memoryStorage({ [LAST_GOOD_SCENE_KEY]: bad }));
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.error?.code).toBe('invalid');
    expect(result.message).toMatch(/timeline\.frames must be at least 1/);
  });

  it('a scene stored by a newer Motion Lab is not opened, and says so', () => {
    const newer = JSON.stringify({ ...defaultScene(), version: 99 });
    const result = loadLastGoodScene(memoryStorage({ [LAST_GOOD_SCENE_KEY]: newer }));
    expect(!result.ok && result.error?.code).toBe('newer-version');
  });

  it('an oversized store is not parsed', () => {
    const storage = memoryStorage({ [LAST_GOOD_SCENE_KEY]: ' '.repeat(2 * 1024 * 1024) });
    const result = loadLastGoodScene(storage);
    expect(!result.ok && result.error?.code).toBe('too-large');
  });

  it('a deeply nested store is refused by the pre-scan, not parsed', () => {
    const storage = memoryStorage({ [LAST_GOOD_SCENE_KEY]: '['.repeat(500_000) });
    const result = loadLastGoodScene(storage);
    expect(result.ok).toBe(false);
    expect(!result.ok && result.error?.code).toBe('invalid');
    expect(!result.ok && result.message).toMatch(
      /more than 16 levels deep.*Opened the default scene/,
    );
  });

  it('a blocked or full storage never throws', () => {
    expect(saveLastGoodScene(throwing, defaultScene())).toBe(false);
    const result = loadLastGoodScene(throwing);
    expect(result.ok).toBe(false);
    expect(result.scene).toEqual(defaultScene());
    expect(() => clearLastGoodScene(throwing)).not.toThrow();
  });

  it('clear removes the saved scene', () => {
    const storage = memoryStorage();
    saveLastGoodScene(storage, defaultScene());
    clearLastGoodScene(storage);
    expect(storage.items.size).toBe(0);
  });
});
