import { describe, expect, it } from 'vitest';
import { VERSION_1_TEMPLATE, type CompactTemplate } from '../../src/sim/sharing/compact';
import { defaultScene } from '../../src/sim/default-scene';
import {
  migrateScene,
  readScene,
  VERSION_FORMATS,
  type SceneObject,
  type VersionFormat,
} from '../../src/sim/migrate';
import { SCENE_VERSION } from '../../src/sim/scene';

describe('migrateScene', () => {
  it('passes a current scene through unchanged', () => {
    const scene = defaultScene();
    const result = migrateScene(scene);
    expect(result).toEqual({ ok: true, value: scene, fromVersion: SCENE_VERSION });
  });

  it('knows exactly the versions 1 … SCENE_VERSION', () => {
    expect(Object.keys(VERSION_FORMATS).map(Number)).toEqual(
      Array.from({ length: SCENE_VERSION }, (_, i) => i + 1),
    );
  });

  it('refuses a newer version with a typed error naming it', () => {
    const result = migrateScene({ ...defaultScene(), version: SCENE_VERSION + 1 });
    expect(result).toEqual({
      ok: false,
      error: {
        code: 'newer-version',
        version: SCENE_VERSION + 1,
        message:
          `This scene was made by a newer Motion Lab (version ${SCENE_VERSION + 1}); this one ` +
          `reads versions up to ${SCENE_VERSION}. Open the link with the newest Motion Lab.`,
      },
    });
  });

  it('refuses a missing, fractional, zero, negative or textual version as unknown-version', () => {
    for (const version of [undefined, 1.5, 0, -1, '1', null]) {
      const result = migrateScene({ ...defaultScene(), version });
      expect(result.ok ? 'ok' : result.error.code, String(version)).toBe('unknown-version');
    }
  });

  it('refuses what is not an object', () => {
    for (const value of [null, 3, 'scene', [1]]) {
      const result = migrateScene(value);
      expect(result.ok ? 'ok' : result.error.code).toBe('invalid');
    }
  });

  it('runs a chain of upgrades, one function per version (a pretend version 3)', () => {
    // Version 2 renamed "title" to "name"; version 3 added "author" with a default.
    const template2: CompactTemplate = { defaults: { notes: '' } };
    const formats: Record<number, VersionFormat> = {
      1: {
        template: VERSION_1_TEMPLATE,
        upgrade: ({ title, ...rest }: SceneObject) => ({ ...rest, name: title }),
      },
      2: { template: template2, upgrade: (scene) => ({ ...scene, author: 'unknown' }) },
      3: { template: { defaults: { author: 'unknown' } } },
    };
    const { notes: _notes, ...compactV1 } = { ...defaultScene(), notes: '' };
    const fromV1 = migrateScene(compactV1, formats, 3);
    expect(fromV1.ok).toBe(true);
    if (!fromV1.ok) return;
    expect(fromV1.fromVersion).toBe(1);
    expect(fromV1.value['version']).toBe(3);
    expect(fromV1.value['name']).toBe(defaultScene().title);
    expect(fromV1.value['author']).toBe('unknown');
    expect(fromV1.value['notes']).toBe('');
    expect('title' in fromV1.value).toBe(false);

    const fromV2 = migrateScene({ version: 2, name: 'x' }, formats, 3);
    expect(fromV2.ok && fromV2.value).toEqual({
      version: 3,
      name: 'x',
      notes: '',
      author: 'unknown',
    });
  });

  it('reports a gap in the chain instead of guessing', () => {
    const formats: Record<number, VersionFormat> = {
      1: { template: VERSION_1_TEMPLATE },
      2: { template: { defaults: {} } },
    };
    const result = migrateScene(defaultScene(), formats, 2);
    expect(result.ok ? 'ok' : result.error.code).toBe('unknown-version');
  });
});

describe('readScene', () => {
  it('expands a compact version 1 value and validates it', () => {
    const scene = defaultScene();
    const { timeline: _timeline, view: _view, notes: _notes, fit: _fit, ...compact } = scene;
    expect(readScene({ ...compact, notes: scene.notes })).toEqual({ ok: true, scene });
  });

  it('refuses a list over its cap before expanding it (27,000 compact curves are never copied)', () => {
    const scene = defaultScene();
    let reads = 0;
    const curves = new Array(27_000);
    for (let i = 0; i < curves.length; i++) {
      Object.defineProperty(curves, i, {
        get() {
          reads++;
          return scene.curves[0];
        },
      });
    }
    expect(readScene({ ...scene, curves })).toEqual({
      ok: false,
      error: {
        code: 'invalid',
        path: 'curves',
        message: 'The scene is not valid: curves must have at most 32 curves.',
      },
    });
    expect(reads).toBe(0);
  });

  it('names the field of a schema error', () => {
    const scene = defaultScene();
    const result = readScene({ ...scene, timeline: { ...scene.timeline, fps: 'fast' } });
    expect(result).toEqual({
      ok: false,
      error: {
        code: 'invalid',
        path: 'timeline.fps',
        message: 'The scene is not valid: timeline.fps must be a number.',
      },
    });
  });
});
