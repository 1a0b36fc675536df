/**
 * What the browser benchmarks share (bench/app.ts, bench/limits.ts): build the app and serve the
 * production build on 127.0.0.1, launch Debian's Chromium with software WebGL, and read the
 * app's own counters (`window.__motionLab`: frames drawn, animation-frame ticks, JS time per
 * tick, the time of the first frame). Not a suite itself.
 */
import { join } from 'node:path';
import { chromium, type Browser, type Page } from 'playwright';
import { build, preview } from 'vite';
import { CHROMIUM_FLAGS, findChromium } from '../scripts/chromium.mjs';

export const root = join(import.meta.dirname, '..');
export const OUT_DIR = join(root, 'dist');

export interface LabStats {
  frames: number;
  ticks: number;
  jsMilliseconds: number;
  /** performance.now() of the first drawn frame (ms after navigation), or null before it. */
  firstFrameMilliseconds: number | null;
}

export interface ProductionServer {
  readonly url: string;
  close(): Promise<void>;
}

/** `vite build` into dist/, then `vite preview` on a free port of 127.0.0.1. */
export async function serveProductionBuild(): Promise<ProductionServer> {
  await build({ root, logLevel: 'warn', build: { outDir: OUT_DIR } });
  return serveBuild(OUT_DIR);
}

/** `vite preview` of an existing build folder (e.g. an older build to compare with). */
export async function serveBuild(outDir: string): Promise<ProductionServer> {
  const server = await preview({
    root,
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0 },
    logLevel: 'warn',
  });
  const address = server.httpServer.address();
  if (address === null || typeof address === 'string')
    throw new Error('preview server has no port');
  return {
    url: `http://127.0.0.1:${address.port}/`,
    close: () => new Promise<void>((resolve) => server.httpServer.close(() => resolve())),
  };
}

/** Headless Chromium with SwiftShader WebGL, or null (with a message) when it is not installed. */
export async function launchChromium(): Promise<Browser | null> {
  const executablePath = findChromium();
  if (!executablePath) {
    console.log(
      'Chromium not found: skipped (run `npm test` once, it installs Debian’s chromium).',
    );
    return null;
  }
  return chromium.launch({ executablePath, args: CHROMIUM_FLAGS, headless: true });
}

export const labStats = (page: Page): Promise<LabStats & { now: number }> =>
  page.evaluate(() => {
    const lab = (
      window as unknown as { __motionLab: { frames: number; stats: Omit<LabStats, 'frames'> } }
    ).__motionLab;
    return { frames: lab.frames, ...lab.stats, now: performance.now() };
  });

export const waitForFirstFrame = (page: Page, timeout = 60_000): Promise<unknown> =>
  page.waitForFunction(
    () =>
      ((window as unknown as { __motionLab?: { frames: number } }).__motionLab?.frames ?? 0) > 0,
    null,
    { timeout },
  );

export interface Playback {
  readonly fps: number;
  readonly jsMillisecondsPerFrame: number;
}

/** Frames per second and JS per animation-frame tick over `sampleMillis`, after `warmUpMillis`. */
export async function measurePlayback(
  page: Page,
  warmUpMillis: number,
  sampleMillis: number,
): Promise<Playback> {
  await page.waitForTimeout(warmUpMillis);
  const a = await labStats(page);
  await page.waitForTimeout(sampleMillis);
  const b = await labStats(page);
  const seconds = (b.now - a.now) / 1000;
  return {
    fps: (b.frames - a.frames) / seconds,
    jsMillisecondsPerFrame: (b.jsMilliseconds - a.jsMilliseconds) / Math.max(1, b.ticks - a.ticks),
  };
}

/**
 * An init script that records every main-thread long task (the Long Tasks API reports tasks of
 * 50 ms and more) in `window.__longTasks` as [startTime, duration], from the first byte on.
 */
export function recordLongTasks(): void {
  const tasks: [number, number][] = [];
  (window as unknown as { __longTasks: [number, number][] }).__longTasks = tasks;
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) tasks.push([entry.startTime, entry.duration]);
  }).observe({ type: 'longtask', buffered: true });
}

export const longTasks = (page: Page): Promise<[number, number][]> =>
  page.evaluate(() => (window as unknown as { __longTasks: [number, number][] }).__longTasks);

/**
 * An init script for the first frame as seen from outside the app (issue 9 §3): it wraps the
 * WebGL draw calls, and in the animation frame after the first one writes performance.now()
 * (milliseconds after navigation start) to `window.__firstDrawFrame`. Self-contained: Playwright
 * sends its source to the page.
 */
export function recordFirstDrawFrame(): void {
  const page = window as unknown as {
    __firstDraw?: number;
    __firstDrawFrame?: number;
    /** Shader programs linked before the animation frame after the first draw. */
    __programsBeforeFirstFrame?: number;
  };
  page.__programsBeforeFirstFrame = 0;
  for (const prototype of [WebGL2RenderingContext.prototype, WebGLRenderingContext.prototype]) {
    const link = prototype.linkProgram;
    prototype.linkProgram = function (this: WebGLRenderingContext, program: WebGLProgram) {
      if (page.__firstDrawFrame === undefined) page.__programsBeforeFirstFrame! += 1;
      return link.call(this, program);
    };
  }
  const names = ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced'];
  for (const prototype of [WebGL2RenderingContext.prototype, WebGLRenderingContext.prototype]) {
    const methods = prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const name of names) {
      const original = methods[name];
      if (typeof original !== 'function') continue;
      methods[name] = function (this: unknown, ...args: unknown[]) {
        if (page.__firstDraw === undefined) {
          page.__firstDraw = performance.now();
          requestAnimationFrame(() => {
            page.__firstDrawFrame = performance.now();
          });
        }
        return original.apply(this, args);
      };
    }
  }
}

/** Opens `url` in a fresh context and returns recordFirstDrawFrame's figure (ms). */
export async function firstDrawFrameOf(
  browser: Browser,
  url: string,
  viewport: { width: number; height: number },
): Promise<number> {
  return (await firstDrawOf(browser, url, viewport)).millis;
}

/** recordFirstDrawFrame's figures for `url` opened in a fresh context. */
export async function firstDrawOf(
  browser: Browser,
  url: string,
  viewport: { width: number; height: number },
): Promise<{ millis: number; programs: number }> {
  const context = await browser.newContext({ viewport });
  try {
    const page = await context.newPage();
    await page.addInitScript(recordFirstDrawFrame);
    await page.goto(url);
    await page.waitForFunction(
      () => (window as unknown as { __firstDrawFrame?: number }).__firstDrawFrame !== undefined,
      null,
      { timeout: 60_000 },
    );
    return await page.evaluate(() => {
      const figures = window as unknown as {
        __firstDrawFrame: number;
        __programsBeforeFirstFrame: number;
      };
      return { millis: figures.__firstDrawFrame, programs: figures.__programsBeforeFirstFrame };
    });
  } finally {
    await context.close();
  }
}
