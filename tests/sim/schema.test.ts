import { describe, expect, it } from 'vitest';
import { defaultScene, sampleScenes } from '../../src/sim/default-scene';
import { canBeSingleBezier, singleBezierMessage } from '../../src/sim/limits';
import type { Scene } from '../../src/sim/scene';
import {
  createSceneValidator,
  formatPath,
  precheckCounts,
  QUATERNION_NORM_TOLERANCE,
  SCENE_LIMITS,
  validateScene,
} from '../../src/sim/schema';

/** The first message for `value`, or 'valid'. */
function firstMessage(value: unknown): string {
  const result = validateScene(value);
  return result.ok ? 'valid' : result.issues[0].message;
}

const base = defaultScene();
const withCurve = (fields: Record<string, unknown>): unknown => ({
  ...base,
  curves: [{ ...base.curves[0]!, ...fields }],
});
const withObject = (fields: Record<string, unknown>): unknown => ({
  ...base,
  objects: [{ ...base.objects[0]!, ...fields }],
});
const orientation = (fields: Record<string, unknown>) =>
  withObject({ orientation: { ...base.objects[0]!.orientation, ...fields } });

describe('validateScene', () => {
  it('accepts the default scene and every lesson scene, returning an equal value', () => {
    for (const scene of [base, ...sampleScenes.map((s) => s.scene)]) {
      expect(validateScene(scene)).toEqual({ ok: true, scene });
    }
  });

  it('drops unknown fields (a hand-edited extra key is harmless)', () => {
    const result = validateScene({ ...base, colourScheme: 'dark' });
    expect(result.ok && 'colourScheme' in result.scene).toBe(false);
  });

  it('names a missing field', () => {
    const { title: _title, ...rest } = base;
    expect(firstMessage(rest)).toBe('title is missing');
    const { closed: _closed, ...curve } = base.curves[0]!;
    expect(firstMessage({ ...base, curves: [curve] })).toBe('curves[0].closed is missing');
    expect(firstMessage(withCurve({ closed: 'yes' }))).toBe(
      'curves[0].closed must be true or false',
    );
  });

  it('names the coordinate that is not a finite number', () => {
    const points: unknown[] = [...base.curves[0]!.points];
    points[3] = [1, Infinity, 0];
    expect(firstMessage(withCurve({ points }))).toBe(
      'curves[0].points[3][1] must be a finite number',
    );
    points[3] = [1, Number.NaN, 0];
    expect(firstMessage(withCurve({ points }))).toBe('curves[0].points[3][1] must be a number');
    points[3] = [1, 2];
    expect(firstMessage(withCurve({ points }))).toMatch(/^curves\[0\]\.points\[3\]/);
    points[3] = [1, 2, 3, 4];
    expect(firstMessage(withCurve({ points }))).toBe(
      'curves[0].points[3] must be a list of three numbers [x, y, z]',
    );
  });

  it('rejects coordinates beyond ±1e6 (squares of them must not overflow)', () => {
    expect(firstMessage(withCurve({ points: [[1e7, 0, 0]] }))).toBe(
      'curves[0].points[0][0] must be between -1000000 and 1000000',
    );
  });

  it('enforces the ranges of the brief: fps, frames, tension, order, bead count', () => {
    const timeline = (fields: Record<string, unknown>) => ({
      ...base,
      timeline: { ...base.timeline, ...fields },
    });
    expect(firstMessage(timeline({ fps: 0.5 }))).toBe('timeline.fps must be at least 1');
    expect(firstMessage(timeline({ fps: 241 }))).toBe('timeline.fps must be at most 240');
    expect(firstMessage(timeline({ frames: 0 }))).toBe('timeline.frames must be at least 1');
    expect(firstMessage(timeline({ frames: 100_001 }))).toBe(
      'timeline.frames must be at most 100000',
    );
    expect(firstMessage(timeline({ frames: 10.5 }))).toBe('timeline.frames must be a whole number');
    expect(firstMessage(timeline({ frame: 121 }))).toBe(
      'timeline.frame must be at most timeline.frames (120)',
    );
    expect(
      firstMessage(withCurve({ catmullRom: { parametrization: 'uniform', tension: 1.5 } })),
    ).toBe('curves[0].catmullRom.tension must be at most 1');
    expect(firstMessage(withCurve({ bspline: { order: 11, clamped: true } }))).toBe(
      'curves[0].bspline.order must be at most 10',
    );
    expect(firstMessage(withCurve({ bspline: { order: 1, clamped: true } }))).toBe(
      'curves[0].bspline.order must be at least 2',
    );
    expect(
      firstMessage({ ...base, view: { ...base.view, beads: { ...base.view.beads, count: 2001 } } }),
    ).toBe('view.beads.count must be at most 2000');
  });

  it('caps every list: points, curves, objects, keys, samples', () => {
    const point = [0, 0, 0];
    expect(firstMessage(withCurve({ points: Array(1001).fill(point) }))).toBe(
      'curves[0].points must have at most 1000 points',
    );
    expect(firstMessage({ ...base, curves: Array(33).fill(base.curves[0]) })).toBe(
      'curves must have at most 32 curves',
    );
    expect(firstMessage({ ...base, objects: Array(129).fill(base.objects[0]) })).toBe(
      'objects must have at most 128 objects',
    );
    const keys = Array.from({ length: 1001 }, (_, i) => ({ t: i / 1000, s: i / 1000, v: null }));
    expect(firstMessage(withObject({ speed: { kind: 'keys', keys, monotone: false } }))).toBe(
      'objects[0].speed.keys must have at most 1000 keys',
    );
    const fit = {
      samples: Array(2001).fill({ t: 0, p: point }),
      order: 4,
      controlPoints: 6,
      solver: 'qr',
    };
    expect(firstMessage({ ...base, fit })).toBe('fit.samples must have at most 2000 samples');
  });

  it('caps strings: title 200, notes 5000 characters', () => {
    expect(firstMessage({ ...base, title: 'x'.repeat(201) })).toBe(
      'title must be at most 200 characters long',
    );
    expect(firstMessage({ ...base, notes: 'x'.repeat(5001) })).toBe(
      'notes must be at most 5000 characters long',
    );
    expect(firstMessage({ ...base, title: 'x'.repeat(SCENE_LIMITS.titleCharacters) })).toBe(
      'valid',
    );
  });

  it('keeps a script tag in the title as plain text', () => {
    const title = '<script>alert(1)</script>';
    const result = validateScene({ ...base, title });
    expect(result.ok && result.scene.title).toBe(title);
  });

  it('accepts only safe ids and #rrggbb colours', () => {
    expect(firstMessage(withCurve({ id: 'a b' }))).toMatch(/^curves\[0\]\.id must be an id/);
    expect(firstMessage(withCurve({ id: '"><img>' }))).toMatch(/^curves\[0\]\.id must be an id/);
    expect(firstMessage(withObject({ color: 'red' }))).toBe(
      "objects[0].color must be a colour written '#rrggbb'",
    );
    expect(firstMessage(withObject({ color: '#ABCDEF' }))).toBe('valid');
  });

  it('keeps references whole: unique ids and existing curves', () => {
    expect(firstMessage({ ...base, curves: [base.curves[0], base.curves[0]] })).toBe(
      "curves[1].id 'curve-1' is used by two curves (ids must be unique)",
    );
    expect(firstMessage({ ...base, objects: [base.objects[0], base.objects[0]] })).toBe(
      "objects[1].id 'object-1' is used by two objects (ids must be unique)",
    );
    expect(firstMessage(withObject({ curveId: 'curve-2' }))).toBe(
      "objects[0].curveId 'curve-2' names no curve of this scene",
    );
  });

  it('accepts Hermite tangents fewer than the points (the core derives the rest)', () => {
    expect(firstMessage(withCurve({ type: 'hermite', tangents: [[1, 0, 0]] }))).toBe('valid');
    expect(firstMessage(withCurve({ tangents: Array(1001).fill([0, 0, 0]) }))).toBe(
      'curves[0].tangents must have at most 1000 tangents',
    );
  });

  it('requires speed keys strictly increasing in t within [0, 1], at least two', () => {
    const speed = (keys: unknown) => withObject({ speed: { kind: 'keys', keys, monotone: true } });
    expect(
      firstMessage(
        speed([
          { t: 0, s: 0, v: null },
          { t: 0.6, s: 0.5, v: 1 },
          { t: 0.4, s: 1, v: null },
        ]),
      ),
    ).toBe('objects[0].speed.keys[2].t must be greater than keys[1].t (keys are in time order)');
    expect(
      firstMessage(
        speed([
          { t: 0, s: 0, v: null },
          { t: 1.5, s: 1, v: null },
        ]),
      ),
    ).toBe('objects[0].speed.keys[1].t must be at most 1');
    expect(firstMessage(speed([{ t: 0, s: 0, v: null }]))).toBe(
      'objects[0].speed.keys must have at least 2 keys (a start and an end)',
    );
  });

  it('requires t1 ≤ t2 for the three-phase eases and names unknown speed kinds', () => {
    expect(firstMessage(withObject({ speed: { kind: 'parabolic', t1: 0.7, t2: 0.3 } }))).toMatch(
      /^objects\[0\]\.speed\.t2 must not be less than t1/,
    );
    expect(firstMessage(withObject({ speed: { kind: 'bounce' } }))).toMatch(
      /^objects\[0\]\.speed\.kind must be a speed with kind 'constant'/,
    );
  });

  it('renormalizes a nearly unit quaternion and rejects one that is not', () => {
    const s = 1 + QUATERNION_NORM_TOLERANCE / 2;
    const result = validateScene(orientation({ keys: [{ frame: 0, q: [s, 0, 0, 0] }] }));
    expect(result.ok).toBe(true);
    if (result.ok) expect(result.scene.objects[0]!.orientation.keys[0]!.q).toEqual([1, 0, 0, 0]);
    expect(firstMessage(orientation({ keys: [{ frame: 0, q: [0.9, 0, 0, 0] }] }))).toBe(
      'objects[0].orientation.keys[0].q must be a unit quaternion (w² + x² + y² + z² = 1)',
    );
  });

  it('keeps a unit quaternion bit for bit (encode → decode stays the identity)', () => {
    const h = Math.SQRT1_2;
    const q = [h, 0, h, 0] as const;
    const result = validateScene(orientation({ keys: [{ frame: 0, q }] }));
    expect(result.ok && result.scene.objects[0]!.orientation.keys[0]!.q).toEqual(q);
  });

  it('requires orientation keys in increasing frame order', () => {
    const keys = [
      { frame: 10, q: [1, 0, 0, 0] },
      { frame: 10, q: [0, 1, 0, 0] },
    ];
    expect(firstMessage(orientation({ keys }))).toBe(
      'objects[0].orientation.keys[1].frame must be greater than keys[0].frame (keys are in frame order)',
    );
  });

  it('says what a non-object scene is', () => {
    expect(firstMessage(null)).toBe('The scene must be an object');
    expect(firstMessage({ ...base, version: 2 })).toBe('version must be 1');
  });

  it('rejects a camera looking at its own position', () => {
    const camera = { position: [1, 2, 3], target: [1, 2, 3] };
    expect(firstMessage({ ...base, view: { ...base.view, camera } })).toMatch(
      /^view\.camera\.position must differ from camera\.target/,
    );
  });

  it('stops at the first issue of a huge hostile list (one message, not 10⁵)', () => {
    const points = Array.from({ length: 100_000 }, () => ['x', 'y', 'z']);
    const result = validateScene(withCurve({ points }));
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.issues).toHaveLength(1);
  });
});

describe('formatPath', () => {
  it('joins keys with dots and puts indices in brackets', () => {
    const item = (key: string | number) =>
      ({
        type: typeof key === 'number' ? 'array' : 'object',
        origin: 'value',
        input: [],
        key,
        value: 0,
      }) as never;
    expect(formatPath([item('curves'), item(0), item('points'), item(3), item(1)])).toBe(
      'curves[0].points[3][1]',
    );
    expect(formatPath(undefined)).toBe('');
  });
});

describe('validateScene: cheap refusals (counts before items)', () => {
  it('a list over its cap is refused by its length, before its items are read', () => {
    // Items that are not points: were they validated first, the message would name points[0].
    expect(firstMessage(withCurve({ points: Array(130_000).fill('x') }))).toBe(
      'curves[0].points must have at most 1000 points',
    );
    expect(firstMessage({ ...base, curves: Array(27_000).fill('x') })).toBe(
      'curves must have at most 32 curves',
    );
    expect(firstMessage({ ...base, objects: Array(200).fill(null) })).toBe(
      'objects must have at most 128 objects',
    );
    expect(firstMessage(withObject({ orientation: { keys: Array(1001).fill(0) } }))).toBe(
      'objects[0].orientation.keys must have at most 1000 keys',
    );
    expect(firstMessage({ ...base, fit: { samples: Array(2001).fill(0) } })).toBe(
      'fit.samples must have at most 2000 samples',
    );
  });

  it('precheckCounts reads no item of a capped list (a getter on every item is never called)', () => {
    let reads = 0;
    const points = new Array(1001);
    for (let i = 0; i < points.length; i++) {
      Object.defineProperty(points, i, {
        get() {
          reads++;
          return [0, 0, 0];
        },
      });
    }
    expect(precheckCounts(withCurve({ points }))?.path).toBe('curves[0].points');
    expect(reads).toBe(0);
  });

  it('points of all curves together: at most SCENE_LIMITS.totalPoints, naming the cap', () => {
    const curves = Array.from({ length: 5 }, (_, i) => ({
      ...base.curves[0]!,
      id: i === 0 ? base.curves[0]!.id : `c${i}`,
      points: Array(1000).fill([0, 0, 0]),
    }));
    expect(SCENE_LIMITS.totalPoints).toBe(4000);
    expect(firstMessage({ ...base, curves })).toBe(
      'curves must have at most 4000 points in all (they have 5000; more would take too long to draw)',
    );
    expect(firstMessage({ ...base, curves: curves.slice(0, 4) })).toBe('valid');
  });

  it('keys of all objects together: at most SCENE_LIMITS.totalKeys', () => {
    const keys = Array.from({ length: 1000 }, (_, i) => ({ t: i / 999, s: i / 999, v: null }));
    const objects = Array.from({ length: 5 }, (_, i) => ({
      ...base.objects[0]!,
      id: `o${i}`,
      speed: { kind: 'keys', keys, monotone: false },
    }));
    expect(firstMessage({ ...base, objects })).toMatch(
      /^objects must have at most 4000 speed and orientation keys in all \(they have 5000/,
    );
    expect(firstMessage({ ...base, objects: objects.slice(0, 4) })).toBe('valid');
  });

  it('one Bézier curve of more than singleBezierPoints points: refused at bezier.mode', () => {
    const points = (n: number) => Array.from({ length: n }, (_, i) => [i, 0, 0]);
    const single = { type: 'bezier', bezier: { mode: 'single' } };
    expect(firstMessage(withCurve({ ...single, points: points(41) }))).toBe('valid');
    expect(firstMessage(withCurve({ ...single, points: points(42) }))).toBe(
      "curves[0].bezier.mode must be 'piecewise-cubic' for a curve of 42 points (one Bézier " +
        'curve may have at most 41 points, degree 40)',
    );
    expect(
      firstMessage(
        withCurve({ type: 'bezier', bezier: { mode: 'piecewise-cubic' }, points: points(1000) }),
      ),
    ).toBe('valid');
    expect(canBeSingleBezier({ points: points(41) })).toBe(true);
    expect(canBeSingleBezier({ points: points(42) })).toBe(false);
    expect(singleBezierMessage(42)).toMatch(/degree 41.*at most 41 points/);
  });

  it('a fit over samples × controlPoints² = fitWork: refused at fit.controlPoints, naming the largest', () => {
    const samples = Array.from({ length: 2000 }, (_, j) => ({ t: j, p: [j, 0, 0] }));
    const fit = { samples, order: 4, controlPoints: 122, solver: 'qr' };
    expect(SCENE_LIMITS.fitWork).toBe(3e7);
    expect(firstMessage({ ...base, fit })).toBe('valid');
    expect(firstMessage({ ...base, fit: { ...fit, controlPoints: 123 } })).toBe(
      'fit.controlPoints must be at most 122 for 2000 samples (samples × control points² at most 30000000)',
    );
    const fewer = { ...fit, samples: samples.slice(0, 750), controlPoints: 200 };
    expect(firstMessage({ ...base, fit: fewer })).toBe('valid');
    expect(firstMessage({ ...base, fit: { ...fewer, controlPoints: 201 } })).toBe(
      'fit.controlPoints must be at most 200',
    );
  });
});

describe('createSceneValidator', () => {
  it('agrees with validateScene, and checks a part it accepted before only once', () => {
    const validate = createSceneValidator();
    expect(validate(base).ok).toBe(true);
    let reads = 0;
    const curve = base.curves[0]!;
    const counted = Object.defineProperty({ ...curve }, 'points', {
      enumerable: true,
      get() {
        reads++;
        return curve.points;
      },
    }) as typeof curve;
    const scene = { ...base, curves: [counted] };
    expect(validate(scene).ok).toBe(true);
    // Read twice when new: once by the count pre-check, once by the schema.
    expect(reads).toBe(2);
    expect(validate({ ...scene, title: 'an edit elsewhere' }).ok).toBe(true);
    // Remembered: only the count pre-check reads it.
    expect(reads).toBe(3);
    // A changed part is checked: NaN in a new curve is refused as validateScene refuses it.
    const broken = { ...scene, curves: [{ ...curve, points: [[Number.NaN, 0, 0]] }] };
    const expected = validateScene(broken);
    expect(validate(broken as never)).toEqual(expected);
    expect(expected.ok).toBe(false);
    // Scene-wide checks still run on remembered parts (two curves with one id).
    const twice = { ...scene, curves: [counted, counted] };
    expect(validate(twice).ok).toBe(false);
  });
});

// Scene is imported for the type only: keep the compile-time link visible.
export type _Scene = Scene;
