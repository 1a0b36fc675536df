// The orientation panel's input parsing and pure scene edits (run in the browser project with
// the panel's other tests; they need no DOM).
import { describe, expect, it } from 'vitest';
import { createCurveSpec, createObject, createScene } from '../../src/sim/default-scene';
import type { OrientationSpec, Scene } from '../../src/sim/scene';
import {
  parseFiniteNumber,
  parseFiniteNumbers,
  parseKeyFrame,
} from '../../src/ui/panels/orientation-input';
import {
  moveKey,
  panelObject,
  putKey,
  removeKey,
  setField,
  setKeyRotation,
  withOrientation,
} from '../../src/ui/panels/orientation-edit';

const Q90: readonly [number, number, number, number] = [Math.SQRT1_2, 0, Math.SQRT1_2, 0];
const IDENTITY: readonly [number, number, number, number] = [1, 0, 0, 0];

const spec = (keys: OrientationSpec['keys']): OrientationSpec => ({
  mode: 'keys',
  method: 'slerp',
  longPath: false,
  keys,
  ghosts: false,
});

describe('parseFiniteNumber', () => {
  it('reads decimals, signs, exponents and the typographic minus', () => {
    expect(parseFiniteNumber(' 12.5 ', 'x')).toEqual({ ok: true, value: 12.5 });
    expect(parseFiniteNumber('-3', 'x')).toEqual({ ok: true, value: -3 });
    expect(parseFiniteNumber('\u22122.5', 'x')).toEqual({ ok: true, value: -2.5 });
    expect(parseFiniteNumber('1e2', 'x')).toEqual({ ok: true, value: 100 });
    expect(parseFiniteNumber('.5', 'x')).toEqual({ ok: true, value: 0.5 });
  });

  it.each([
    ['', 'is empty'],
    ['   ', 'is empty'],
    ['NaN', 'must be a number'],
    ['Infinity', 'must be a number'],
    ['abc', 'must be a number'],
    ['1,5', 'must be a number'],
    ['12px', 'must be a number'],
    ['1e999', 'too large'],
  ])('rejects “%s” with a message naming the field', (text, words) => {
    const result = parseFiniteNumber(text, 'Euler y');
    expect(result.ok).toBe(false);
    if (!result.ok) {
      expect(result.message).toContain('Euler y');
      expect(result.message).toContain(words);
    }
  });

  it('reports the first bad field of several', () => {
    const result = parseFiniteNumbers([
      { text: '1', name: 'a' },
      { text: 'x', name: 'b' },
      { text: '', name: 'c' },
    ]);
    expect(result).toEqual({ ok: false, message: 'b must be a number, got “x”.' });
  });

  it('accepts only whole key frames on the timeline', () => {
    expect(parseKeyFrame('30', 120)).toEqual({ ok: true, value: 30 });
    expect(parseKeyFrame('120', 120)).toEqual({ ok: true, value: 120 });
    expect(parseKeyFrame('2.5', 120).ok).toBe(false);
    expect(parseKeyFrame('-1', 120).ok).toBe(false);
    expect(parseKeyFrame('121', 120).ok).toBe(false);
  });
});

describe('orientation edits', () => {
  const scene: Scene = (() => {
    const curve = createCurveSpec({
      points: [
        [0, 0, 0],
        [1, 0, 0],
        [2, 0, 1],
      ],
    });
    return createScene({ curves: [curve], objects: [createObject(curve.id)] });
  })();
  const objectId = scene.objects[0]!.id;

  it('puts keys in frame order and replaces the key at a taken frame', () => {
    let s = spec([]);
    s = putKey(s, { frame: 60, q: Q90 });
    s = putKey(s, { frame: 0, q: IDENTITY });
    expect(s.keys.map((k) => k.frame)).toEqual([0, 60]);
    s = putKey(s, { frame: 60, q: IDENTITY });
    expect(s.keys).toEqual([
      { frame: 0, q: IDENTITY },
      { frame: 60, q: IDENTITY },
    ]);
  });

  it('moves a key, refusing a frame that another key holds', () => {
    const s = spec([
      { frame: 0, q: IDENTITY },
      { frame: 60, q: Q90 },
    ]);
    expect(moveKey(s, 60, 0)).toBeNull();
    expect(moveKey(s, 0, 90)!.keys.map((k) => k.frame)).toEqual([60, 90]);
    expect(moveKey(s, 60, 60)).toBe(s);
  });

  it('returns the same spec or scene when nothing changes, so no empty undo step is made', () => {
    const s = spec([{ frame: 0, q: IDENTITY }]);
    expect(setField(s, 'method', 'slerp')).toBe(s);
    expect(setKeyRotation(s, 0, [1, 0, 0, 0])).toBe(s);
    expect(setKeyRotation(s, 5, Q90)).toBe(s);
    expect(removeKey(s, 5)).toBe(s);
    expect(withOrientation(scene, objectId, (o) => o)).toBe(scene);
    expect(withOrientation(scene, 'no-such-object', () => s)).toBe(scene);
  });

  it('changes only the edited object of the scene', () => {
    const next = withOrientation(scene, objectId, (o) => setField(o, 'ghosts', true));
    expect(next.objects[0]!.orientation.ghosts).toBe(true);
    expect(next.curves).toBe(scene.curves);
    expect(scene.objects[0]!.orientation.ghosts).toBe(false);
  });

  it('edits the selected object, else the first', () => {
    expect(panelObject(scene, null)!.id).toBe(objectId);
    expect(panelObject(scene, 'missing')!.id).toBe(objectId);
    expect(panelObject({ ...scene, objects: [] }, null)).toBeNull();
  });
});
