// The 'surfacePaths' job of the heavy-work worker in a real Chromium: its plain-data result
// equals core/surface surfacePaths on this thread (the plane cut's curve closure left behind),
// the page's timers keep running while it computes, and the tracker applies only the finished
// job of the latest spec.
import { afterEach, describe, expect, it } from 'vitest';
import { createSurface, surfacePaths } from '../../../src/core/surface';
import { SCENE_LIMITS } from '../../../src/sim/limits';
import { DEFAULT_SURFACE } from '../../../src/sim/surface/edits';
import { surfacePathsData } from '../../../src/sim/surface/paths-data';
import {
  createSurfacePathsTracker,
  type SurfacePathsState,
  type SurfacePathsTracker,
} from '../../../src/sim/surface/paths-tracker';
import { createHeavyWorkClient } from '../../../src/sim/work/client';

let client: ReturnType<typeof createHeavyWorkClient> | undefined;
let tracker: SurfacePathsTracker | undefined;
afterEach(() => {
  tracker?.dispose();
  client?.dispose();
});

async function ticksWhile(work: Promise<unknown>): Promise<{ ticks: number; millis: number }> {
  let done = false;
  void work.then(() => (done = true));
  const start = performance.now();
  let ticks = 0;
  while (!done) {
    await new Promise((resolve) => setTimeout(resolve, 5));
    ticks++;
  }
  return { ticks, millis: performance.now() - start };
}

describe('surface paths job', () => {
  it('two hills in the worker: the same four paths as surfacePaths here, timers running meanwhile', async () => {
    client = createHeavyWorkClient();
    const progress: number[] = [];
    const job = client.surfacePaths(DEFAULT_SURFACE, (f) => progress.push(f));
    const { ticks, millis } = await ticksWhile(job.result);
    const outcome = await job.result;
    expect(outcome.ok).toBe(true);
    if (!outcome.ok || !outcome.value.ok) throw new Error('no paths');
    const field = createSurface(DEFAULT_SURFACE.surface);
    if (!field.ok) throw new Error('preset');
    const here = surfacePaths(field.surface, DEFAULT_SURFACE.a, DEFAULT_SURFACE.b, {
      grid: SCENE_LIMITS.surfaceGrid,
    });
    expect(outcome.value.paths).toEqual(surfacePathsData(here));
    expect(here.planeCut.ok && outcome.value.paths.planeCut.ok).toBe(true);
    expect(progress.at(-1)).toBe(1);
    for (let i = 1; i < progress.length; i++) {
      expect(progress[i]!).toBeGreaterThanOrEqual(progress[i - 1]!);
    }
    // A blocked thread would run no 5 ms timer until the job ended.
    expect(ticks).toBeGreaterThan(millis / 50);
  });

  it('the tracker: computing, then ready with the worker’s paths; a superseded spec is cancelled', async () => {
    client = createHeavyWorkClient();
    tracker = createSurfacePathsTracker({ work: client });
    const moved = { ...DEFAULT_SURFACE, a: [-1, 0.5] as const };
    const first = { ...DEFAULT_SURFACE };
    expect(tracker.stateOf(first).kind).toBe('computing');
    const ready = new Promise<SurfacePathsState>((resolve) =>
      tracker!.subscribe((state) => {
        if (state.kind === 'ready') resolve(state);
      }),
    );
    expect(tracker.stateOf(moved).kind).toBe('computing');
    expect(tracker.jobsStarted).toBe(2);
    const state = await ready;
    expect(state.kind === 'ready' && state.spec).toBe(moved);
    expect(tracker.stateOf(moved).kind).toBe('ready');
    // The first spec was cancelled: asking again starts a new job.
    expect(tracker.stateOf(first).kind).toBe('computing');
    expect(tracker.jobsStarted).toBe(3);
  });
});
