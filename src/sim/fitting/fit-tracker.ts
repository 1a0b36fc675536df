/**
 * The fit of the scene's FitSpec as the view and the fitting panel show it, computed where it
 * keeps the page responsive (issue 13, "heavy computation off the main thread"): a small fit on
 * the calling thread at once (`fitOf`, shared cache), a large one in the heavy-work worker
 * (sim/work) with progress, while the caller shows a "computing…" state and keeps rendering.
 *
 * Large means `fitWorkOf(spec)` = samples × controlPoints² ≥ FIT_WORKER_WORK, the measure the
 * scene's cap uses (limits.ts `fitWork`). Each new spec supersedes the one before: its job is
 * cancelled (a running job ends with its worker, see client.ts), and only a job that finished
 * (`outcome.ok`) gives a result. A job that failed (no worker, a crash) falls back to the calling
 * thread, which the caps keep under ~0.2 s. Results are kept per spec object (scenes are
 * immutable), so undo to a fitted spec shows its fit at once.
 */
import type { BSplineFit } from '../../core/fitting/bspline-fit';
import type { FitSpec } from '../scene';
import type { HeavyWorkClient, WorkJob } from '../work/client';
import { fitOf } from './edits';

/**
 * samples × controlPoints² from which a fit goes to the worker: 1.5·10⁷. Measured (Node, the
 * dense QR plus the condition estimate): ~4–6 ns per unit on an idle core (the limits.ts notes:
 * 3·10⁷ in 120–170 ms), so ~60–90 ms here; on the loaded 2-core machine 750 × 200 (3·10⁷) took
 * 88 ms of CPU and 130–165 ms of wall time. Below it a refit on the main thread stays well inside
 * one 100 ms task; above it the worker's round trip (a few ms, plus a worker start once) is small
 * next to the fit.
 */
export const FIT_WORKER_WORK = 1.5e7;

/** The cost measure of a fit: samples × controlPoints² (the QR's m·n² term). */
export const fitWorkOf = (spec: FitSpec): number =>
  spec.samples.length * spec.controlPoints * spec.controlPoints;

export type FitState =
  /** No fit in the scene, or no samples yet. */
  | { readonly kind: 'none' }
  /** The fit of `spec` (which may itself be a failure the panel explains). */
  | { readonly kind: 'ready'; readonly spec: FitSpec; readonly fit: BSplineFit }
  /** `spec`'s fit is being computed in the worker; `progress` in [0, 1]. */
  | { readonly kind: 'computing'; readonly spec: FitSpec; readonly progress: number };

export interface FitTracker {
  /**
   * The state of `spec`'s fit now. A small fit is computed here and 'ready'; a large one starts
   * (or continues) its worker job, cancelling a job for any other spec, and is 'computing'
   * until the job ends; listeners hear of its progress and its end.
   */
  stateOf(spec: FitSpec | null): FitState;
  /** Called on progress and when a job's result arrives (then `stateOf` is 'ready'). */
  subscribe(listener: (state: FitState) => void): () => void;
  /** Worker jobs started so far (for tests). */
  readonly jobsStarted: number;
  dispose(): void;
}

export interface FitTrackerOptions {
  /** The worker; null computes every fit on the calling thread (Node, no Worker). */
  readonly work: HeavyWorkClient | null;
  /** Override FIT_WORKER_WORK (tests). */
  readonly workerWork?: number;
}

const NONE: FitState = { kind: 'none' };

export function createFitTracker(options: FitTrackerOptions): FitTracker {
  const { work } = options;
  const workerWork = options.workerWork ?? FIT_WORKER_WORK;
  const finished = new WeakMap<FitSpec, BSplineFit>();
  const listeners = new Set<(state: FitState) => void>();
  let current: {
    readonly spec: FitSpec;
    readonly job: WorkJob<BSplineFit>;
    progress: number;
  } | null = null;
  let jobsStarted = 0;

  const emit = (state: FitState): void => {
    for (const listener of listeners) listener(state);
  };
  const cancelCurrent = (): void => {
    const running = current;
    current = null;
    running?.job.cancel();
  };

  const start = (spec: FitSpec): void => {
    const job = work!.fit(
      spec.samples,
      { order: spec.order, controlPoints: spec.controlPoints, solver: spec.solver },
      (fraction) => {
        if (current?.job !== job || fraction <= current.progress) return;
        current.progress = fraction;
        if (fraction < 1) emit({ kind: 'computing', spec, progress: fraction });
      },
    );
    current = { spec, job, progress: 0 };
    jobsStarted++;
    void job.result.then((outcome) => {
      if (outcome.ok) finished.set(spec, outcome.value);
      else if (outcome.reason === 'failed') finished.set(spec, fitOf(spec));
      else return; // cancelled: superseded by a newer spec, or disposed
      if (current?.job === job) current = null;
      emit({ kind: 'ready', spec, fit: finished.get(spec)! });
    });
  };

  return {
    stateOf(spec) {
      if (spec === null || spec.samples.length === 0) {
        cancelCurrent();
        return NONE;
      }
      const known = finished.get(spec);
      if (known !== undefined) {
        if (current !== null && current.spec !== spec) cancelCurrent();
        return { kind: 'ready', spec, fit: known };
      }
      if (work === null || fitWorkOf(spec) < workerWork) {
        if (current !== null) cancelCurrent();
        return { kind: 'ready', spec, fit: fitOf(spec) };
      }
      if (current?.spec !== spec) {
        cancelCurrent();
        start(spec);
      }
      return { kind: 'computing', spec, progress: current!.progress };
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    get jobsStarted() {
      return jobsStarted;
    },
    dispose() {
      listeners.clear();
      cancelCurrent();
    },
  };
}
