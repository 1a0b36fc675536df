/**
 * The app benchmark (issue 3, "Performance"): the production build in headless Chromium
 * (SwiftShader, software WebGL) on this machine.
 *
 * - time from navigation to the first rendered frame (target ≤ 1 s), for the default scene;
 * - frames per second and JavaScript time per frame while playing a heavy scene: a 50-point
 *   curve, 1,000 beads per set and 100 moving objects (targets 60 fps and ≤ 2 ms JS per frame);
 *   JS time is what the app's animation-frame callback spends (evaluation, instance matrices,
 *   issuing the draw), measured inside the page;
 * - the gzipped size of the built JavaScript (target ≤ 250 KB).
 *
 * The heavy scene is opened the way a student opens it: as a link (#s=…) encoded by the sim codec.
 * Prints a table and writes bench/results/app.json.
 *
 * First frame from outside (issue 9 §3, target ≤ 0.8 s): navigation → the animation frame after
 * the first WebGL draw call (browser-page.ts recordFirstDrawFrame), five fresh loads. On a shared,
 * loaded machine the absolute figure says more about the load than about the app; to compare two
 * versions, build the old one into a folder (`npx vite build --outDir /tmp/old --emptyOutDir`)
 * and run with BENCH_APP_BASELINE=/tmp/old: loads of the two builds alternate in the same
 * minutes, and the table gives the medians and their ratio.
 */
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { Browser, Page } from 'playwright';
import { encodeScene } from '../src/sim/sharing/codec';
import { createCurveSpec, createObject, createScene, defaultScene } from '../src/sim/default-scene';
import type { Scene } from '../src/sim/scene';
import { buildHash } from '../src/sim/sharing/link';
import {
  firstDrawFrameOf,
  labStats as stats,
  launchChromium,
  measurePlayback,
  OUT_DIR,
  root,
  serveBuild,
  serveProductionBuild,
  waitForFirstFrame,
  type Playback,
} from './browser-page';
import type { BenchmarkSuite } from './suite';
import { median } from './timing';

const RESULTS = join(root, 'bench', 'results', 'app.json');
const VIEWPORT = { width: 1280, height: 800 };
const WARM_UP_MILLISECONDS = 1500;
const SAMPLE_MILLISECONDS = 5000;
const FIRST_FRAME_RUNS = 3;
const OUTSIDE_RUNS = 5;
const PAIRED_RUNS = 8;

/**
 * First frame from outside: OUTSIDE_RUNS loads of this build, and, when BENCH_APP_BASELINE names
 * an older build's folder, PAIRED_RUNS alternating loads of both (old, new, old, new, …).
 */
async function firstFramesFromOutside(browser: Browser, url: string) {
  const runs: number[] = [];
  for (let run = 0; run < OUTSIDE_RUNS; run += 1) {
    runs.push(await firstDrawFrameOf(browser, url, VIEWPORT));
  }
  const baselineDir = process.env.BENCH_APP_BASELINE;
  if (!baselineDir) return { runs, median: median(runs), paired: null };
  const baseline = await serveBuild(baselineDir);
  try {
    const old: number[] = [];
    const now: number[] = [];
    for (let run = 0; run < PAIRED_RUNS; run += 1) {
      old.push(await firstDrawFrameOf(browser, baseline.url, VIEWPORT));
      now.push(await firstDrawFrameOf(browser, url, VIEWPORT));
    }
    return {
      runs,
      median: median(runs),
      paired: {
        baselineDir,
        baselineRuns: old,
        runs: now,
        ratio: median(now) / median(old),
        pairRatios: now.map((value, i) => value / old[i]!),
      },
    };
  } finally {
    await baseline.close();
  }
}

/** A 50-point curve winding through 3D, 1,000 beads per set, 100 objects at varied speeds. */
export function heavyScene(): Scene {
  const points = Array.from({ length: 50 }, (_, i) => {
    const t = (i / 49) * 4 * Math.PI;
    return [
      4 * Math.cos(t) * (1 - i / 120),
      0.6 * Math.sin(3 * t),
      4 * Math.sin(t) * (1 - i / 120),
    ] as const;
  });
  const curve = createCurveSpec({ points, type: 'catmull-rom' });
  const speeds = [
    { kind: 'constant' },
    { kind: 'sine' },
    { kind: 'parabolic', t1: 0.2, t2: 0.7 },
  ] as const;
  const objects = Array.from({ length: 100 }, (_, i) =>
    createObject(curve.id, { id: `object-${i + 1}`, speed: speeds[i % speeds.length]! }),
  );
  const base = defaultScene();
  return createScene({
    title: 'Benchmark: 50 points, 1,000 beads, 100 objects',
    curves: [curve],
    objects,
    timeline: { frames: 600, fps: 60, loop: true, frame: 0 },
    view: { ...base.view, beads: { count: 1000, equalU: true, equalS: true } },
  });
}

function gzippedJavaScript(): { files: number; rawBytes: number; gzipBytes: number } {
  const assets = join(OUT_DIR, 'assets');
  const files = readdirSync(assets).filter((f) => f.endsWith('.js'));
  let rawBytes = 0;
  let gzipBytes = 0;
  for (const file of files) {
    const bytes = readFileSync(join(assets, file));
    rawBytes += bytes.length;
    gzipBytes += gzipSync(bytes, { level: 9 }).length;
  }
  return { files: files.length, rawBytes, gzipBytes };
}

const playback = (page: Page): Promise<Playback> =>
  measurePlayback(page, WARM_UP_MILLISECONDS, SAMPLE_MILLISECONDS);

export const appSuite: BenchmarkSuite = {
  name: 'App in headless Chromium (production build)',
  async run() {
    const browser = await launchChromium();
    if (browser === null) return;
    const server = await serveProductionBuild();
    const size = gzippedJavaScript();
    const url = server.url;
    try {
      const outside = await firstFramesFromOutside(browser, url);
      const firstFrames: number[] = [];
      let defaultPlayback = { fps: 0, jsMillisecondsPerFrame: 0 };
      for (let run = 0; run < FIRST_FRAME_RUNS; run += 1) {
        // A fresh profile each time: no cache, no saved scene.
        const context = await browser.newContext({ viewport: VIEWPORT });
        const page = await context.newPage();
        await page.goto(url);
        await waitForFirstFrame(page);
        firstFrames.push((await stats(page)).firstFrameMilliseconds ?? Number.NaN);
        if (run === FIRST_FRAME_RUNS - 1) defaultPlayback = await playback(page);
        await context.close();
      }

      const heavy = heavyScene();
      const hash = buildHash({ scene: await encodeScene(heavy) });
      const context = await browser.newContext({ viewport: VIEWPORT });
      const page = await context.newPage();
      await page.goto(url + hash);
      await waitForFirstFrame(page);
      const loaded = await page.evaluate(() => {
        const lab = (
          window as unknown as {
            __motionLab: { store: { scene: Scene }; beads(set: string): unknown[] };
          }
        ).__motionLab;
        return {
          points: lab.store.scene.curves[0]!.points.length,
          objects: lab.store.scene.objects.length,
          beads: lab.beads('equalU').length + lab.beads('equalS').length,
        };
      });
      const heavyFirstFrame = (await stats(page)).firstFrameMilliseconds ?? Number.NaN;
      const heavyPlayback = await playback(page);
      await context.close();

      // The ceiling of this machine's software WebGL: the same page drawing nothing but the clear.
      const floorContext = await browser.newContext({ viewport: VIEWPORT });
      const floorPage = await floorContext.newPage();
      await floorPage.goto(`${url}#embed=1`);
      await waitForFirstFrame(floorPage);
      await floorPage.evaluate(() => {
        const lab = (
          window as unknown as {
            __motionLab: {
              viewport: { root: { children: { visible: boolean }[] }; requestRender(): void };
            };
          }
        ).__motionLab;
        for (const child of lab.viewport.root.children) child.visible = false;
      });
      const emptyPlayback = await playback(floorPage);
      await floorContext.close();

      const results = {
        date: new Date().toISOString(),
        browser: `${browser.version()} (headless, SwiftShader WebGL)`,
        viewport: VIEWPORT,
        firstFrameMilliseconds: median(firstFrames),
        firstFrameRuns: firstFrames,
        firstFrameFromOutside: outside,
        defaultScene: defaultPlayback,
        heavyScene: {
          ...loaded,
          linkCharacters: hash.length,
          firstFrameMilliseconds: heavyFirstFrame,
          ...heavyPlayback,
        },
        emptyView: emptyPlayback,
        javascript: size,
        targets: {
          firstFrameMilliseconds: 1000,
          firstFrameFromOutsideMilliseconds: 800,
          fps: 60,
          jsMillisecondsPerFrame: 2,
          gzipBytes: 250 * 1024,
        },
      };
      mkdirSync(join(root, 'bench', 'results'), { recursive: true });
      writeFileSync(RESULTS, `${JSON.stringify(results, null, 2)}\n`);

      const row = (name: string, value: string, target: string, ok: boolean) => ({
        measure: name,
        value,
        target,
        met: ok ? 'yes' : 'no',
      });
      console.table([
        row(
          'navigation → frame after the first WebGL draw (outside)',
          `${outside.median.toFixed(0)} ms`,
          '≤ 800 ms',
          outside.median <= 800,
        ),
        ...(outside.paired === null
          ? []
          : [
              row(
                'the same, this build / baseline (paired, medians)',
                `${median(outside.paired.runs).toFixed(0)} / ${median(outside.paired.baselineRuns).toFixed(0)} ms = ${outside.paired.ratio.toFixed(2)}`,
                '< 1',
                outside.paired.ratio < 1,
              ),
            ]),
        row(
          'navigation → first frame (default scene)',
          `${results.firstFrameMilliseconds.toFixed(0)} ms`,
          '≤ 1000 ms',
          results.firstFrameMilliseconds <= 1000,
        ),
        row('fps, default scene', defaultPlayback.fps.toFixed(1), '60', defaultPlayback.fps >= 58),
        row(
          'JS per frame, default scene',
          `${defaultPlayback.jsMillisecondsPerFrame.toFixed(2)} ms`,
          '≤ 2 ms',
          defaultPlayback.jsMillisecondsPerFrame <= 2,
        ),
        row(
          `fps, ${loaded.points} points, ${loaded.beads} beads, ${loaded.objects} objects`,
          heavyPlayback.fps.toFixed(1),
          '60',
          heavyPlayback.fps >= 58,
        ),
        row(
          'JS per frame, heavy scene',
          `${heavyPlayback.jsMillisecondsPerFrame.toFixed(2)} ms`,
          '≤ 2 ms',
          heavyPlayback.jsMillisecondsPerFrame <= 2,
        ),
        row(
          'fps, empty view (this machine’s software-WebGL ceiling)',
          emptyPlayback.fps.toFixed(1),
          '—',
          true,
        ),
        row(
          'gzipped JavaScript',
          `${(size.gzipBytes / 1024).toFixed(1)} KB (${size.files} file(s), ${(size.rawBytes / 1024).toFixed(0)} KB raw)`,
          '≤ 250 KB',
          size.gzipBytes <= 250 * 1024,
        ),
      ]);
      console.log(`Heavy scene link: ${hash.length} characters. Results: bench/results/app.json`);
    } finally {
      await browser.close();
      await server.close();
    }
  },
};

// Run alone with `npx tsx bench/app.ts`.
if (import.meta.url === `file://${process.argv[1]}`) {
  await appSuite.run();
}
