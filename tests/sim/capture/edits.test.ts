import { describe, expect, it } from 'vitest';
import { decodeScene, encodeScene } from '../../../src/sim/sharing/codec';
import {
  addSmoother,
  captureData,
  DEFAULT_CAPTURE,
  importCsv,
  removeSmoother,
  setGenerator,
  setSamples,
  setSmoother,
  smootherResults,
  useSmoothedAsPath,
  withCapture,
} from '../../../src/sim/capture/edits';
import { resampleAlong } from '../../../src/sim/capture/path-curve';
import { defaultScene } from '../../../src/sim/default-scene';
import { SCENE_LIMITS, validateScene } from '../../../src/sim/schema';
import type { Scene } from '../../../src/sim/scene';

const base = (): Scene => withCapture(defaultScene(), DEFAULT_CAPTURE);

describe('capture edits', () => {
  it('the default capture passes the schema and its generator gives 241 samples', () => {
    expect(validateScene(base()).ok).toBe(true);
    expect(captureData(DEFAULT_CAPTURE).points).toHaveLength(8 * 30 + 1);
  });

  it('a capture link reproduces its generated samples exactly', async () => {
    const scene = setGenerator(base(), { seed: 77, noiseSigma: 0.05 });
    const decoded = await decodeScene(await encodeScene(scene));
    expect(decoded.ok).toBe(true);
    if (!decoded.ok) return;
    const again = captureData(decoded.scene.capture!);
    expect(again.points).toEqual(captureData(scene.capture!).points);
    expect(again.times).toEqual(captureData(scene.capture!).times);
  });

  it('imported samples travel in the link bit for bit', async () => {
    const csv = 't,x,y,z\n0,0.1,0.2,0.30000000000000004\n0.5,1e-17,2,3\n1,4,5,6\n';
    const outcome = importCsv(base(), csv, 'file.csv');
    expect(outcome.kept).toBe(3);
    const decoded = await decodeScene(await encodeScene(outcome.scene!));
    expect(decoded.ok && decoded.scene.capture!.source).toEqual(outcome.scene!.capture!.source);
  });

  it('a CSV with two bad rows keeps the rest and names lines 3 and 5', () => {
    const csv = 't,x,y,z\n0,0,0,0\n0.1,abc,0,0\n0.2,1,0,0\n0.3,1\n0.4,2,0,0\n';
    const outcome = importCsv(base(), csv, 'bad.csv');
    expect(outcome.kept).toBe(3);
    expect(outcome.problems.map((p) => p.line)).toEqual([3, 5]);
    expect(validateScene(outcome.scene!).ok).toBe(true);
  });

  it('a CSV with no good row leaves the scene alone (nothing the user had is lost)', () => {
    const outcome = importCsv(base(), 'x\nabc\n', 'empty.csv');
    expect(outcome.scene).toBeNull();
    expect(outcome.message).toMatch(/no samples/);
  });

  it('samples over the scene cap are refused with the count; over the link cap kept with a message', () => {
    const times = (n: number) => Array.from({ length: n }, (_, i) => i / 30);
    const points = (n: number) => times(n).map((t) => [t, 0, 0] as const);
    const over = setSamples(base(), 'big', times(2001), points(2001));
    expect(over.ok).toBe(false);
    expect(!over.ok && over.message).toMatch(/2001 samples.*\(2000\)/);
    const between = setSamples(base(), 'mid', times(1500), points(1500));
    expect(between.ok && between.message).toMatch(/1500 samples .* download/);
    expect(between.ok && validateScene(between.scene).ok).toBe(true);
  });

  it('adds smoothers up to the cap with distinct colours, never removes the last', () => {
    let scene = base();
    for (let i = 0; i < 10; i++) scene = addSmoother(scene, { method: 'three-point' });
    const smoothers = scene.capture!.smoothers;
    expect(smoothers).toHaveLength(SCENE_LIMITS.smoothers);
    expect(new Set(smoothers.map((s) => s.color)).size).toBe(SCENE_LIMITS.smoothers);
    for (const s of smoothers) scene = removeSmoother(scene, s.id);
    expect(scene.capture!.smoothers).toHaveLength(1);
  });

  it('changing one smoother reruns only that one (the others are the cached results)', () => {
    const scene = base();
    const before = smootherResults(scene.capture!);
    const changed = setSmoother(scene, 'smoother-1', { method: 'three-point', passes: 3 });
    const after = smootherResults(changed.capture!);
    expect(after[1]).toBe(before[1]);
    expect(after[0]).not.toBe(before[0]);
  });

  it('three-point beats the raw samples against the truth on the lecture example', () => {
    const [three] = smootherResults(DEFAULT_CAPTURE);
    expect(three!.outcome.ok).toBe(true);
    if (!three!.outcome.ok) return;
    expect(three!.outcome.report.noiseGain).toBeCloseTo(6 / 16, 12);
  });

  it('use as path adds a 64-point Catmull-Rom that the first object follows', () => {
    const result = useSmoothedAsPath(base(), 'smoother-3')!;
    const curve = result.scene.curves.find((c) => c.id === result.curveId)!;
    expect(curve.type).toBe('catmull-rom');
    expect(curve.points).toHaveLength(64);
    expect(result.scene.objects[0]!.curveId).toBe(result.curveId);
    expect(validateScene(result.scene).ok).toBe(true);
  });
});

describe('resampleAlong', () => {
  it('puts points at equal length along an L-shaped polyline', () => {
    const out = resampleAlong(
      [
        [0, 0, 0],
        [2, 0, 0],
        [2, 2, 0],
      ],
      5,
    );
    expect(out).toEqual([
      [0, 0, 0],
      [1, 0, 0],
      [2, 0, 0],
      [2, 1, 0],
      [2, 2, 0],
    ]);
  });

  it('returns a single repeated point unchanged', () => {
    expect(
      resampleAlong(
        [
          [1, 1, 1],
          [1, 1, 1],
        ],
        8,
      ),
    ).toEqual([
      [1, 1, 1],
      [1, 1, 1],
    ]);
  });
});
