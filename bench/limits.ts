/**
 * The work budget of issue 13: for the largest scene each cap of sim/limits.ts allows, opened as
 * a link in the production build in headless Chromium (SwiftShader) on this machine:
 * `{ case, linkCharacters, firstFrameMillis, longestTaskMillis, fpsAfter }`, where
 * longestTaskMillis is the longest main-thread task (Long Tasks API, ≥ 50 ms; 0 if none) after
 * the first frame while the scene plays for SAMPLE_MILLISECONDS. Targets: first frame ≤ 3 s,
 * longest task ≤ 200 ms.
 *
 * Before the browser, in Node: what a refusal costs (every one ≤ 50 ms) for the hostile inputs
 * of issue 13 item 6, and the measured costs the caps were chosen from (single Bézier by degree,
 * fits by size). Writes bench/results/limits.json.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fitBSpline } from '../src/core/fitting/bspline-fit';
import { curveOf, parametrizationOf } from '../src/sim/build-curve';
import {
  decodeScene,
  encodeScene,
  encodeText,
  MAX_LINK_CHARACTERS,
} from '../src/sim/sharing/codec';
import { createCurveSpec, createObject, createScene, defaultScene } from '../src/sim/default-scene';
import { SCENE_LIMITS as L } from '../src/sim/limits';
import { buildHash } from '../src/sim/sharing/link';
import type { CurveSpec, FitSpec, MovingObject, Scene } from '../src/sim/scene';
import { validateScene } from '../src/sim/schema';
import {
  labStats,
  launchChromium,
  longTasks,
  measurePlayback,
  recordLongTasks,
  root,
  serveProductionBuild,
  waitForFirstFrame,
} from './browser-page';
import type { BenchmarkSuite } from './suite';

const RESULTS = join(root, 'bench', 'results', 'limits.json');
const VIEWPORT = { width: 1280, height: 800 };
const WARM_UP_MILLISECONDS = 1000;
const SAMPLE_MILLISECONDS = 3000;
const TARGETS = { firstFrameMillis: 3000, longestTaskMillis: 200, refusalMillis: 50 };

type Point = readonly [number, number, number];

/** `n` points winding round a helix-like loop (no repeated points, no straight runs). */
const windingPoints = (n: number, radius = 4, offset = 0): Point[] =>
  Array.from({ length: n }, (_, i) => {
    const t = (i / Math.max(1, n - 1)) * 8 * Math.PI;
    return [radius * Math.cos(t), 0.5 * Math.sin(3 * t) + offset, radius * Math.sin(t)];
  });

const curvesOf = (count: number, points: number): CurveSpec[] =>
  Array.from({ length: count }, (_, c) =>
    createCurveSpec({
      id: `curve-${c + 1}`,
      points: windingPoints(points, 1 + (3 * c) / count, c * 0.1),
    }),
  );

const oneObjectOn = (curve: CurveSpec): MovingObject[] => [
  createObject(curve.id, { id: 'object-1' }),
];

function keyedObjects(curveId: string, objects: number, keysPerObject: number): MovingObject[] {
  const speedKeys = Math.ceil(keysPerObject / 2);
  const orientationKeys = keysPerObject - speedKeys;
  return Array.from({ length: objects }, (_, i) => {
    const keys = Array.from({ length: speedKeys }, (_, k) => {
      const t = k / (speedKeys - 1);
      return { t, s: t * t * (3 - 2 * t), v: null };
    });
    const frames = 119;
    const qKeys = Array.from({ length: orientationKeys }, (_, k) => {
      const angle = (k * Math.PI) / 5 + i * 0.01;
      return {
        frame: (k * frames) / (orientationKeys - 1),
        q: [Math.cos(angle / 2), 0, Math.sin(angle / 2), 0] as const,
      };
    });
    return createObject(curveId, {
      id: `object-${i + 1}`,
      trail: true,
      speed: { kind: 'keys', keys, monotone: true },
      orientation: { mode: 'keys', method: 'slerp', longPath: false, keys: qKeys, ghosts: false },
    });
  });
}

function fitOf(samples: number, controlPoints: number): FitSpec {
  return {
    samples: Array.from({ length: samples }, (_, j) => {
      const x = j / (samples - 1);
      return {
        t: (j * 119) / (samples - 1),
        p: [4 * Math.cos(6 * x), Math.sin(17 * x), 4 * Math.sin(6 * x)],
      };
    }),
    order: 4,
    controlPoints,
    solver: 'qr',
  };
}

interface Case {
  readonly name: string;
  readonly scene: Scene;
}

function cases(): Case[] {
  const base = defaultScene();
  const longest = curvesOf(1, L.pointsPerCurve);
  const bezier = createCurveSpec({
    id: 'curve-1',
    type: 'bezier',
    bezier: { mode: 'single' },
    points: windingPoints(L.singleBezierPoints),
  });
  const many = curvesOf(L.curves, Math.floor(L.totalPoints / L.curves));
  const full = curvesOf(L.totalPoints / L.pointsPerCurve, L.pointsPerCurve);
  const keysPerObject = Math.floor(L.totalKeys / L.objects);
  const fitSamples = L.fitSamples;
  const fitControlPoints = Math.floor(Math.sqrt(L.fitWork / fitSamples));
  const fewerSamples = Math.floor(L.fitWork / L.fitControlPoints ** 2);
  return [
    // The reference: on a loaded machine every figure below grows with this one.
    { name: 'reference: the default scene', scene: base },
    {
      name: `points per curve: 1 Catmull–Rom curve of ${L.pointsPerCurve} points`,
      scene: createScene({ curves: longest, objects: oneObjectOn(longest[0]!) }),
    },
    {
      name: `single Bézier: ${L.singleBezierPoints} points (degree ${L.singleBezierPoints - 1})`,
      scene: createScene({ curves: [bezier], objects: oneObjectOn(bezier) }),
    },
    {
      name: `curves: ${L.curves} curves × ${Math.floor(L.totalPoints / L.curves)} points`,
      scene: createScene({ curves: many, objects: oneObjectOn(many[0]!) }),
    },
    {
      name: `points in all: ${full.length} curves × ${L.pointsPerCurve} points`,
      scene: createScene({ curves: full, objects: oneObjectOn(full[0]!) }),
    },
    {
      name: `objects × keys: ${L.objects} objects × ${keysPerObject} keys, trails`,
      scene: createScene({
        curves: base.curves,
        objects: keyedObjects(base.curves[0]!.id, L.objects, keysPerObject),
      }),
    },
    {
      name: `fit: ${fitSamples} samples × ${fitControlPoints} control points`,
      scene: { ...base, fit: fitOf(fitSamples, fitControlPoints) },
    },
    {
      name: `fit: ${fewerSamples} samples × ${L.fitControlPoints} control points`,
      scene: { ...base, fit: fitOf(fewerSamples, L.fitControlPoints) },
    },
  ];
}

const time = async <T>(work: () => T | Promise<T>): Promise<{ value: T; millis: number }> => {
  const start = performance.now();
  const value = await work();
  return { value, millis: performance.now() - start };
};

/** Best of three: a refusal's cost, not a GC pause's. */
async function refusalMillis(text: string): Promise<{ code: string; millis: number }> {
  let best = Infinity;
  let code = '';
  for (let run = 0; run < 3; run++) {
    const { value, millis } = await time(() => decodeScene(text));
    best = Math.min(best, millis);
    code = value.ok ? 'ok' : value.error.code;
  }
  return { code, millis: best };
}

async function refusals() {
  const base = defaultScene();
  const text = (value: unknown) => encodeText(JSON.stringify(value));
  const inputs: [string, string][] = [
    ['1 MB of nested "["', await encodeText('['.repeat(1_000_000))],
    [
      '130,000 points',
      await text({
        ...base,
        curves: [{ ...base.curves[0]!, points: Array(130_000).fill([0, 0, 0]) }],
      }),
    ],
    ['27,000 curves', await text({ ...base, curves: Array(27_000).fill(base.curves[0]) })],
    [`a link of ${MAX_LINK_CHARACTERS + 1} characters`, 'A'.repeat(MAX_LINK_CHARACTERS + 1)],
    ['a 1.87 M-character link of random base64url', randomLink(1_870_000)],
  ];
  const rows = [];
  for (const [name, link] of inputs) {
    const { code, millis } = await refusalMillis(link);
    rows.push({ input: name, linkCharacters: link.length, code, millis: round(millis) });
  }
  return rows;
}

function randomLink(length: number): string {
  const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
  let state = 12345;
  let out = 'A';
  while (out.length < length) {
    state = (state * 1103515245 + 12345) >>> 0;
    out += alphabet[state % 64];
  }
  return out;
}

const round = (x: number): number => Math.round(x * 10) / 10;

/** The measured costs behind the caps (Node, this machine). */
async function costs() {
  const bezier = [];
  for (const degree of [20, 40, 60, 80]) {
    const spec = createCurveSpec({
      type: 'bezier',
      bezier: { mode: 'single' },
      points: windingPoints(degree + 1),
    });
    const build = await time(() => parametrizationOf(spec));
    const curve = curveOf(spec);
    const samples = Math.min(8192, 48 * degree);
    const line = await time(() => {
      for (let i = 0; i <= samples; i++) curve.point(i / samples);
    });
    bezier.push({
      degree,
      arcLengthMillis: round(build.millis),
      lineSamples: samples,
      lineMillis: round(line.millis),
    });
  }
  const fits = [];
  for (const [m, n] of [
    [2000, 122],
    [750, 200],
    [2000, 200],
    [2000, 400],
  ] as const) {
    const spec = fitOf(m, n);
    const { millis } = await time(() =>
      fitBSpline(spec.samples, { order: 4, controlPoints: n, solver: 'qr' }),
    );
    fits.push({ samples: m, controlPoints: n, millis: round(millis) });
  }
  const spec = curvesOf(1, L.pointsPerCurve)[0]!;
  const catmullRom = await time(() => parametrizationOf(spec));
  return { singleBezier: bezier, fits, catmullRom1000ArcLengthMillis: round(catmullRom.millis) };
}

export const limitsSuite: BenchmarkSuite = {
  name: 'Limits: the largest valid scenes open within the work budget (issue 13)',
  async run() {
    const refused = await refusals();
    console.table(
      refused.map((r) => ({
        ...r,
        met: r.code !== 'ok' && r.millis <= TARGETS.refusalMillis ? 'yes' : 'no',
      })),
    );
    const measured = await costs();
    console.table(measured.singleBezier);
    console.table(measured.fits);

    const browser = await launchChromium();
    const browserVersion = browser?.version() ?? null;
    const rows: {
      case: string;
      linkCharacters: number;
      firstFrameMillis: number;
      longestTaskMillis: number;
      fpsAfter: number;
    }[] = [];
    if (browser !== null) {
      const server = await serveProductionBuild();
      try {
        for (const { name, scene } of cases()) {
          const valid = validateScene(scene);
          if (!valid.ok) throw new Error(`${name}: not a valid scene: ${valid.issues[0].message}`);
          const hash = buildHash({ scene: await encodeScene(scene) });
          const context = await browser.newContext({ viewport: VIEWPORT });
          const page = await context.newPage();
          await page.addInitScript(recordLongTasks);
          await page.goto(server.url + hash);
          await waitForFirstFrame(page, 120_000);
          const firstFrame = (await labStats(page)).firstFrameMilliseconds ?? Number.NaN;
          await page.evaluate(() =>
            (
              window as unknown as { __motionLab: { playback: { play(): void } } }
            ).__motionLab.playback.play(),
          );
          const playback = await measurePlayback(page, WARM_UP_MILLISECONDS, SAMPLE_MILLISECONDS);
          const after = (await longTasks(page)).filter(([start]) => start >= firstFrame);
          rows.push({
            case: name,
            linkCharacters: hash.length,
            firstFrameMillis: Math.round(firstFrame),
            longestTaskMillis: Math.round(Math.max(0, ...after.map(([, duration]) => duration))),
            fpsAfter: round(playback.fps),
          });
          await context.close();
        }
      } finally {
        await browser.close();
        await server.close();
      }
      console.table(
        rows.map((r) => ({
          ...r,
          met:
            r.firstFrameMillis <= TARGETS.firstFrameMillis &&
            r.longestTaskMillis <= TARGETS.longestTaskMillis
              ? 'yes'
              : 'no',
        })),
      );
    }
    mkdirSync(join(root, 'bench', 'results'), { recursive: true });
    writeFileSync(
      RESULTS,
      `${JSON.stringify(
        {
          date: new Date().toISOString(),
          browser:
            browserVersion === null ? null : `${browserVersion} (headless, SwiftShader WebGL)`,
          targets: TARGETS,
          cases: rows,
          refusals: refused,
          costs: measured,
        },
        null,
        2,
      )}\n`,
    );
    console.log('Results: bench/results/limits.json');
  },
};

// Run alone with `npx tsx bench/limits.ts`.
if (import.meta.url === `file://${process.argv[1]}`) {
  await limitsSuite.run();
}
