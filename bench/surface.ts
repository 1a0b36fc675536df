/**
 * Surface benchmark: the paths between A = (−2, 1.5) and B = (2, −1.5) over the two-hills preset
 * on [−3, 3]²: plane cut traced at 256 points (with its adaptive-Gauss length), RK4 valley descent
 * towards B with a step of 1/256 of the side, the greedy grid walk towards B on a 256 × 256 grid
 * (targets ≤ 5 ms each), sampling that grid, and the heat-method geodesic on a 128 × 128 mesh
 * (mesh, two banded Cholesky factorizations, trace; no target, the figure is stated). Median
 * of 15 timed calls after 20 warm-ups for the paths (7 after 2 for the grid, 3 after 1 for the geodesic).
 * Writes bench/results/surface.json: rows { method, samples, millis, cpuMillis, target, length }.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  createPresetSurface,
  gridDescent,
  heatGeodesic,
  planeCut,
  sampleGrid,
  steepestDescent,
  TWO_HILLS,
} from '../src/core/surface';
import type { BenchmarkSuite } from './suite';
import { median } from './timing';

const kept: unknown[] = [];

/** Median wall-clock and CPU (process.cpuUsage) milliseconds; see bench/smoothing.ts for why both. */
function time<T>(
  run: () => T,
  warmups: number,
  trials: number,
): { millis: number; cpuMillis: number; result: T } {
  let result = run();
  for (let i = 1; i < warmups; i++) result = run();
  const wall: number[] = [];
  const cpu: number[] = [];
  for (let i = 0; i < trials; i++) {
    const start = performance.now();
    const startCpu = process.cpuUsage();
    result = run();
    const used = process.cpuUsage(startCpu);
    wall.push(performance.now() - start);
    cpu.push((used.user + used.system) / 1000);
    kept[0] = result;
  }
  return { millis: median(wall), cpuMillis: median(cpu), result };
}

export const surfaceSuite: BenchmarkSuite = {
  name: 'surface paths (256 × 256, geodesic 128 × 128)',
  run() {
    const surface = createPresetSurface(TWO_HILLS);
    const a = [-2, 1.5] as const;
    const b = [2, -1.5] as const;
    type Row = {
      method: string;
      samples: number;
      millis: number;
      cpuMillis: number;
      target: number | null;
      length: number | null;
    };
    const rows: Row[] = [];
    const cut = time(() => planeCut(surface, a, b, { samples: 256 }), 20, 15);
    rows.push({
      method: 'plane cut (trace + adaptive Gauss length)',
      samples: 256,
      millis: cut.millis,
      cpuMillis: cut.cpuMillis,
      target: 5,
      length: cut.result.ok ? cut.result.length : null,
    });
    const descent = time(() => steepestDescent(surface, a, { target: b, step: 6 / 256 }), 20, 15);
    rows.push({
      method: 'valley: RK4 descent towards B',
      samples: descent.result.points.length,
      millis: descent.millis,
      cpuMillis: descent.cpuMillis,
      target: 5,
      length: descent.result.length,
    });
    const sampling = time(() => sampleGrid(surface, 256, 256), 2, 7);
    rows.push({
      method: 'sample the 256 × 256 grid',
      samples: 256 * 256,
      millis: sampling.millis,
      cpuMillis: sampling.cpuMillis,
      target: null,
      length: null,
    });
    const grid = sampling.result;
    const walk = time(() => gridDescent(grid, a, b), 20, 15);
    rows.push({
      method: 'valley: greedy grid walk towards B',
      samples: 256 * 256,
      millis: walk.millis,
      cpuMillis: walk.cpuMillis,
      target: 5,
      length: walk.result.length,
    });
    const coarse = sampleGrid(surface, 128, 128);
    const geodesic = time(() => heatGeodesic(surface, coarse, a, b), 1, 3);
    rows.push({
      method: 'geodesic: heat method (mesh, 2 banded Cholesky, trace)',
      samples: 128 * 128,
      millis: geodesic.millis,
      cpuMillis: geodesic.cpuMillis,
      target: null,
      length: geodesic.result.ok ? geodesic.result.length : null,
    });
    console.log('| method | samples | wall ms | CPU ms | target | length |');
    console.log('|---|---:|---:|---:|---:|---:|');
    for (const row of rows) {
      const flag = row.target !== null && row.cpuMillis > row.target ? ' (over)' : '';
      console.log(
        `| ${row.method} | ${row.samples} | ${row.millis.toFixed(2)} | ${row.cpuMillis.toFixed(2)}${flag} | ${row.target ?? ''} | ${row.length?.toFixed(4) ?? ''} |`,
      );
    }
    const out = join(dirname(fileURLToPath(import.meta.url)), 'results', 'surface.json');
    mkdirSync(dirname(out), { recursive: true });
    writeFileSync(out, `${JSON.stringify(rows, null, 2)}\n`);
  },
};
