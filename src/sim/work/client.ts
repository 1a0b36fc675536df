/**
 * The main thread's side of the heavy-work worker (heavy.worker.ts): start a job, follow its
 * progress, cancel it. Jobs run one at a time in one worker, in the order asked; a cancelled job
 * that is waiting is dropped, and a cancelled job that is running ends with its worker
 * (terminate — a computing worker reads no messages), after which a fresh worker takes the jobs
 * still waiting. A job's promise never rejects: it resolves to a WorkOutcome.
 *
 * Use: `const work = createHeavyWorkClient();` once; for each edit that needs a fit,
 * `current?.cancel(); current = work.fit(samples, options, (f) => showProgress(f));` then
 * `const outcome = await current.result` and apply it only if `outcome.ok` (a superseded job
 * resolves `{ ok: false, reason: 'cancelled' }`).
 */
import type { BSplineFit, TimedSample } from '../../core/fitting/bspline-fit';
import type { CurveSpec, SurfaceSceneSpec } from '../scene';
import type {
  CurveWork,
  FitJobOptions,
  SurfacePathsWork,
  WorkRequest,
  WorkResponse,
} from './protocol';

export type WorkOutcome<T> =
  | { readonly ok: true; readonly value: T }
  | { readonly ok: false; readonly reason: 'cancelled' }
  | { readonly ok: false; readonly reason: 'failed'; readonly message: string };

export interface WorkJob<T> {
  readonly result: Promise<WorkOutcome<T>>;
  /** Stop the job (a no-op once it has finished); its result becomes 'cancelled'. */
  cancel(): void;
}

export interface HeavyWorkClient {
  fit(
    samples: readonly TimedSample[],
    options: FitJobOptions,
    onProgress?: (fraction: number) => void,
  ): WorkJob<BSplineFit>;
  /** The curve's arc-length table length and `lineSamples` + 1 line points and u(s) values. */
  curve(
    spec: CurveSpec,
    lineSamples: number,
    onProgress?: (fraction: number) => void,
  ): WorkJob<CurveWork>;
  /** Jobs waiting or running. */
  readonly pending: number;
  /** Workers started so far (1 + one per cancelled running job): for tests. */
  readonly workersStarted: number;
  dispose(): void;
}

/**
 * The 'surfacePaths' job, apart from HeavyWorkClient so that stand-ins written for the fit and
 * curve jobs stay complete; createHeavyWorkClient gives both.
 */
export interface SurfacePathsWorkClient {
  /** The surface's four paths between A and B, as plain data (protocol.ts SurfacePathsWork). */
  surfacePaths(
    spec: SurfaceSceneSpec,
    onProgress?: (fraction: number) => void,
  ): WorkJob<SurfacePathsWork>;
}

/** The app's worker. Vite recognises this exact form and builds the worker as its own file. */
export const startHeavyWorker = (): Worker =>
  new Worker(new URL('./heavy.worker.ts', import.meta.url), { type: 'module', name: 'heavy-work' });

type DistributiveOmit<T, K extends PropertyKey> = T extends unknown ? Omit<T, K> : never;

interface Pending {
  readonly request: WorkRequest;
  readonly onProgress: ((fraction: number) => void) | undefined;
  readonly settle: (outcome: WorkOutcome<unknown>) => void;
}

export function createHeavyWorkClient(
  startWorker: () => Worker = startHeavyWorker,
): HeavyWorkClient & SurfacePathsWorkClient {
  let worker: Worker | null = null;
  let workersStarted = 0;
  let nextId = 1;
  const queue: Pending[] = [];
  let running: Pending | null = null;
  let disposed = false;

  const ensureWorker = (): Worker => {
    if (worker !== null) return worker;
    const started = startWorker();
    workersStarted++;
    started.onmessage = (event: MessageEvent<WorkResponse>) => {
      const message = event.data;
      if (running === null || message.id !== running.request.id) return;
      if (message.type === 'progress') {
        running.onProgress?.(message.fraction);
        return;
      }
      const finished = running;
      running = null;
      finished.settle(
        message.type === 'done'
          ? { ok: true, value: message.value }
          : { ok: false, reason: 'failed', message: message.message },
      );
      next();
    };
    started.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      const finished = running;
      running = null;
      stopWorker();
      finished?.settle({ ok: false, reason: 'failed', message: event.message || 'worker error' });
      next();
    };
    worker = started;
    return started;
  };

  const stopWorker = (): void => {
    worker?.terminate();
    worker = null;
  };

  const next = (): void => {
    if (disposed || running !== null) return;
    const job = queue.shift();
    if (job === undefined) return;
    running = job;
    ensureWorker().postMessage(job.request);
  };

  function start<T>(
    request: DistributiveOmit<WorkRequest, 'id'>,
    onProgress: ((fraction: number) => void) | undefined,
  ): WorkJob<T> {
    let settle!: (outcome: WorkOutcome<T>) => void;
    let settled = false;
    const result = new Promise<WorkOutcome<T>>((resolve) => {
      settle = (outcome) => {
        if (settled) return;
        settled = true;
        resolve(outcome);
      };
    });
    const job: Pending = {
      request: { ...request, id: nextId++ } as WorkRequest,
      onProgress,
      settle: settle as (outcome: WorkOutcome<unknown>) => void,
    };
    if (disposed) settle({ ok: false, reason: 'cancelled' });
    else {
      queue.push(job);
      next();
    }
    return {
      result,
      cancel() {
        if (settled) return;
        const waiting = queue.indexOf(job);
        if (waiting >= 0) queue.splice(waiting, 1);
        if (running === job) {
          running = null;
          stopWorker();
        }
        settle({ ok: false, reason: 'cancelled' });
        next();
      },
    };
  }

  return {
    fit: (samples, options, onProgress) =>
      start<BSplineFit>({ kind: 'fit', samples, options }, onProgress),
    curve: (spec, lineSamples, onProgress) =>
      start<CurveWork>({ kind: 'curve', spec, lineSamples }, onProgress),
    surfacePaths: (spec, onProgress) =>
      start<SurfacePathsWork>({ kind: 'surfacePaths', spec }, onProgress),
    get pending() {
      return queue.length + (running === null ? 0 : 1);
    },
    get workersStarted() {
      return workersStarted;
    },
    dispose() {
      disposed = true;
      const all = running === null ? queue.splice(0) : [running, ...queue.splice(0)];
      running = null;
      stopWorker();
      for (const job of all) job.settle({ ok: false, reason: 'cancelled' });
    },
  };
}
