/**
 * Smoothing benchmark: every smoother of core/smoothing on one capture of 10⁵ samples (a 3D
 * Lissajous path at 100 Hz with Gaussian noise and spikes, seed 1), milliseconds per call as the
 * median of 15 timed calls after 5 untimed warm-ups, in three forms: channels into kept output
 * arrays (`applySmootherToChannelsInto`, what a panel re-smoothing one capture does), channels
 * with fresh output arrays (`applySmootherToChannels`) and Vec3 tuples (`applySmoother`, which
 * allocates a tuple per sample). Orientations (10⁵ quaternions, Gaussian σ = 2) the same way:
 * `smoothOrientationChannelsInto`, `smoothOrientationChannels`, `smoothOrientations`. Targets
 * (issue 11): ≤ 10 ms for the FIR kernels and the One Euro filter, ≤ 50 ms for the B-spline
 * approximation, checked on both channel forms. Readouts (RMS, response) are not timed:
 * they are computed once per change in the app, not per sample.
 * Writes bench/results/smoothing.json: rows { method, form, samples, millis, cpuMillis, target }.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { fromAxisAngle } from '../src/core/rotation/axis-angle';
import {
  applySmoother,
  applySmootherToChannels,
  applySmootherToChannelsInto,
  channelsOf,
  createChannels,
  createQuaternionChannels,
  quaternionChannelsOf,
  generateCapture,
  kernelWeights,
  smoothOrientationChannels,
  smoothOrientationChannelsInto,
  smoothOrientations,
  type Capture,
  type SmootherSpec,
} from '../src/core/smoothing';
import { radians } from '../src/core/units';
import type { BenchmarkSuite } from './suite';
import { median } from './timing';

const SAMPLES = 100_000;

const CASES: readonly { readonly spec: SmootherSpec; readonly target: number }[] = [
  { spec: { method: 'three-point' }, target: 10 },
  { spec: { method: 'three-point', passes: 4 }, target: 10 },
  { spec: { method: 'five-point-cubic' }, target: 10 },
  { spec: { method: 'savitzky-golay', window: 11, order: 3 }, target: 10 },
  { spec: { method: 'savitzky-golay', window: 11, order: 3, mode: 'mirror' }, target: 10 },
  { spec: { method: 'convolution', kernel: { shape: 'box', halfWidth: 3 } }, target: 10 },
  { spec: { method: 'convolution', kernel: { shape: 'tent', halfWidth: 4 } }, target: 10 },
  { spec: { method: 'convolution', kernel: { shape: 'gaussian', sigma: 2 } }, target: 10 },
  {
    spec: { method: 'convolution', kernel: { shape: 'gaussian', sigma: 2, sampling: 'discrete' } },
    target: 10,
  },
  { spec: { method: 'bspline', controlPoints: 500 }, target: 50 },
  { spec: { method: 'one-euro', minCutoff: 1, beta: 0.05 }, target: 10 },
];

/** Results are kept here so no call can be optimized away. */
const kept: unknown[] = [];

/**
 * Median wall-clock and CPU milliseconds of a call. The CPU time (process.cpuUsage: this
 * process's user + system time) leaves out the time spent waiting for a core, which dominates
 * the wall clock when the 2-core machine is shared (load average 12–20 during these runs).
 */
function time(run: () => unknown): { millis: number; cpuMillis: number } {
  for (let i = 0; i < 5; i++) kept[0] = run();
  const wall: number[] = [];
  const cpu: number[] = [];
  for (let i = 0; i < 15; i++) {
    const start = performance.now();
    const startCpu = process.cpuUsage();
    kept[0] = run();
    const used = process.cpuUsage(startCpu);
    wall.push(performance.now() - start);
    cpu.push((used.user + used.system) / 1000);
  }
  return { millis: median(wall), cpuMillis: median(cpu) };
}

export const smoothingSuite: BenchmarkSuite = {
  name: 'smoothing (10⁵ samples)',
  run() {
    const generated = generateCapture({
      path: (t) => [Math.sin(0.3 * t), 0.5 * Math.sin(0.2 * t), Math.sin(0.2 * t + 0.7)],
      rate: 100,
      duration: (SAMPLES - 1) / 100,
      noiseSigma: 0.01,
      spikes: { probability: 0.01, magnitude: 0.2 },
      seed: 1,
    });
    const capture: Capture = { times: generated.times, points: generated.points };
    const channels = channelsOf(capture.points);
    const times = Float64Array.from(capture.times);
    type Row = {
      method: string;
      form: string;
      samples: number;
      millis: number;
      cpuMillis: number;
      target: number | null;
    };
    const rows: Row[] = [];
    const out = createChannels(capture.points.length);
    for (const { spec, target } of CASES) {
      let name: string = spec.method;
      const into = time(() => applySmootherToChannelsInto(out, spec, times, channels));
      const fast = time(() => {
        const result = applySmootherToChannels(spec, times, channels);
        if (typeof result !== 'string') name = result.method;
        return result;
      });
      rows.push({
        method: name,
        form: 'channels, out given',
        samples: capture.points.length,
        ...into,
        target,
      });
      rows.push({
        method: name,
        form: 'channels',
        samples: capture.points.length,
        ...fast,
        target,
      });
      const tuples = time(() => applySmoother(spec, capture));
      rows.push({
        method: name,
        form: 'Vec3[]',
        samples: capture.points.length,
        ...tuples,
        target: null,
      });
    }
    const orientations = generated.times.map((t) => fromAxisAngle([0.3, 1, 0.2], radians(0.5 * t)));
    const weights = kernelWeights({ shape: 'gaussian', sigma: 2 });
    const orientationChannels = quaternionChannelsOf(orientations);
    const orientationOut = createQuaternionChannels(orientations.length);
    const orientationRow = (form: string, target: number | null, run: () => unknown): Row => ({
      method: 'orientations: align, Gaussian σ = 2, renormalize',
      form,
      samples: orientations.length,
      ...time(run),
      target,
    });
    rows.push(
      orientationRow('channels, out given', 10, () =>
        smoothOrientationChannelsInto(orientationOut, orientationChannels, weights),
      ),
      orientationRow('channels', 10, () => smoothOrientationChannels(orientationChannels, weights)),
      orientationRow('Quaternion[]', null, () => smoothOrientations(orientations, weights)),
    );
    console.log('| method | form | samples | wall ms | CPU ms | target |');
    console.log('|---|---|---:|---:|---:|---:|');
    for (const row of rows) {
      const flag = row.target !== null && row.cpuMillis > row.target ? ' (over)' : '';
      console.log(
        `| ${row.method} | ${row.form} | ${row.samples} | ${row.millis.toFixed(2)} | ${row.cpuMillis.toFixed(2)}${flag} | ${row.target ?? ''} |`,
      );
    }
    const file = join(dirname(fileURLToPath(import.meta.url)), 'results', 'smoothing.json');
    mkdirSync(dirname(file), { recursive: true });
    writeFileSync(file, `${JSON.stringify(rows, null, 2)}\n`);
  },
};
