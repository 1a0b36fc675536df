// The fit tracker (sim/fitting/fit-tracker.ts) with a scripted worker client: which fits go to
// the worker, superseded jobs cancelled, only finished jobs applied, a failed job falls back.
import { describe, expect, it } from 'vitest';
import type { BSplineFit } from '../../../src/core/fitting/bspline-fit';
import { fitOf } from '../../../src/sim/fitting/edits';
import {
  createFitTracker,
  FIT_WORKER_WORK,
  fitWorkOf,
  type FitState,
} from '../../../src/sim/fitting/fit-tracker';
import type { FitSpec } from '../../../src/sim/scene';
import type { HeavyWorkClient, WorkOutcome } from '../../../src/sim/work/client';

const specOf = (m: number, n: number): FitSpec => ({
  samples: Array.from({ length: m }, (_, j) => {
    const x = j / (m - 1);
    return { t: j, p: [Math.cos(3 * x), Math.sin(2 * x), x] as const };
  }),
  order: 4,
  controlPoints: n,
  solver: 'qr',
});

interface ScriptedJob {
  readonly spec: FitSpec['samples'];
  cancelled: boolean;
  progress(fraction: number): void;
  finish(outcome: WorkOutcome<BSplineFit>): void;
}

/** A client whose jobs end when the test says so. */
function scriptedClient(): { client: HeavyWorkClient; jobs: ScriptedJob[] } {
  const jobs: ScriptedJob[] = [];
  const client = {
    fit(samples, _options, onProgress) {
      let resolve!: (outcome: WorkOutcome<BSplineFit>) => void;
      const result = new Promise<WorkOutcome<BSplineFit>>((r) => (resolve = r));
      const job: ScriptedJob = {
        spec: samples,
        cancelled: false,
        progress: (fraction) => onProgress?.(fraction),
        finish: resolve,
      };
      jobs.push(job);
      return {
        result,
        cancel() {
          job.cancelled = true;
          resolve({ ok: false, reason: 'cancelled' });
        },
      };
    },
    curve: () => {
      throw new Error('not used');
    },
    pending: 0,
    workersStarted: 0,
    dispose: () => undefined,
  } satisfies HeavyWorkClient;
  return { client, jobs };
}

const settle = () => new Promise((resolve) => setTimeout(resolve, 0));

describe('fit tracker', () => {
  it('a fit below the threshold is computed here at once, the same value as fitOf', () => {
    const { client, jobs } = scriptedClient();
    const tracker = createFitTracker({ work: client });
    const spec = specOf(200, 20);
    expect(fitWorkOf(spec)).toBeLessThan(FIT_WORKER_WORK);
    const state = tracker.stateOf(spec);
    expect(state).toEqual({ kind: 'ready', spec, fit: fitOf(spec) });
    if (state.kind === 'ready') expect(state.fit).toBe(fitOf(spec));
    expect(jobs).toHaveLength(0);
  });

  it('no fit or no samples is none', () => {
    const tracker = createFitTracker({ work: null });
    expect(tracker.stateOf(null)).toEqual({ kind: 'none' });
    expect(tracker.stateOf({ ...specOf(10, 4), samples: [] })).toEqual({ kind: 'none' });
  });

  it('a large fit goes to the worker once, reports progress, and is ready with the job’s value', async () => {
    const { client, jobs } = scriptedClient();
    const tracker = createFitTracker({ work: client, workerWork: 1000 });
    const spec = specOf(100, 10);
    const heard: FitState[] = [];
    tracker.subscribe((state) => heard.push(state));
    expect(tracker.stateOf(spec)).toEqual({ kind: 'computing', spec, progress: 0 });
    expect(tracker.stateOf(spec)).toEqual({ kind: 'computing', spec, progress: 0 });
    expect(jobs).toHaveLength(1);
    jobs[0]!.progress(0.25);
    expect(tracker.stateOf(spec)).toEqual({ kind: 'computing', spec, progress: 0.25 });
    const value = fitOf(specOf(100, 10)); // equal, not the same object: the worker's copy
    jobs[0]!.finish({ ok: true, value });
    await settle();
    expect(heard).toEqual([
      { kind: 'computing', spec, progress: 0.25 },
      { kind: 'ready', spec, fit: value },
    ]);
    const state = tracker.stateOf(spec);
    expect(state.kind === 'ready' && state.fit).toBe(value);
    expect(tracker.jobsStarted).toBe(1);
  });

  it('an edit supersedes the running job: it is cancelled and its result never shown', async () => {
    const { client, jobs } = scriptedClient();
    const tracker = createFitTracker({ work: client, workerWork: 1000 });
    const first = specOf(100, 10);
    const second = specOf(100, 11);
    const heard: FitState[] = [];
    tracker.subscribe((state) => heard.push(state));
    tracker.stateOf(first);
    tracker.stateOf(second);
    expect(jobs.map((job) => job.cancelled)).toEqual([true, false]);
    jobs[1]!.finish({ ok: true, value: fitOf(second) });
    await settle();
    expect(heard.map((state) => state.kind === 'ready' && state.spec)).toEqual([second]);
    expect(tracker.stateOf(first)).toMatchObject({ kind: 'computing', spec: first });
    expect(tracker.jobsStarted).toBe(3);
  });

  it('a small fit or no fit cancels a running large one', () => {
    const { client, jobs } = scriptedClient();
    const tracker = createFitTracker({ work: client, workerWork: 1000 });
    tracker.stateOf(specOf(100, 10));
    tracker.stateOf(specOf(10, 4));
    tracker.stateOf(specOf(100, 12));
    tracker.stateOf(null);
    expect(jobs.map((job) => job.cancelled)).toEqual([true, true]);
  });

  it('a job that failed (no worker) falls back to the fit on this thread', async () => {
    const { client, jobs } = scriptedClient();
    const tracker = createFitTracker({ work: client, workerWork: 1000 });
    const spec = specOf(100, 10);
    tracker.stateOf(spec);
    jobs[0]!.finish({ ok: false, reason: 'failed', message: 'worker error' });
    await settle();
    expect(tracker.stateOf(spec)).toEqual({ kind: 'ready', spec, fit: fitOf(spec) });
  });
});
