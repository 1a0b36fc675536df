/**
 * The surface's paths between A and B as the Surface panel and the 3D layer show them, computed
 * in the heavy-work worker (sim/work, job 'surfacePaths') so the tab never freezes: on a loaded
 * 2-core machine the four paths of two hills take 0.3–0.5 s (limits.ts surfaceGrid), over the
 * ~100 ms a main-thread task may take. Mirrors sim/fitting/fit-tracker.ts: each new surface spec
 * supersedes the one before (its job is cancelled; a running job ends with its worker, see
 * client.ts); only a job that finished (`outcome.ok`) gives a result; a job that failed (no
 * worker, a crash) falls back to the calling thread. Results are kept per spec object in
 * edits.ts's cache (scenes are immutable), so undo to a computed spec shows its paths at once,
 * and "use as path" (edits.ts `useSurfacePath`) reads the same finished result.
 */
import type { SurfaceSceneSpec } from '../scene';
import { createHeavyWorkClient, type SurfacePathsWorkClient, type WorkJob } from '../work/client';
import type { SurfacePathsWork } from '../work/protocol';
import {
  cachedSurfacePaths,
  computeSurfacePaths,
  storeSurfacePaths,
  surfaceOf,
  type SurfacePathsOutcome,
} from './edits';

export type SurfacePathsState =
  /** No surface in the scene. */
  | { readonly kind: 'none' }
  /** The paths of `spec` (or why there are none). */
  | {
      readonly kind: 'ready';
      readonly spec: SurfaceSceneSpec;
      readonly outcome: SurfacePathsOutcome;
    }
  /** `spec`'s paths are being computed in the worker; `progress` in [0, 1]. */
  | { readonly kind: 'computing'; readonly spec: SurfaceSceneSpec; readonly progress: number };

export interface SurfacePathsTracker {
  /**
   * The state of `spec`'s paths now: 'ready' when known (or computed here: no worker, or the
   * formula does not parse), else 'computing' while its worker job runs (started now if needed,
   * cancelling a job for any other spec); listeners hear of its progress and its end.
   */
  stateOf(spec: SurfaceSceneSpec | null): SurfacePathsState;
  /** Called on progress and when a job's result arrives (then `stateOf` is 'ready'). */
  subscribe(listener: (state: SurfacePathsState) => void): () => void;
  /** Worker jobs started so far (for tests). */
  readonly jobsStarted: number;
  dispose(): void;
}

export interface SurfacePathsTrackerOptions {
  /** The worker; null computes the paths on the calling thread (Node, no Worker). */
  readonly work: SurfacePathsWorkClient | null;
}

const NONE: SurfacePathsState = { kind: 'none' };

/** The outcome of a finished worker job, with the height field rebuilt here (cached, cheap). */
function outcomeOf(spec: SurfaceSceneSpec, work: SurfacePathsWork): SurfacePathsOutcome {
  const surface = surfaceOf(spec.surface);
  if (!surface.ok) return { ok: false, message: surface.error.message };
  return work.ok
    ? { ok: true, surface: surface.surface, paths: work.paths }
    : { ok: false, message: work.message };
}

export function createSurfacePathsTracker(
  options: SurfacePathsTrackerOptions,
): SurfacePathsTracker {
  const { work } = options;
  const listeners = new Set<(state: SurfacePathsState) => void>();
  let current: {
    readonly spec: SurfaceSceneSpec;
    readonly job: WorkJob<SurfacePathsWork>;
    progress: number;
  } | null = null;
  let jobsStarted = 0;

  const emit = (state: SurfacePathsState): void => {
    for (const listener of [...listeners]) listener(state);
  };
  const cancelCurrent = (): void => {
    const running = current;
    current = null;
    running?.job.cancel();
  };
  const computeHere = (spec: SurfaceSceneSpec): SurfacePathsOutcome => {
    const outcome = computeSurfacePaths(spec);
    storeSurfacePaths(spec, outcome);
    return outcome;
  };

  const start = (spec: SurfaceSceneSpec): void => {
    const job = work!.surfacePaths(spec, (fraction) => {
      if (current?.job !== job || fraction <= current.progress) return;
      current.progress = fraction;
      if (fraction < 1) emit({ kind: 'computing', spec, progress: fraction });
    });
    current = { spec, job, progress: 0 };
    jobsStarted++;
    void job.result.then((outcome) => {
      let paths: SurfacePathsOutcome;
      if (outcome.ok) {
        paths = outcomeOf(spec, outcome.value);
        storeSurfacePaths(spec, paths);
      } else if (outcome.reason === 'failed') paths = computeHere(spec);
      else return; // cancelled: superseded by a newer spec, or disposed
      if (current?.job === job) current = null;
      emit({ kind: 'ready', spec, outcome: paths });
    });
  };

  return {
    stateOf(spec) {
      if (spec === null) {
        cancelCurrent();
        return NONE;
      }
      const known = cachedSurfacePaths(spec);
      if (known !== null) {
        if (current !== null && current.spec !== spec) cancelCurrent();
        return { kind: 'ready', spec, outcome: known };
      }
      // No worker, or a formula that does not parse (nothing to compute): answer here.
      if (work === null || !surfaceOf(spec.surface).ok) {
        cancelCurrent();
        return { kind: 'ready', spec, outcome: computeHere(spec) };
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

let shared: SurfacePathsTracker | null = null;

/**
 * The app's tracker, shared by the Surface panel and the 3D layer (created at first use, with
 * its own heavy-work client where the page has workers, else on the calling thread).
 */
export function sharedSurfacePathsTracker(): SurfacePathsTracker {
  shared ??= createSurfacePathsTracker({
    work: typeof Worker === 'undefined' ? null : createHeavyWorkClient(),
  });
  return shared;
}
