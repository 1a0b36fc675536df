/**
 * Inbetweening and motion-script benchmark (issue 12): the three targets, median of timed runs
 * after a warm-up, in milliseconds.
 *
 * - resample + align two closed shapes of 1,000 points each (a 1,000-vertex wavy circle and a
 *   star of 500 tips, both resampled by arc length to 1,000 points, then the FFT least-squares
 *   alignment over 1,000 offsets × 2 windings): target ≤ 5 ms;
 * - 60 inbetweens of a Reeves network with 8 moving points (each with a curved path and its own
 *   ease; the network built once, its build timed separately): target ≤ 10 ms;
 * - compile a 200-line script (8 actors in parallel, follows with eases and phases, turns, an
 *   animated turn, relative timing), after COMPILE_WARMUPS untimed compiles, wall clock and CPU:
 *   target ≤ 20 ms (parse, timing, speed keys, orientation keys, validation of the scene).
 *
 * Writes bench/results/inbetween.json.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  alignClosedShapes,
  createReevesNetwork,
  measureShape,
  resampleByArcLength,
  type KeyShape,
  type MovingPoint,
  type Point2,
} from '../src/core/inbetween';
import { easeParabolic } from '../src/core/speed/ease-parabolic';
import { easeSine } from '../src/core/speed/ease-sine';
import { constantSpeed } from '../src/core/speed/constant-speed';
import { createCurveSpec, createObject, createScene } from '../src/sim/default-scene';
import { compileScript } from '../src/sim/script';
import type { BenchmarkSuite } from './suite';
import { median, sink } from './timing';

const wavyCircle = (n: number): Point2[] =>
  Array.from({ length: n }, (_, i) => {
    const a = (2 * Math.PI * i) / n;
    const r = 1 + 0.1 * Math.sin(7 * a);
    return [r * Math.cos(a), r * Math.sin(a)] as const;
  });

const star = (tips: number): Point2[] =>
  Array.from({ length: 2 * tips }, (_, i) => {
    const a = (Math.PI * i) / tips + 0.3;
    const r = i % 2 === 0 ? 1.4 : 0.9;
    return [r * Math.cos(a), r * Math.sin(a)] as const;
  });

const closed = (points: readonly Point2[]): KeyShape => ({
  kind: 'polyline',
  points,
  closed: true,
});

function timeRuns(run: () => void, runs: number): number[] {
  run(); // warm-up
  run();
  const out: number[] = [];
  for (let k = 0; k < runs; k++) {
    const start = performance.now();
    run();
    out.push(performance.now() - start);
  }
  return out;
}

/**
 * Compiles warmed up before timing: the compiler runs a few hundred small functions (parser,
 * analysis, schema), and its first ~20 calls run before V8 has optimized them (2 warm-ups gave
 * 17-23 ms CPU a compile, 30 gave 5-7 ms). The target is the cost of a compile as the editor
 * pays it while the user types, so the timed runs come after COMPILE_WARMUPS.
 */
const COMPILE_WARMUPS = 20;

/** Wall-clock and CPU (process.cpuUsage) milliseconds per run; see bench/smoothing.ts for why both. */
function timeWarmRuns(
  run: () => void,
  warmups: number,
  runs: number,
): { wall: number[]; cpu: number[] } {
  for (let k = 0; k < warmups; k++) run();
  const wall: number[] = [];
  const cpu: number[] = [];
  for (let k = 0; k < runs; k++) {
    const start = performance.now();
    const startCpu = process.cpuUsage();
    run();
    const used = process.cpuUsage(startCpu);
    wall.push(performance.now() - start);
    cpu.push((used.user + used.system) / 1000);
  }
  return { wall, cpu };
}

function resampleAndAlign(): void {
  const a = closed(wavyCircle(1000));
  const b = closed(star(500));
  const pa = resampleByArcLength(measureShape(a), 1000);
  const pb = resampleByArcLength(measureShape(b), 1000);
  sink.value += alignClosedShapes(pa, pb).offset;
}

function reevesNetwork() {
  const a = closed(wavyCircle(200));
  const b = closed(star(12));
  const timings = [easeSine, constantSpeed, easeParabolic(0.2, 0.7)];
  const movingPoints: MovingPoint[] = Array.from({ length: 8 }, (_, i) => {
    const f = i / 8;
    const angle = 2 * Math.PI * f;
    return {
      onA: f,
      onB: f,
      via: [[1.6 * Math.cos(angle + 0.2), 1.6 * Math.sin(angle + 0.2)]],
      timing: timings[i % 3]!,
    };
  });
  const network = createReevesNetwork(a, b, {
    movingPoints,
    samples: 400,
    alignment: { startOnB: 0, reversed: false },
  });
  if (!network.ok) throw new Error(network.message);
  return network;
}

/** A 200-line storyboard: 8 actors on 8 curves in parallel, each a block of 22 lines. */
export function twoHundredLineScript(): { source: string; scene: ReturnType<typeof createScene> } {
  const curves = Array.from({ length: 8 }, (_, i) =>
    createCurveSpec({
      id: `curve-${i + 1}`,
      points: [
        [0, 0, i],
        [1, 0, i + 0.5],
        [2, 1, i],
        [3, 0, i + 1],
      ],
    }),
  );
  const objects = curves.map((c, i) =>
    createObject(c.id, { id: `object-${i + 1}`, name: `Actor ${i + 1}` }),
  );
  const lines: string[] = [
    '# 200-line benchmark storyboard',
    'scene 240 frames at 30 fps',
    'let gap = 2',
  ];
  for (let i = 1; i <= 8; i++) lines.push(`actor A${i} is object "Actor ${i}"`);
  lines.push('parallel {');
  for (let i = 1; i <= 8; i++) {
    lines.push(`A${i} {`);
    lines.push(`  label start${i} at ${i}`);
    for (let k = 0; k < 7; k++) {
      lines.push(`  turn to (${k * 5}, ${k * 10 + i}, 0) at += gap for ${3 + (k % 4)} squad`);
    }
    lines.push('  parallel {');
    for (let k = 0; k < 4; k++) lines.push(`    wait with previous + ${k} for ${k + 1}`);
    lines.push('  }');
    lines.push(`  turn to (0, 360 * t, 10 * sin(t * pi)) at start${i} + 100 for 40 every 8`);
    lines.push(`  face (0, ${i * 7}, 0) at 230`);
    lines.push('  trail on');
    lines.push(`  follow curve ${i} from ${i} to ${200 + i} ease sine`);
    lines.push(`  accelerate until ${20 + i}, cruise, decelerate from ${150 + i}`);
    lines.push('}');
  }
  lines.push('}');
  while (lines.length < 200) lines.push(`# note ${lines.length}`);
  return {
    source: lines.slice(0, 200).join('\n'),
    scene: createScene({
      curves,
      objects,
      timeline: { frames: 240, fps: 30, loop: true, frame: 0 },
    }),
  };
}

export const inbetweenSuite: BenchmarkSuite = {
  name: 'inbetween',
  run() {
    const runs = 21;
    const align = timeRuns(resampleAndAlign, runs);

    let network = reevesNetwork();
    const build = timeRuns(() => {
      network = reevesNetwork();
    }, 7);
    const inbetweens = timeRuns(() => {
      for (let k = 0; k < 60; k++) sink.value += network.inbetween(k / 59).points.length;
    }, runs);

    const { source, scene } = twoHundredLineScript();
    const check = compileScript(source, scene);
    if (!check.ok) throw new Error(check.diagnostics.map((d) => d.message).join('\n'));
    const compile = timeWarmRuns(
      () => {
        sink.value += compileScript(source, scene).ok ? 1 : 0;
      },
      COMPILE_WARMUPS,
      runs,
    );

    const rows = [
      {
        case: 'resample + align two closed shapes of 1,000 points',
        medianMs: median(align),
        targetMs: 5,
      },
      {
        case: '60 inbetweens of a Reeves network, 8 moving points, 400 samples',
        medianMs: median(inbetweens),
        targetMs: 10,
      },
      { case: '  (building that network, once)', medianMs: median(build), targetMs: null },
      {
        case: `compile a ${source.split('\n').length}-line script`,
        medianMs: median(compile.wall),
        targetMs: 20,
      },
      {
        case: '  (the same compile, CPU time of the process)',
        medianMs: median(compile.cpu),
        targetMs: null,
      },
    ];
    for (const row of rows) {
      const verdict = row.targetMs === null ? '' : row.medianMs <= row.targetMs ? 'ok' : 'OVER';
      console.log(
        `${row.case.padEnd(68)} ${row.medianMs.toFixed(3).padStart(8)} ms  ${row.targetMs === null ? '' : `(≤ ${row.targetMs} ms) ${verdict}`}`,
      );
    }
    const here = dirname(fileURLToPath(import.meta.url));
    const file = join(here, 'results', 'inbetween.json');
    mkdirSync(dirname(file), { recursive: true });
    writeFileSync(
      file,
      JSON.stringify(
        { date: new Date().toISOString(), runs, rows, sink: sink.value % 1 },
        null,
        2,
      ) + '\n',
    );
    console.log(`\nwrote ${file}`);
  },
};
