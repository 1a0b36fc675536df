// The orientation panel's view model in Node: the key labels, the selection kept or dropped, the
// plots' hint, the readout, and the edit, selection and note of 'Add key' and 'Delete key'.
import { describe, expect, it } from 'vitest';
import {
  createCurveSpec,
  createObject,
  createScene,
  DEFAULT_ORIENTATION,
} from '../../../src/sim/default-scene';
import type { OrientationSpec } from '../../../src/sim/scene';
import {
  addKeyAction,
  deleteKeyAction,
  keptSelection,
  keyItems,
  plotHint,
  readoutText,
} from '../../../src/ui/orientation/model';

// Keys at frames 0, 60 and 120: identity, 90° and 170° about y.
const about = (degrees: number) => {
  const half = (degrees * Math.PI) / 360;
  return [Math.cos(half), 0, Math.sin(half), 0] as const;
};
const spec: OrientationSpec = {
  ...DEFAULT_ORIENTATION,
  mode: 'keys',
  method: 'slerp',
  longPath: false,
  keys: [
    { frame: 0, q: about(0) },
    { frame: 60, q: about(90) },
    { frame: 120, q: about(170) },
  ],
};

describe('key list', () => {
  it('labels say the frame and the angle from the first key in degrees', () => {
    expect(keyItems(spec)).toEqual([
      { frame: 0, label: 'frame 0 (first key)' },
      { frame: 60, label: 'frame 60 · 90.0° from the first' },
      { frame: 120, label: 'frame 120 · 170.0° from the first' },
    ]);
  });

  it('a selection is kept while its key exists', () => {
    expect(keptSelection(spec, 60)).toBe(60);
    expect(keptSelection(spec, 61)).toBeNull();
    expect(keptSelection(spec, null)).toBeNull();
  });
});

describe('plotHint', () => {
  it('tangent mode, one key, and two or more keys each have their line', () => {
    expect(plotHint({ ...spec, mode: 'tangent' })).toMatch(/^The object faces along the path/);
    expect(plotHint({ ...spec, keys: spec.keys.slice(0, 1) })).toBe(
      'Add at least two keys to compare the methods.',
    );
    expect(plotHint(spec)).toBe(
      'All methods on the same keys; the object itself uses the method chosen above.',
    );
  });
});

describe('readoutText', () => {
  it('at a key every method is at the key: 90° each, and lerp’s |q| is 1', () => {
    expect(readoutText(spec, 60)).toBe(
      'Frame 60, angle from the first key: lerp 90.0°, nlerp 90.0°, slerp 90.0°; |q| of lerp 1.000.',
    );
  });

  it('halfway between 0° and 90°: slerp at 45°, lerp’s |q| is cos 22.5°', () => {
    const text = readoutText(spec, 30);
    expect(text).toContain('slerp 45.0°');
    expect(text).toContain(`|q| of lerp ${Math.cos(Math.PI / 8).toFixed(3)}.`);
  });
});

describe('key actions', () => {
  const curve = createCurveSpec({
    points: [
      [0, 0, 0],
      [1, 0, 0],
      [2, 0, 0],
      [3, 0, 0],
    ],
  });
  const object = createObject(curve.id, { orientation: spec });
  const scene = createScene({ curves: [curve], objects: [object] });

  it('add at a frame between keys: rounded, the interpolated orientation, mode keys, selected', () => {
    const action = addKeyAction(scene, object, 29.6);
    expect(action.selected).toBe(30);
    expect(action.note).toBe('Key added at frame 30.');
    const added = action.edit(spec).keys.find((k) => k.frame === 30)!;
    expect(added.q[0]).toBeCloseTo(Math.cos(Math.PI / 8), 12);
    expect(added.q[2]).toBeCloseTo(Math.sin(Math.PI / 8), 12);
    expect(action.edit({ ...spec, mode: 'tangent' }).mode).toBe('keys');
  });

  it('add at a key’s frame resets that key', () => {
    expect(addKeyAction(scene, object, 60).note).toBe(
      'Key at frame 60 set to the orientation now.',
    );
  });

  it('delete selects the next key, else the previous; nothing without a selection', () => {
    const middle = deleteKeyAction(spec, 60)!;
    expect(middle.selected).toBe(120);
    expect(middle.edit(spec).keys.map((k) => k.frame)).toEqual([0, 120]);
    expect(middle.note).toBe('Key at frame 60 deleted.');
    expect(deleteKeyAction(spec, 120)!.selected).toBe(60);
    expect(deleteKeyAction(spec, null)).toBeNull();
    expect(deleteKeyAction(spec, 61)).toBeNull();
  });
});
