import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  interpolateResampled,
  resamplePair,
  createReevesNetwork,
} from '../../../src/core/inbetween';
import { decodeScene, encodeScene } from '../../../src/sim/sharing/codec';
import { createScene, defaultScene, sampleScenes } from '../../../src/sim/default-scene';
import {
  addKeyPoint,
  addKeyShape,
  addMovingPoint,
  moveKeyPoint,
  nearestFraction,
  removeKeyShape,
  setInbetweenMode,
  updateMovingPoint,
} from '../../../src/sim/inbetween/edits';
import { inbetweenAt, onionFrames, pairAt } from '../../../src/sim/inbetween/evaluate';
import { squareStarKeyframes, SQUARE, STAR } from '../../../src/sim/inbetween/samples';
import { validateScene } from '../../../src/sim/schema';
import type { Scene } from '../../../src/sim/scene';

const twoKeys = (): Scene => {
  let scene = addKeyShape(createScene(), 0, { kind: 'polyline', points: SQUARE, closed: true });
  scene = addKeyShape(scene, 60, { kind: 'polyline', points: STAR, closed: true });
  return scene;
};

describe('keyframes in the scene model', () => {
  it('an old link without keyframes or script still validates and keeps them absent', () => {
    const result = validateScene(defaultScene());
    expect(result.ok).toBe(true);
    if (result.ok) {
      expect(result.scene.keyframes).toBeUndefined();
      expect(result.scene.script).toBeUndefined();
    }
  });

  it('key shapes, moving points and a script survive encode → decode', async () => {
    const scene = { ...addMovingPoint(twoKeys(), 0, 0.1, 0.3), script: { source: 'wait for 3' } };
    const decoded = await decodeScene(await encodeScene(scene));
    expect(decoded.ok).toBe(true);
    if (decoded.ok) {
      expect(decoded.scene.keyframes).toEqual(scene.keyframes);
      expect(decoded.scene.script).toEqual({ source: 'wait for 3' });
    }
  });

  it('the schema refuses key frames out of order, with the field named', () => {
    const scene = twoKeys();
    const keys = [...scene.keyframes!.keys].reverse();
    const result = validateScene({ ...scene, keyframes: { ...scene.keyframes!, keys } });
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.issues[0]!.message).toMatch(/keyframes\.keys.*increasing/);
  });

  it('the schema refuses a moving point whose pair does not exist', () => {
    const scene = twoKeys();
    const keyframes = {
      ...scene.keyframes!,
      movingPoints: [{ pair: 3, onA: 0, onB: 0, via: [], timing: { kind: 'constant' as const } }],
    };
    expect(validateScene({ ...scene, keyframes }).ok).toBe(false);
  });

  it('every sample scene validates', () => {
    for (const sample of sampleScenes) expect(validateScene(sample.scene).ok, sample.id).toBe(true);
  });
});

describe('keyframe edits', () => {
  it('adding a key in the middle drops the moving points of the interval it splits', () => {
    const scene = addMovingPoint(twoKeys(), 0, 0.1, 0.2);
    const split = addKeyShape(scene, 30);
    expect(split.keyframes!.keys.map((k) => k.frame)).toEqual([0, 30, 60]);
    expect(split.keyframes!.keys[1]!.points).toEqual(SQUARE);
    expect(split.keyframes!.movingPoints).toEqual([]);
  });

  it('removing the first key renumbers later pairs', () => {
    let scene = addKeyShape(twoKeys(), 90, { kind: 'polyline', points: SQUARE, closed: true });
    scene = addMovingPoint(scene, 1, 0.5, 0.5);
    const removed = removeKeyShape(scene, 0);
    expect(removed.keyframes!.movingPoints.map((m) => m.pair)).toEqual([0]);
  });

  it('a key at a frame that already has one is refused (scene unchanged)', () => {
    const scene = twoKeys();
    expect(addKeyShape(scene, 60)).toBe(scene);
  });

  it('points are added and moved', () => {
    let scene = addKeyShape(createScene(), 0);
    scene = addKeyPoint(scene, 0, [1, 2]);
    scene = addKeyPoint(scene, 0, [3, 4]);
    scene = moveKeyPoint(scene, 0, 1, [5, 6]);
    expect(scene.keyframes!.keys[0]!.points).toEqual([
      [1, 2],
      [5, 6],
    ]);
  });

  it('nearestFraction finds a square’s corner at its arc-length fraction', () => {
    const key = twoKeys().keyframes!.keys[0]!;
    const near = nearestFraction(key, [-5.1, -2.1])!;
    expect(near.fraction).toBeCloseTo(0.25, 12);
    expect(near.point).toEqual([-5, -2]);
  });
});

describe('inbetweens of the scene’s key shapes', () => {
  it('resampled mode gives the core’s resampled inbetween at the pair’s local time', () => {
    const scene = twoKeys();
    const spec = scene.keyframes!;
    const at = inbetweenAt(spec, 15);
    const pair = resamplePair(
      { kind: 'polyline', points: SQUARE, closed: true },
      { kind: 'polyline', points: STAR, closed: true },
      { count: 100 },
    );
    if (!pair.ok) throw new Error(pair.message);
    expect(at.points).toEqual(interpolateResampled(pair, 0.25).shape.points);
    expect(at.pair).toBe(0);
    expect(at.v).toBe(0.25);
  });

  it('linear mode on different counts says why and shows the earlier key', () => {
    const spec = setInbetweenMode(twoKeys(), 'linear').keyframes!;
    const at = inbetweenAt(spec, 30);
    expect(at.failure).toMatch(/point/);
    expect(at.points).toEqual(SQUARE);
  });

  it('Reeves mode with a via point: the moving point passes through it at its path’s middle', () => {
    let scene = setInbetweenMode(twoKeys(), 'reeves');
    scene = addMovingPoint(scene, 0, 0.25, 0.5);
    scene = updateMovingPoint(scene, 0, { via: [[0, -4]] });
    const spec = scene.keyframes!;
    const network = createReevesNetwork(
      { kind: 'polyline', points: SQUARE, closed: true },
      { kind: 'polyline', points: STAR, closed: true },
      { samples: 100, movingPoints: [{ onA: 0.25, onB: 0.5, via: [[0, -4]] }] },
    );
    if (!network.ok) throw new Error(network.message);
    const at = inbetweenAt(spec, 30);
    expect(at.points).toEqual(network.inbetween(0.5).points);
    expect(at.movingPoints).toHaveLength(1);
    expect(at.movingPoints[0]!.index).toBe(0);
    expect(at.movingPoints[0]!.path.at(0)).toEqual([-5, -2]);
  });

  it('the unaligned sample twists (an inbetween crosses itself) where the aligned one does not', () => {
    const twisted = inbetweenAt(squareStarKeyframes('resampled'), 30);
    const aligned = inbetweenAt(squareStarKeyframes('aligned'), 30);
    expect(aligned.crossings).toEqual([]);
    expect(aligned.alignment).not.toEqual({ offset: 0, reversed: false });
    expect(twisted.alignment).toEqual({ offset: 0, reversed: false });
  });

  it('onion frames split every key interval evenly', () => {
    expect(onionFrames(twoKeys().keyframes!)).toEqual([12, 24, 36, 48]);
  });

  it('pairAt outside the keys is null (first or last shape)', () => {
    const spec = twoKeys().keyframes!;
    expect(pairAt(spec, -1)).toEqual({ pair: null, v: 0 });
    expect(pairAt(spec, 80)).toEqual({ pair: null, v: 1 });
  });

  it('random shapes and frames in every mode give finite points or a message, never NaN', () => {
    const point = fc.tuple(
      fc.double({ min: -10, max: 10, noNaN: true }),
      fc.double({ min: -10, max: 10, noNaN: true }),
    );
    fc.assert(
      fc.property(
        fc.array(point, { minLength: 1, maxLength: 8 }),
        fc.array(point, { minLength: 1, maxLength: 8 }),
        fc.boolean(),
        fc.constantFrom('linear', 'control-points', 'resampled', 'reeves' as const),
        fc.double({ min: -10, max: 70, noNaN: true }),
        (a, b, closed, mode, frame) => {
          let scene = addKeyShape(createScene(), 0, { kind: 'polyline', points: a, closed });
          scene = addKeyShape(scene, 60, { kind: 'polyline', points: b, closed });
          scene = setInbetweenMode(scene, mode);
          const at = inbetweenAt(scene.keyframes!, frame);
          expect(at.points.every((p) => Number.isFinite(p[0]) && Number.isFinite(p[1]))).toBe(true);
        },
      ),
      { numRuns: 150 },
    );
  });
});
