// The orientation panel's pure scene edits (Node: they need no DOM).
import { describe, expect, it } from 'vitest';
import { createCurveSpec, createObject, createScene } from '../../../src/sim/default-scene';
import type { OrientationSpec, Scene } from '../../../src/sim/scene';
import {
  moveKey,
  panelObject,
  putKey,
  removeKey,
  setField,
  setKeyRotation,
  withOrientation,
} from '../../../src/sim/orientation/edits';

const Q90: readonly [number, number, number, number] = [Math.SQRT1_2, 0, Math.SQRT1_2, 0];
const IDENTITY: readonly [number, number, number, number] = [1, 0, 0, 0];

const spec = (keys: OrientationSpec['keys']): OrientationSpec => ({
  mode: 'keys',
  method: 'slerp',
  longPath: false,
  keys,
  ghosts: false,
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
