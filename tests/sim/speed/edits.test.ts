// The ease-curve editor's pure edits (Node: they need no DOM).
import { describe, expect, it } from 'vitest';
import {
  createCurveSpec,
  createObject,
  createScene,
  defaultScene,
} from '../../../src/sim/default-scene';
import type { SpeedSpec } from '../../../src/sim/scene';
import { validateScene } from '../../../src/sim/schema';
import { keysOf, setTrail } from '../../../src/sim/speed/edits';

describe('keys of a preset', () => {
  it('leaves a key free where a CSS ease has a vertical tangent, so the scene stays valid', () => {
    const spec: SpeedSpec = { kind: 'css', x1: 0, y1: 0.5, x2: 1, y2: 0.5 };
    const keys = keysOf(spec);
    expect(keys.every((k) => k.v === null || Number.isFinite(k.v))).toBe(true);
    expect(keys[0]!.v).toBeNull();
    const curve = createCurveSpec({
      points: [
        [0, 0, 0],
        [1, 0, 0],
        [2, 0, 1],
      ],
    });
    const object = createObject(curve.id, { speed: { kind: 'keys', keys, monotone: false } });
    expect(validateScene(createScene({ curves: [curve], objects: [object] })).ok).toBe(true);
  });
});

describe('the motion trail', () => {
  it('turns one object’s trail on and off; the same value is the same scene (no undo step)', () => {
    const scene = defaultScene();
    const id = scene.objects[0]!.id;
    const on = setTrail(scene, id, !scene.objects[0]!.trail);
    expect(on.objects[0]!.trail).toBe(!scene.objects[0]!.trail);
    expect(setTrail(on, id, on.objects[0]!.trail)).toBe(on);
    expect(setTrail(scene, 'no-such-object', true)).toBe(scene);
  });
});
