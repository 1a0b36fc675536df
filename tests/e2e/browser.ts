// Shared helpers for end-to-end tests: one Chromium per test file, a fresh page per test.
import { chromium, type Browser, type Page } from 'playwright';
import { inject } from 'vitest';
import { findChromium, CHROMIUM_FLAGS } from '../../scripts/chromium.mjs';

const errorsByPage = new WeakMap<Page, string[]>();

export const baseUrl = (): string => inject('baseUrl');

export async function launch(): Promise<Browser> {
  const executablePath = findChromium();
  if (!executablePath)
    throw new Error('Chromium not found: run `npm test` (it installs it) or set CHROMIUM_PATH');
  return chromium.launch({ executablePath, args: CHROMIUM_FLAGS, headless: true });
}

/** Opens the app at `hash` (with or without '#') and waits until it reports its first frame. */
export async function openApp(
  browser: Browser,
  hash = '',
  size = { width: 1200, height: 800 },
): Promise<Page> {
  const page = await browser.newPage({ viewport: size });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  errorsByPage.set(page, errors);
  const h = hash === '' ? '' : hash.startsWith('#') ? hash : `#${hash}`;
  await page.goto(baseUrl() + h);
  await page.waitForFunction(
    () =>
      ((window as unknown as { __motionLab?: { frames: number } }).__motionLab?.frames ?? 0) > 0,
  );
  return page;
}

/** Uncaught exceptions the page has thrown since it was opened by `openApp`. */
export function uncaughtErrors(page: Page): string[] {
  return errorsByPage.get(page) ?? [];
}

/** What the e2e tests read from `window.__motionLab` (see src/app/app.ts). */
export interface LabWindow {
  __motionLab: import('../../src/app/app').MotionLabHandle;
}

/** The current scene of the app, as plain JSON. */
export function sceneOf(page: Page): Promise<import('../../src/sim/scene').Scene> {
  return page.evaluate(() =>
    JSON.parse(JSON.stringify((window as unknown as LabWindow).__motionLab.store.scene)),
  );
}

/** Pauses playback at `frame` and waits until the link and saved scene are written. */
export async function pauseAt(page: Page, frame: number): Promise<void> {
  await page.evaluate(async (f) => {
    const lab = (window as unknown as LabWindow).__motionLab;
    lab.playback.pause();
    lab.playback.seek(f);
    await new Promise((resolve) => setTimeout(resolve, 350));
    await lab.settled();
  }, frame);
}

export interface Pixels {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

/** The canvas as drawn now (RGBA, rows bottom-up). */
export async function canvasPixels(page: Page): Promise<Pixels> {
  const read = await page.evaluate(() => (window as unknown as LabWindow).__motionLab.readPixels());
  return {
    width: read.width,
    height: read.height,
    data: new Uint8Array(Buffer.from(read.data, 'base64')),
  };
}

/** Fraction of pixels whose largest channel difference exceeds `threshold` (0–255). */
export function differingPixels(a: Pixels, b: Pixels, threshold = 8): number {
  if (a.width !== b.width || a.height !== b.height) return 1;
  let differing = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.max(
      Math.abs(a.data[i]! - b.data[i]!),
      Math.abs(a.data[i + 1]! - b.data[i + 1]!),
      Math.abs(a.data[i + 2]! - b.data[i + 2]!),
    );
    if (d > threshold) differing += 1;
  }
  return differing / (a.width * a.height);
}

/** Fraction of pixels that differ from the colour `rgb` by more than `threshold`. */
export function nonBackgroundPixels(
  p: Pixels,
  rgb: readonly [number, number, number],
  threshold = 8,
): number {
  let count = 0;
  for (let i = 0; i < p.data.length; i += 4) {
    const d = Math.max(
      Math.abs(p.data[i]! - rgb[0]),
      Math.abs(p.data[i + 1]! - rgb[1]),
      Math.abs(p.data[i + 2]! - rgb[2]),
    );
    if (d > threshold) count += 1;
  }
  return count / (p.width * p.height);
}

/** Where a scene point is on the page (CSS pixels). */
export function screenPosition(
  page: Page,
  point: readonly [number, number, number],
): Promise<{ x: number; y: number }> {
  return page.evaluate(
    (p) => (window as unknown as LabWindow).__motionLab.screenPosition(p),
    point as [number, number, number],
  );
}
