/**
 * The Capture panel's edits as pure functions Scene → Scene (tested in Node), and the capture's
 * derived data cached per value: its samples (generated from the seeded spec, or the samples the
 * scene keeps) and every smoother's result with its readouts (core/smoothing `runSmoother`).
 */
import {
  runSmoother,
  type Capture,
  type SmootherOutcome,
  type SmootherSpec,
} from '../../core/smoothing/smoother';
import type { Vec3 } from '../../core/vector';
import { SCENE_LIMITS } from '../limits';
import { memoPerValue } from '../memo';
import type {
  CaptureSmoother,
  CaptureSource,
  CaptureSpec,
  Scene,
  SceneCaptureGenerator,
} from '../scene';
import { captureFitsInLink, importCaptureCsv, type CsvProblem } from './csv-import';
import { generateFromSpec } from './generator-spec';
import { withCapture } from './defaults';
import { DEFAULT_CAPTURE, DEFAULT_GENERATOR, SMOOTHER_COLORS } from './defaults';
import { addPathCurve, type PathCurveResult } from './path-curve';

export {
  DEFAULT_CAPTURE,
  DEFAULT_GENERATOR,
  LECTURE_SMOOTHERS,
  SMOOTHER_COLORS,
  smoothersOf,
  withCapture,
} from './defaults';

/** A new smoother of each method, with the parameters the panel starts from. */
export const SMOOTHER_DEFAULTS: Readonly<Record<SmootherSpec['method'], SmootherSpec>> = {
  'three-point': { method: 'three-point', passes: 1 },
  'five-point-cubic': { method: 'five-point-cubic', ends: 'lecture' },
  'savitzky-golay': { method: 'savitzky-golay', window: 7, order: 3, mode: 'interp' },
  convolution: { method: 'convolution', kernel: { shape: 'gaussian', sigma: 2 }, ends: 'mirror' },
  bspline: { method: 'bspline', controlPoints: 20, order: 4 },
  'one-euro': { method: 'one-euro', minCutoff: 1, beta: 0.5 },
};

const captureOrDefault = (scene: Scene): CaptureSpec => scene.capture ?? DEFAULT_CAPTURE;

/** The generator with some fields changed (switches a kept-samples capture to the generator). */
export function setGenerator(scene: Scene, patch: Partial<SceneCaptureGenerator>): Scene {
  const capture = captureOrDefault(scene);
  const base = capture.source.kind === 'generator' ? capture.source.generator : DEFAULT_GENERATOR;
  return withCapture(scene, {
    ...capture,
    source: { kind: 'generator', generator: { ...base, ...patch } },
  });
}

export type SamplesOutcome =
  | { readonly ok: true; readonly scene: Scene; readonly message: string | null }
  | { readonly ok: false; readonly message: string };

/** Kept samples (a file, a recording) as the capture; refused with a reason over the cap. */
export function setSamples(
  scene: Scene,
  name: string,
  times: readonly number[],
  points: readonly Vec3[],
): SamplesOutcome {
  const cap = SCENE_LIMITS.captureSamples;
  if (times.length === 0) return { ok: false, message: 'no samples to keep' };
  if (times.length > cap) {
    return {
      ok: false,
      message: `${times.length} samples are more than a scene keeps (${cap}); the capture you had is kept`,
    };
  }
  const capture = captureOrDefault(scene);
  const next = withCapture(scene, {
    ...capture,
    source: { kind: 'samples', name: name.slice(0, 200), times, points },
  });
  return { ok: true, scene: next, message: captureFitsInLink(times.length).message };
}

export interface CsvOutcome {
  readonly scene: Scene | null;
  readonly kept: number;
  readonly problems: readonly CsvProblem[];
  /** Why nothing was loaded, or what the user must know (too big for a link). */
  readonly message: string | null;
}

/** A CSV text as the capture: bad rows reported with their lines, the rest kept. */
export function importCsv(scene: Scene, text: string, name: string): CsvOutcome {
  const imported = importCaptureCsv(text);
  const outcome = setSamples(scene, name, imported.times, imported.points);
  return outcome.ok
    ? {
        scene: outcome.scene,
        kept: imported.times.length,
        problems: imported.problems,
        message: outcome.message,
      }
    : { scene: null, kept: 0, problems: imported.problems, message: outcome.message };
}

function updateSmoothers(
  scene: Scene,
  change: (smoothers: readonly CaptureSmoother[]) => readonly CaptureSmoother[],
): Scene {
  const capture = captureOrDefault(scene);
  return withCapture(scene, { ...capture, smoothers: change(capture.smoothers) });
}

/** Adds a smoother with the next free id and an unused colour (at most SCENE_LIMITS.smoothers). */
export function addSmoother(scene: Scene, smoother: SmootherSpec): Scene {
  return updateSmoothers(scene, (list) => {
    if (list.length >= SCENE_LIMITS.smoothers) return list;
    const ids = new Set(list.map((s) => s.id));
    let n = 1;
    while (ids.has(`smoother-${n}`)) n++;
    const used = new Set(list.map((s) => s.color));
    const color = SMOOTHER_COLORS.find((c) => !used.has(c)) ?? SMOOTHER_COLORS[0]!;
    return [...list, { id: `smoother-${n}`, color, smoother }];
  });
}

export const removeSmoother = (scene: Scene, id: string): Scene =>
  updateSmoothers(scene, (list) => (list.length > 1 ? list.filter((s) => s.id !== id) : list));

export const setSmoother = (scene: Scene, id: string, smoother: SmootherSpec): Scene =>
  updateSmoothers(scene, (list) => list.map((s) => (s.id === id ? { ...s, smoother } : s)));

/** The capture's samples: generated (with the truth) or kept. Cached per capture value. */
const dataOfSource = memoPerValue((source: CaptureSource): Capture => {
  if (source.kind === 'samples') {
    return { times: source.times, points: source.points, truth: null };
  }
  const generated = generateFromSpec(source.generator);
  return { times: generated.times, points: generated.points, truth: generated.truth };
});

export const captureData = (capture: CaptureSpec): Capture => dataOfSource(capture.source);

export interface SmootherResult {
  readonly smoother: CaptureSmoother;
  readonly outcome: SmootherOutcome;
}

/** Keyed by the source, which a smoother edit keeps: the other smoothers' results survive it. */
const resultsBySource = memoPerValue(
  (_source: CaptureSource) => new Map<CaptureSmoother, SmootherResult>(),
);

/**
 * Each smoother run on the capture, with its readouts. Cached per smoother value within a
 * capture value, so changing one smoother's parameter reruns only that one. A smoother that
 * cannot run (too few samples for its window) gives its message, not an exception.
 */
export function smootherResults(capture: CaptureSpec): SmootherResult[] {
  const cache = resultsBySource(capture.source);
  const data = captureData(capture);
  return capture.smoothers.map((smoother) => {
    const hit = cache.get(smoother);
    if (hit) return hit;
    let outcome: SmootherOutcome;
    try {
      outcome = runSmoother(smoother.smoother, data);
    } catch (error) {
      outcome = { ok: false, message: error instanceof Error ? error.message : String(error) };
    }
    const result = { smoother, outcome };
    cache.set(smoother, result);
    return result;
  });
}

/** "Use as path": the smoother's output as a Catmull-Rom that the (first) object follows. */
export function useSmoothedAsPath(
  scene: Scene,
  smootherId: string,
  objectId: string | null = null,
): PathCurveResult | null {
  if (!scene.capture) return null;
  const result = smootherResults(scene.capture).find((r) => r.smoother.id === smootherId);
  if (!result || !result.outcome.ok) return null;
  return addPathCurve(scene, result.outcome.smoothing.points, {
    name: `Smoothed capture (${result.smoother.smoother.method})`,
    type: 'catmull-rom',
    objectId,
  });
}
