import { describe, expect, it } from 'vitest';
import { computeSurfacePaths, DEFAULT_SURFACE } from '../../../src/sim/surface/edits';
import { createSurfacePathsTracker } from '../../../src/sim/surface/paths-tracker';
import type { SurfacePathsWorkClient, WorkOutcome } from '../../../src/sim/work/client';
import type { SurfacePathsWork } from '../../../src/sim/work/protocol';
import { runSurfacePaths } from '../../../src/sim/work/jobs';
import type { SurfaceSceneSpec } from '../../../src/sim/scene';

/** A stand-in worker: jobs settle when the test says, and record their cancels. */
function fakeWork() {
  const jobs: {
    spec: SurfaceSceneSpec;
    settle: (outcome: WorkOutcome<SurfacePathsWork>) => void;
    cancelled: boolean;
  }[] = [];
  const work: SurfacePathsWorkClient = {
    surfacePaths(spec) {
      let settle!: (outcome: WorkOutcome<SurfacePathsWork>) => void;
      const result = new Promise<WorkOutcome<SurfacePathsWork>>((resolve) => (settle = resolve));
      const entry = { spec, settle, cancelled: false };
      jobs.push(entry);
      return {
        result,
        cancel() {
          entry.cancelled = true;
          settle({ ok: false, reason: 'cancelled' });
        },
      };
    },
  };
  return { work, jobs };
}

const flush = () => new Promise((resolve) => setTimeout(resolve, 0));

describe('surface paths tracker', () => {
  it('a new spec cancels the superseded job; only the finished job of the latest is applied', async () => {
    const { work, jobs } = fakeWork();
    const tracker = createSurfacePathsTracker({ work });
    const heard: string[] = [];
    tracker.subscribe((s) => heard.push(s.kind));
    const first = { ...DEFAULT_SURFACE };
    const second = { ...DEFAULT_SURFACE, b: [1.2, -0.4] as const };
    expect(tracker.stateOf(first).kind).toBe('computing');
    expect(tracker.stateOf(second).kind).toBe('computing');
    expect(jobs.map((j) => j.cancelled)).toEqual([true, false]);
    jobs[1]!.settle({ ok: true, value: runSurfacePaths(second, () => {}) });
    await flush();
    expect(heard).toEqual(['ready']);
    const state = tracker.stateOf(second);
    expect(state.kind).toBe('ready');
    if (state.kind !== 'ready' || !state.outcome.ok) throw new Error('not ready');
    const here = computeSurfacePaths(second);
    if (!here.ok) throw new Error(here.message);
    expect(state.outcome.paths).toEqual(here.paths);
    expect(tracker.jobsStarted).toBe(2);
  });

  it('a failed job falls back to the calling thread with the same paths', async () => {
    const { work, jobs } = fakeWork();
    const tracker = createSurfacePathsTracker({ work });
    const spec = { ...DEFAULT_SURFACE, a: [-1.4, 0.2] as const };
    tracker.stateOf(spec);
    jobs[0]!.settle({ ok: false, reason: 'failed', message: 'worker crashed' });
    await flush();
    const state = tracker.stateOf(spec);
    if (state.kind !== 'ready' || !state.outcome.ok) throw new Error('not ready');
    const here = computeSurfacePaths(spec);
    if (!here.ok) throw new Error(here.message);
    expect(state.outcome.paths).toEqual(here.paths);
  });

  it('a formula that does not parse is answered at once without a job', () => {
    const { work, jobs } = fakeWork();
    const tracker = createSurfacePathsTracker({ work });
    const state = tracker.stateOf({
      ...DEFAULT_SURFACE,
      surface: { kind: 'expression', text: 'x +* z' },
    });
    expect(state.kind === 'ready' && state.outcome.ok).toBe(false);
    expect(jobs).toHaveLength(0);
  });

  it('no worker: the paths are computed on the calling thread, ready at once', () => {
    const tracker = createSurfacePathsTracker({ work: null });
    const state = tracker.stateOf({ ...DEFAULT_SURFACE });
    expect(state.kind === 'ready' && state.outcome.ok).toBe(true);
  });
});
