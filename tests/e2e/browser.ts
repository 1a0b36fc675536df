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
