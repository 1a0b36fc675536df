import { describe, expect, it } from 'vitest';
import { defaultScene } from '../../src/sim/default-scene';
import { toJsonText } from '../../src/sim/sharing/json-text';
import type { Scene } from '../../src/sim/scene';
import { HISTORY_BYTE_LIMIT, HISTORY_LIMIT, SceneStore } from '../../src/sim/store';

const base = defaultScene();
const titled = (scene: Scene, title: string): Scene => ({ ...scene, title });

/** The default scene with its first object's speed given by keys, the last at velocity v. */
const withKeyVelocity = (scene: Scene, v: number): Scene => ({
  ...scene,
  objects: scene.objects.map((object, i) =>
    i === 0
      ? {
          ...object,
          speed: {
            kind: 'keys',
            keys: [
              { t: 0, s: 0, v: null },
              { t: 1, s: 1, v },
            ],
            monotone: false,
          },
        }
      : object,
  ),
});

/** A scene whose first curve has `count` points, all new arrays (no part shared with others). */
const withPoints = (scene: Scene, count: number, offset: number): Scene => ({
  ...scene,
  curves: scene.curves.map((curve, i) =>
    i === 0
      ? {
          ...curve,
          points: Array.from({ length: count }, (_, k) => [k + offset, 0.5, -k] as const),
        }
      : curve,
  ),
});

describe('SceneStore: undo and redo', () => {
  it('undo restores the previous value, redo the next, by identity', () => {
    const store = new SceneStore(base);
    const a = titled(base, 'a');
    const b = titled(a, 'b');
    store.commit(a);
    store.commit(b);
    expect(store.undo()).toBe(true);
    expect(store.scene).toBe(a);
    expect(store.undo()).toBe(true);
    expect(store.scene).toBe(base);
    expect(store.undo()).toBe(false);
    expect(store.redo()).toBe(true);
    expect(store.scene).toBe(a);
    expect(store.redo()).toBe(true);
    expect(store.scene).toBe(b);
    expect(store.redo()).toBe(false);
  });

  it('a commit after an undo clears the redo history', () => {
    const store = new SceneStore(base);
    store.commit(titled(base, 'a'));
    store.undo();
    expect(store.canRedo).toBe(true);
    store.commit(titled(base, 'c'));
    expect(store.canRedo).toBe(false);
    expect(store.redo()).toBe(false);
  });

  it('changes with one coalesce key make one undo step; endGesture starts a new one', () => {
    const store = new SceneStore(base);
    for (const title of ['d', 'dr', 'dra', 'drag']) {
      store.update((s) => titled(s, title), { coalesce: 'title' });
    }
    expect(store.undoSteps).toBe(1);
    store.endGesture();
    store.update((s) => titled(s, 'drag 2'), { coalesce: 'title' });
    expect(store.undoSteps).toBe(2);
    store.undo();
    store.undo();
    expect(store.scene).toBe(base);
  });

  it('replace makes no undo step and keeps the history; commit pushes one', () => {
    const store = new SceneStore(base);
    const a = titled(base, 'a');
    store.commit(a);
    const opened = titled(base, 'opened from a link');
    expect(store.replace(opened)).toEqual({ ok: true, scene: opened });
    expect(store.scene).toBe(opened);
    expect(store.undoSteps).toBe(1);
    store.undo();
    expect(store.scene).toBe(base);
  });

  it('committing the current value changes nothing and notifies no one', () => {
    const store = new SceneStore(base);
    let calls = 0;
    store.subscribe(() => calls++);
    expect(store.commit(base)).toEqual({ ok: true, scene: base });
    expect(calls).toBe(0);
    expect(store.canUndo).toBe(false);
  });
});

describe('SceneStore: one gate (every change passes the schema)', () => {
  it('a speed key v = 1e300 is refused with the field and the message; the scene stays', () => {
    const store = new SceneStore(base);
    const seen: Scene[] = [];
    store.subscribe((scene) => seen.push(scene));
    const refusals: string[] = [];
    store.subscribeRefusals((refusal) => refusals.push(refusal.path));
    const result = store.commit(withKeyVelocity(base, 1e300));
    expect(result).toEqual({
      ok: false,
      scene: base,
      path: 'objects[0].speed.keys[1].v',
      message: 'objects[0].speed.keys[1].v must be at most 1000000',
    });
    expect(store.scene).toBe(base);
    expect(store.canUndo).toBe(false);
    expect(seen).toEqual([]);
    expect(refusals).toEqual(['objects[0].speed.keys[1].v']);
    // −1e7 likewise; a velocity inside the range is taken.
    expect(store.update((s) => withKeyVelocity(s, -1e7))).toMatchObject({
      ok: false,
      message: 'objects[0].speed.keys[1].v must be at least -1000000',
    });
    expect(store.update((s) => withKeyVelocity(s, 2)).ok).toBe(true);
    expect(store.scene.objects[0]!.speed).toMatchObject({ kind: 'keys' });
  });

  it('replace passes the same gate (NaN fps is refused, the redo history is untouched)', () => {
    const store = new SceneStore(base);
    store.commit(titled(base, 'a'));
    store.undo();
    const result = store.replace({ ...base, timeline: { ...base.timeline, fps: Number.NaN } });
    expect(result).toMatchObject({ ok: false, path: 'timeline.fps' });
    expect(store.scene).toBe(base);
    expect(store.canRedo).toBe(true);
  });

  it('a refused edit inside a gesture keeps the gesture one step', () => {
    const store = new SceneStore(base);
    store.update((s) => titled(s, 'x'), { coalesce: 'drag' });
    store.update((s) => ({ ...s, title: 'y'.repeat(201) }), { coalesce: 'drag' });
    store.update((s) => titled(s, 'xy'), { coalesce: 'drag' });
    expect(store.undoSteps).toBe(1);
    expect(store.scene.title).toBe('xy');
  });
});

describe('SceneStore: history limits', () => {
  it(`keeps at most HISTORY_LIMIT (${HISTORY_LIMIT}) steps, dropping the oldest`, () => {
    const store = new SceneStore(base);
    for (let i = 1; i <= HISTORY_LIMIT + 50; i++) store.commit(titled(base, `step ${i}`));
    expect(store.undoSteps).toBe(HISTORY_LIMIT);
    while (store.undo());
    expect(store.scene.title).toBe('step 50');
  });

  it('counts a part shared by many entries once (100 title edits of a 1,000-point scene)', () => {
    const big = withPoints(base, 1000, 0);
    const curveText = toJsonText(big.curves[0]).length;
    const store = new SceneStore(big);
    for (let i = 0; i < 100; i++) store.update((s) => titled(s, `t${i}`));
    expect(store.undoSteps).toBe(100);
    // The curve once, plus the small parts and per-entry text: far below 100 copies.
    expect(store.historyBytes).toBeGreaterThan(curveText);
    expect(store.historyBytes).toBeLessThan(curveText + 100 * 2000);
  });

  it('drops the oldest steps past the byte limit, keeps the newest, and frees what they held', () => {
    const one = toJsonText(withPoints(base, 1000, 0).curves[0]).length;
    const limit = Math.round(3.5 * one);
    const store = new SceneStore(base, { historyByteLimit: limit });
    for (let i = 1; i <= 10; i++) store.commit(withPoints(base, 1000, i));
    expect(store.historyBytes).toBeLessThanOrEqual(limit);
    expect(store.undoSteps).toBe(3);
    store.undo();
    store.undo();
    store.undo();
    expect(store.scene.curves[0]!.points[0]![0]).toBe(7);
    expect(store.canUndo).toBe(false);
    // Redo entries count too; a new commit clears them and their bytes.
    const held = store.historyBytes;
    expect(held).toBeGreaterThan(2 * one);
    store.commit(titled(store.scene, 'new branch'));
    expect(store.historyBytes).toBeLessThan(one + 2000);
  });

  it('counts the parts of every topic, not only curves and objects (a 20,000-character script)', () => {
    const source = `# ${'x'.repeat(20_000)}`;
    const store = new SceneStore(base);
    const before = store.historyBytes;
    store.commit({ ...base, script: { source } } as Scene);
    store.commit(titled(store.scene, 'after the script'));
    expect(store.historyBytes - before).toBeGreaterThan(20_000);
  });

  it('one step larger than the byte limit is still kept (undo works once)', () => {
    const store = new SceneStore(base, { historyByteLimit: 10 });
    store.commit(withPoints(base, 1000, 1));
    store.commit(withPoints(base, 1000, 2));
    expect(store.undoSteps).toBe(1);
    store.undo();
    expect(store.scene.curves[0]!.points[0]![0]).toBe(1);
  });

  it('the default byte limit is 32 Mi characters', () => {
    expect(HISTORY_BYTE_LIMIT).toBe(32 * 1024 * 1024);
    expect(new SceneStore(base).historyByteLimit).toBe(HISTORY_BYTE_LIMIT);
  });
});
