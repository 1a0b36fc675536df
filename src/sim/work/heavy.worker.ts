/**
 * The heavy-work worker: runs one job of protocol.ts at a time, off the main thread, so the view
 * keeps drawing (a "computing…" state instead of a frozen tab). Started by client.ts with
 * `new Worker(new URL('./heavy.worker.ts', import.meta.url), { type: 'module' })`, which Vite
 * builds into its own file (allowed by the page's CSP, worker-src 'self').
 */
import { runCurve, runFit, runSurfacePaths } from './jobs';
import type { WorkRequest, WorkResponse } from './protocol';

interface WorkerScope {
  postMessage(message: WorkResponse, transfer?: Transferable[]): void;
  onmessage: ((event: MessageEvent<WorkRequest>) => void) | null;
}

const scope = self as unknown as WorkerScope;

/** Progress messages at most this often (ms): enough for a smooth bar, few enough to be free. */
const PROGRESS_INTERVAL_MILLISECONDS = 50;

scope.onmessage = (event) => {
  const request = event.data;
  let last = -Infinity;
  const progress = (fraction: number): void => {
    const now = performance.now();
    if (fraction < 1 && now - last < PROGRESS_INTERVAL_MILLISECONDS) return;
    last = now;
    scope.postMessage({ id: request.id, type: 'progress', fraction });
  };
  try {
    if (request.kind === 'fit') {
      const value = runFit(request.samples, request.options, progress);
      scope.postMessage({ id: request.id, type: 'done', value });
    } else if (request.kind === 'surfacePaths') {
      const value = runSurfacePaths(request.spec, progress);
      scope.postMessage({ id: request.id, type: 'done', value });
    } else {
      const value = runCurve(request.spec, request.lineSamples, progress);
      scope.postMessage({ id: request.id, type: 'done', value }, [
        value.linePositions.buffer,
        value.parametersAtEqualArcLength.buffer,
      ]);
    }
  } catch (error) {
    scope.postMessage({
      id: request.id,
      type: 'failed',
      message: error instanceof Error ? error.message : String(error),
    });
  }
};
