// The heavy-work worker in a real Chromium (issue 13, "heavy computation off the main thread"):
// a fit and a curve's arc-length build run in a Web Worker, report progress, can be cancelled,
// and the page's main thread keeps running meanwhile.
import { afterEach, describe, expect, it } from 'vitest';
import { fitBSpline, type TimedSample } from '../../../src/core/fitting/bspline-fit';
import { createCurveSpec } from '../../../src/sim/default-scene';
import { parametrizationOf } from '../../../src/sim/build-curve';
import { createHeavyWorkClient, type HeavyWorkClient } from '../../../src/sim/work/client';
import { runCurve } from '../../../src/sim/work/jobs';

let client: HeavyWorkClient | undefined;
afterEach(() => client?.dispose());

/** m samples of a 3D curve at times 0 … m − 1. */
const samplesOf = (m: number): TimedSample[] =>
  Array.from({ length: m }, (_, j) => {
    const x = j / (m - 1);
    return { t: j, p: [Math.cos(9 * x), Math.sin(7 * x), x] as const };
  });

/**
 * How many 5 ms timer callbacks ran on this thread while `work` was pending, and how long it
 * was pending: a thread blocked by the work would run none until it ended.
 */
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

describe('heavy-work worker', () => {
  it('a fit in the worker equals the fit on this thread, with progress rising to 1', async () => {
    client = createHeavyWorkClient();
    const samples = samplesOf(300);
    const options = { order: 4, controlPoints: 40, solver: 'qr' } as const;
    const progress: number[] = [];
    const outcome = await client.fit(samples, options, (f) => progress.push(f)).result;
    expect(outcome.ok).toBe(true);
    if (!outcome.ok) return;
    const here = fitBSpline(samples, options);
    expect(outcome.value).toEqual(here);
    expect(progress.at(-1)).toBe(1);
    for (let i = 1; i < progress.length; i++) {
      expect(progress[i]!).toBeGreaterThanOrEqual(progress[i - 1]!);
    }
  });

  it('a fit of 2,000 × 400 (over a second of work) leaves this thread free: its timers keep running', async () => {
    client = createHeavyWorkClient();
    const progress: number[] = [];
    const job = client.fit(samplesOf(2000), { order: 4, controlPoints: 400, solver: 'qr' }, (f) =>
      progress.push(f),
    );
    const { ticks, millis } = await ticksWhile(job.result);
    const outcome = await job.result;
    expect(outcome.ok && outcome.value.ok).toBe(true);
    // At least one tick per 50 ms on average (a 5 ms timer; a blocked thread would give ~1).
    expect(ticks).toBeGreaterThan(millis / 50);
    // Progress arrived while it ran (every ≥ 50 ms), not only at the end.
    expect(progress.filter((f) => f > 0 && f < 1).length).toBeGreaterThan(2);
  }, 60_000);

  it('cancel stops a running fit at once, and the next job runs in a fresh worker', async () => {
    client = createHeavyWorkClient();
    const long = client.fit(samplesOf(2000), { order: 4, controlPoints: 500, solver: 'qr' });
    const queued = client.fit(samplesOf(100), { order: 4, controlPoints: 10, solver: 'qr' });
    await new Promise((resolve) => setTimeout(resolve, 100));
    long.cancel();
    expect(await long.result).toEqual({ ok: false, reason: 'cancelled' });
    const next = await queued.result;
    expect(next.ok && next.value.ok).toBe(true);
    expect(client.workersStarted).toBe(2);
    expect(client.pending).toBe(0);
  }, 30_000);

  it('cancelling a waiting job drops it without restarting the worker', async () => {
    client = createHeavyWorkClient();
    const first = client.fit(samplesOf(200), { order: 4, controlPoints: 20, solver: 'qr' });
    const second = client.fit(samplesOf(200), { order: 4, controlPoints: 20, solver: 'qr' });
    second.cancel();
    expect(await second.result).toEqual({ ok: false, reason: 'cancelled' });
    expect((await first.result).ok).toBe(true);
    expect(client.workersStarted).toBe(1);
  });

  it('a curve job: the same length and line as on this thread, arrays transferred', async () => {
    client = createHeavyWorkClient();
    const points = Array.from({ length: 1000 }, (_, i) => {
      const t = (i / 999) * 8 * Math.PI;
      return [4 * Math.cos(t), 0.5 * Math.sin(3 * t), 4 * Math.sin(t)] as const;
    });
    const spec = createCurveSpec({ points, type: 'catmull-rom' });
    const outcome = await client.curve(spec, 4096).result;
    expect(outcome.ok).toBe(true);
    if (!outcome.ok) return;
    const here = runCurve(spec, 4096, () => undefined);
    expect(outcome.value.length).toBe(parametrizationOf(spec).length);
    expect(outcome.value.linePositions).toEqual(here.linePositions);
    expect(outcome.value.parametersAtEqualArcLength).toEqual(here.parametersAtEqualArcLength);
    expect(outcome.value.linePositions.length).toBe(4097 * 3);
  });

  it('a job that throws in the worker resolves as failed with the message', async () => {
    client = createHeavyWorkClient();
    const bad = [{ t: Number.NaN, p: [0, 0, 0] as const }, ...samplesOf(10)];
    const outcome = await client.fit(bad, { order: 4, controlPoints: 5, solver: 'qr' }).result;
    expect(outcome).toMatchObject({ ok: false, reason: 'failed' });
    expect(!outcome.ok && outcome.reason === 'failed' && outcome.message).toMatch(
      /samples\[0\]\.t/,
    );
  });
});
