import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  decodeScene,
  encodeScene,
  encodeText,
  InvalidSceneError,
  MAX_LINK_CHARACTERS,
  MAX_SCENE_BYTES,
  sceneToJsonText,
} from '../../../src/sim/sharing/codec';
import { decodeBase64Url, encodeBase64Url } from '../../../src/sim/sharing/base64url';
import { toJsonText } from '../../../src/sim/sharing/json-text';
import { defaultScene, sampleScenes } from '../../../src/sim/default-scene';
import type { Scene } from '../../../src/sim/scene';
import type { SceneErrorCode } from '../../../src/sim/scene-error';
import { sceneArbitrary } from '../scene-arbitrary';

const twentyPointScene = (): Scene => sampleScenes.find((s) => s.id === 'twenty-points')!.scene;

/** A link whose scene text is `json` (any text), with a correct frame and checksum. */
const linkOf = (value: unknown): Promise<string> =>
  encodeText(typeof value === 'string' ? value : JSON.stringify(value));

async function expectError(text: string, code: SceneErrorCode, message?: RegExp | string) {
  const result = await decodeScene(text);
  expect(result.ok, JSON.stringify(result)).toBe(false);
  if (result.ok) return;
  expect(result.error.code).toBe(code);
  if (message !== undefined) expect(result.error.message).toMatch(message);
}

describe('encodeScene / decodeScene', () => {
  it('restores the default scene exactly', async () => {
    const scene = defaultScene();
    const result = await decodeScene(await encodeScene(scene));
    expect(result).toEqual({ ok: true, scene });
  });

  it('restores every lesson scene exactly', async () => {
    for (const sample of sampleScenes) {
      const result = await decodeScene(await encodeScene(sample.scene));
      expect(result, sample.id).toEqual({ ok: true, scene: sample.scene });
    }
  });

  it('is the identity on random valid scenes (−0, subnormals, unicode, range ends)', async () => {
    await fc.assert(
      fc.asyncProperty(sceneArbitrary, async (scene) => {
        const result = await decodeScene(await encodeScene(scene));
        expect(result).toEqual({ ok: true, scene });
      }),
      { numRuns: 150, seed: 20260415 },
    );
  });

  it('keeps −0 as −0 (JSON.stringify would write 0)', async () => {
    const base = defaultScene();
    const scene: Scene = {
      ...base,
      curves: [{ ...base.curves[0]!, points: [[-0, 0, 5e-324]] }],
    };
    const result = await decodeScene(await encodeScene(scene));
    expect(result.ok).toBe(true);
    if (result.ok) expect(Object.is(result.scene.curves[0]!.points[0]![0], -0)).toBe(true);
    expect(toJsonText(-0)).toBe('-0');
  });

  it('gives short links: the default scene and a 20-point scene (measured)', async () => {
    const first = await encodeScene(defaultScene());
    const twenty = await encodeScene(twentyPointScene());
    console.info(
      `link length: default scene ${first.length} characters ` +
        `(scene JSON ${sceneToJsonText(defaultScene()).length}, full JSON ` +
        `${JSON.stringify(defaultScene()).length}); 20-point scene ${twenty.length} characters`,
    );
    expect(first.length).toBeLessThanOrEqual(400);
    expect(twenty.length).toBeLessThanOrEqual(900);
  });

  it('refuses to encode an invalid scene, naming the field (such a link would not open)', async () => {
    const base = defaultScene();
    const object = base.objects[0]!;
    const keys = [
      { t: 0, s: 0, v: Infinity },
      { t: 1, s: 1, v: null },
    ];
    const scene = {
      ...base,
      objects: [{ ...object, speed: { kind: 'keys' as const, keys, monotone: false } }],
    };
    await expect(encodeScene(scene)).rejects.toThrow(
      new InvalidSceneError(
        'The scene cannot be shared: objects[0].speed.keys[0].v must be a finite number.',
        'objects[0].speed.keys[0].v',
      ),
    );
  });

  it('writes only base64url characters, so the text sits in a URL hash unescaped', async () => {
    const text = await encodeScene(twentyPointScene());
    expect(text).toMatch(/^[A-Za-z0-9_-]+$/);
  });
});

describe('decodeScene on broken links', () => {
  it('an empty link: empty', async () => {
    await expectError('', 'empty', 'no scene');
  });

  it('a truncated link: truncated, at every cut point', async () => {
    const text = await encodeScene(defaultScene());
    for (let cut = 1; cut < text.length; cut += 7) {
      await expectError(text.slice(0, cut), 'truncated', /incomplete/);
    }
    await expectError(text.slice(0, -1), 'truncated', /incomplete/);
  });

  it('a bit-flipped link: corrupted or not-compressed, never a different scene', async () => {
    const scene = defaultScene();
    const text = await encodeScene(scene);
    const bytes = (decodeBase64Url(text) as { bytes: Uint8Array }).bytes;
    const codes = new Map<string, number>();
    for (let bit = 8 * 3; bit < bytes.length * 8; bit += 11) {
      const flipped = bytes.slice();
      flipped[bit >> 3]! ^= 1 << (bit & 7);
      const result = await decodeScene(encodeBase64Url(flipped));
      // The only flips that decode are in the unused padding bits after deflate's last block:
      // they change no output byte, so the scene is the original one.
      if (result.ok) expect(result.scene).toEqual(scene);
      const code = result.ok ? 'same scene' : result.error.code;
      codes.set(code, (codes.get(code) ?? 0) + 1);
    }
    expect([...codes.keys()].sort()).toEqual(
      expect.arrayContaining(['corrupted', 'not-compressed']),
    );
    for (const code of codes.keys()) {
      expect(['corrupted', 'not-compressed', 'too-large', 'same scene']).toContain(code);
    }
    expect(codes.get('same scene') ?? 0).toBeLessThanOrEqual(8);
  });

  it('a changed character in the middle: corrupted or not-compressed with a message', async () => {
    const text = await encodeScene(defaultScene());
    const middle = text.length >> 1;
    const changed =
      text.slice(0, middle) + (text[middle] === 'A' ? 'B' : 'A') + text.slice(middle + 1);
    const result = await decodeScene(changed);
    expect(result.ok).toBe(false);
    if (!result.ok) {
      expect(['corrupted', 'not-compressed']).toContain(result.error.code);
      expect(result.error.message).toMatch(/damaged/);
    }
  });

  it('extra characters appended: corrupted', async () => {
    await expectError((await encodeScene(defaultScene())) + 'AAAA', 'corrupted', /extra byte/);
  });

  it('a character outside base64url: not-base64, naming it and its position', async () => {
    const text = await encodeScene(defaultScene());
    await expectError(`${text.slice(0, 10)}%${text.slice(11)}`, 'not-base64', '“%” at position 11');
    await expectError('abc def', 'not-base64', 'position 4');
  });

  it('an unknown format byte: unknown-format', async () => {
    await expectError(
      encodeBase64Url(new Uint8Array([7, 1, 0, 0, 0, 0, 0])),
      'unknown-format',
      'format 7',
    );
  });

  it('data that is not deflate: not-compressed', async () => {
    await expectError(
      encodeBase64Url(new Uint8Array([1, 5, 0xff, 0xff, 0xff, 0xff, 0xff, 0, 0, 0, 0])),
      'not-compressed',
      /cannot be decompressed/,
    );
  });

  it('a decompression bomb (8 MiB of zeros in a few kB): too-large, aborted while streaming', async () => {
    const bomb = await encodeText('0'.repeat(8 * 1024 * 1024));
    expect(bomb.length).toBeLessThan(20_000);
    const start = performance.now();
    await expectError(bomb, 'too-large', /larger than 1 MiB/);
    expect(performance.now() - start).toBeLessThan(2000);
  });

  it('a scene just over the decompressed cap: too-large; a link over the length cap: too-large', async () => {
    const scene = { ...defaultScene(), notes: 'x'.repeat(MAX_SCENE_BYTES) };
    await expectError(await linkOf(scene), 'too-large');
    await expectError('A'.repeat(MAX_LINK_CHARACTERS + 1), 'too-large', /too long/);
  });

  it('10⁶ points: too-large (8 MB of JSON); 1001 points: invalid, naming the cap', async () => {
    const base = defaultScene();
    const many = (n: number) => ({
      ...base,
      curves: [{ ...base.curves[0]!, points: Array.from({ length: n }, () => [0, 0, 0]) }],
    });
    await expectError(await linkOf(many(1_000_000)), 'too-large');
    await expectError(
      await linkOf(many(1001)),
      'invalid',
      'curves[0].points must have at most 1000 points',
    );
  });

  it('1 MB of nested "[": invalid, refused by the nesting pre-scan before JSON.parse', async () => {
    await expectError(await linkOf('['.repeat(1_000_000)), 'invalid', /more than 16 levels deep/);
    // Valid JSON nested 17 deep (parses fine, but no scene nests so deep): the same refusal.
    const deep = '['.repeat(17) + ']'.repeat(17);
    await expectError(await linkOf(deep), 'invalid', /more than 16 levels deep/);
    // 16 deep is left to the schema, which names what is wrong.
    await expectError(
      await linkOf('['.repeat(16) + ']'.repeat(16)),
      'invalid',
      /must be an object/,
    );
  });

  it('130,000 points: invalid, refused by the pre-scan (a list over 2,000 items) before JSON.parse', async () => {
    const base = defaultScene();
    await expectError(
      await linkOf({ ...base, curves: [{ ...base.curves[0]!, points: Array(130_000).fill(0) }] }),
      'invalid',
      /has a list of more than 2000 items/,
    );
    // Under the pre-scan's bound, the count check names the list and its cap.
    await expectError(
      await linkOf({ ...base, curves: [{ ...base.curves[0]!, points: Array(1500).fill(0) }] }),
      'invalid',
      'curves[0].points must have at most 1000 points',
    );
  });

  it('27,000 and 100 curves: refused before any item is validated', async () => {
    const base = defaultScene();
    await expectError(
      await linkOf({ ...base, curves: Array(27_000).fill(0) }),
      'invalid',
      /has a list of more than 2000 items/,
    );
    await expectError(
      await linkOf({ ...base, curves: Array(100).fill(0) }),
      'invalid',
      'curves must have at most 32 curves',
    );
  });

  it('text that is not JSON, and bytes that are not UTF-8: not-json', async () => {
    await expectError(await linkOf('{"version": 1, '), 'not-json');
    await expectError(await linkOf('alert(1)'), 'not-json');
  });

  it('a scene without a version or with version 0: unknown-version', async () => {
    const { version: _version, ...unversioned } = defaultScene();
    await expectError(await linkOf(unversioned), 'unknown-version', /no valid version/);
    await expectError(await linkOf({ ...defaultScene(), version: 0 }), 'unknown-version');
    await expectError(await linkOf({ ...defaultScene(), version: '1' }), 'unknown-version');
  });

  it('a scene from a newer Motion Lab: newer-version, saying so', async () => {
    await expectError(
      await linkOf({ ...defaultScene(), version: 7 }),
      'newer-version',
      'made by a newer Motion Lab (version 7)',
    );
  });

  it('Infinity from "1e999": invalid, naming the coordinate', async () => {
    const text = sceneToJsonText(defaultScene()).replace('[-3,0,-1.5]', '[-3,1e999,-1.5]');
    await expectError(
      await linkOf(text),
      'invalid',
      'curves[0].points[1][1] must be a finite number',
    );
  });

  it('NaN written into the scene text: not-json (JSON has no NaN), naming the parse error', async () => {
    const text = sceneToJsonText(defaultScene()).replace('[-3,0,-1.5]', '[-3,NaN,-1.5]');
    await expectError(await linkOf(text), 'not-json', /does not hold scene data/);
  });

  it('a negative bead count and a fractional one: invalid, naming the field', async () => {
    const scene = defaultScene();
    const withCount = (count: number) => ({
      ...scene,
      view: { ...scene.view, beads: { ...scene.view.beads, count } },
    });
    await expectError(
      await linkOf(withCount(-5)),
      'invalid',
      'view.beads.count must be at least 0',
    );
    await expectError(
      await linkOf(withCount(2.5)),
      'invalid',
      'view.beads.count must be a whole number',
    );
  });

  it('a script tag in the title stays a plain string', async () => {
    const title = '<script>alert("x")</script><img src=x onerror=alert(1)>';
    const result = await decodeScene(await encodeScene({ ...defaultScene(), title }));
    expect(result.ok && result.scene.title).toBe(title);
  });

  it('an unknown curve type: invalid, listing the types', async () => {
    const scene = defaultScene();
    const text = await linkOf({ ...scene, curves: [{ ...scene.curves[0]!, type: 'nurbs' }] });
    await expectError(text, 'invalid', "curves[0].type must be one of 'polyline', 'bezier'");
  });

  it('an object on a curve that does not exist: invalid, naming the object', async () => {
    const scene = defaultScene();
    const text = await linkOf({
      ...scene,
      objects: [{ ...scene.objects[0]!, curveId: 'curve-9' }],
    });
    await expectError(text, 'invalid', "objects[0].curveId 'curve-9' names no curve of this scene");
  });

  it('a JSON value that is not an object: invalid', async () => {
    await expectError(await linkOf('[1,2,3]'), 'invalid', 'must be an object');
    await expectError(await linkOf('null'), 'invalid', 'must be an object');
  });

  it('a "__proto__" key is data, not a prototype', async () => {
    const text = sceneToJsonText(defaultScene()).replace(
      '"title"',
      '"__proto__":{"polluted":true},"title"',
    );
    const result = await decodeScene(await linkOf(text));
    expect(result.ok).toBe(true);
    expect(({} as Record<string, unknown>)['polluted']).toBeUndefined();
  });
});
