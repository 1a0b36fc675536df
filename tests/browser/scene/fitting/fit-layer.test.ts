// The fit layer with the heavy-work worker in a real Chromium: a large fit is computed off the
// main thread (timers and animation frames keep running, the layer says it is computing and
// draws the samples), and what it then draws is the main thread's fit of the same spec.
import { afterEach, describe, expect, it } from 'vitest';
import { createFitLayer } from '../../../../src/scene/fitting/fit-layer';
import { defaultScene } from '../../../../src/sim/default-scene';
import { fitOf } from '../../../../src/sim/fitting/edits';
import {
  createFitTracker,
  FIT_WORKER_WORK,
  fitWorkOf,
  type FitTracker,
} from '../../../../src/sim/fitting/fit-tracker';
import type { FitSpec, Scene } from '../../../../src/sim/scene';
import { SCENE_LIMITS } from '../../../../src/sim/schema';
import { createHeavyWorkClient, type HeavyWorkClient } from '../../../../src/sim/work/client';

let client: HeavyWorkClient | undefined;
let tracker: FitTracker | undefined;
afterEach(() => {
  tracker?.dispose();
  client?.dispose();
});

const specOf = (m: number, n: number, phase = 0): FitSpec => ({
  samples: Array.from({ length: m }, (_, j) => {
    const x = j / (m - 1);
    return { t: j, p: [Math.cos(9 * x + phase), Math.sin(7 * x), x] as const };
  }),
  order: 4,
  controlPoints: n,
  solver: 'qr',
});
const withFit = (fit: FitSpec): Scene => ({ ...defaultScene(), fit });
const context = { selectedObjectId: null, selectedCurveId: null };

/** Resolves with the tracker's next 'ready' state. */
const nextReady = (fits: FitTracker): Promise<void> =>
  new Promise((resolve) => {
    const stop = fits.subscribe((state) => {
      if (state.kind !== 'ready') return;
      stop();
      resolve();
    });
  });

/** Timer callbacks (5 ms) and animation frames that ran while `work` was pending. */
async function liveWhile(work: Promise<unknown>) {
  let done = false;
  void work.then(() => (done = true));
  let frames = 0;
  const frame = (): void => {
    frames++;
    if (!done) requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
  const start = performance.now();
  let ticks = 0;
  while (!done) {
    await new Promise((resolve) => setTimeout(resolve, 5));
    ticks++;
  }
  return { ticks, frames, millis: performance.now() - start };
}

describe('fit layer with the worker', () => {
  it('the largest fit the caps allow runs off the main thread and draws the main thread’s fit', async () => {
    client = createHeavyWorkClient();
    tracker = createFitTracker({ work: client });
    const layer = createFitLayer(tracker);
    const m = SCENE_LIMITS.fitSamples;
    const n = Math.floor(Math.sqrt(SCENE_LIMITS.fitWork / m));
    const spec = specOf(m, n);
    expect(fitWorkOf(spec)).toBeGreaterThanOrEqual(FIT_WORKER_WORK);
    const scene = withFit(spec);
    const ready = nextReady(tracker);
    const before = performance.now();
    layer.update(scene, 0, context);
    // The update only posts the job: far less than the fit itself.
    expect(performance.now() - before).toBeLessThan(50);
    expect(layer.computing()).toBe(true);
    expect(layer.state()).toMatchObject({ curve: [], controlPoints: [] });
    expect(layer.state().samples).toHaveLength(m);
    const { ticks, frames, millis } = await liveWhile(ready);
    // A blocked thread would run about one of each in the whole time.
    expect(ticks).toBeGreaterThan(millis / 50);
    expect(frames).toBeGreaterThan(2);
    layer.update(scene, 0, context);
    const drawn = layer.state();
    expect(layer.computing()).toBe(false);
    const here = fitOf(spec);
    expect(here.ok).toBe(true);
    if (!here.ok) return;
    expect(drawn.controlPoints).toEqual(here.controlPoints);
    expect(drawn.curve).toHaveLength(401);
    layer.dispose();
  }, 60_000);

  it('an edit while a fit computes cancels it; only the newest spec’s fit is drawn', async () => {
    client = createHeavyWorkClient();
    tracker = createFitTracker({ work: client, workerWork: 1 });
    const layer = createFitLayer(tracker);
    const first = specOf(1000, 150);
    const second = specOf(300, 30, 0.5);
    layer.update(withFit(first), 0, context);
    const ready = nextReady(tracker);
    layer.update(withFit(second), 0, context);
    await ready;
    layer.update(withFit(second), 0, context);
    const here = fitOf(second);
    expect(here.ok && layer.state().controlPoints).toEqual(here.ok && here.controlPoints);
    expect(tracker.jobsStarted).toBe(2);
    expect(client.workersStarted).toBe(2); // the first job's worker was ended mid-fit
    layer.dispose();
  }, 60_000);

  it('a small fit is drawn in the same update, without the worker', () => {
    client = createHeavyWorkClient();
    tracker = createFitTracker({ work: client });
    const layer = createFitLayer(tracker);
    const spec = specOf(50, 8);
    layer.update(withFit(spec), 0, context);
    const here = fitOf(spec);
    expect(layer.computing()).toBe(false);
    expect(here.ok && layer.state().controlPoints).toEqual(here.ok && here.controlPoints);
    expect(tracker.jobsStarted).toBe(0);
    layer.dispose();
  });
});
