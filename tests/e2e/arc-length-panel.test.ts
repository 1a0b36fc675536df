// The arc-length method panel in the production build, as a new user meets it: the first tab,
// every method listed for the curve on screen, and the numbers following a dragged point.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { parametrizationOf } from '../../src/sim/build-curve';
import { launch, openApp, pauseAt, sceneOf, screenPosition, uncaughtErrors } from './browser';

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1280, height: 900 });
  page.setDefaultTimeout(15_000);
  await pauseAt(page, 0);
});
afterAll(async () => {
  await browser?.close();
});

const lengthIn = (method: string) =>
  page.locator(`.ml-arc-length-panel tbody tr[data-method="${method}"] td`).first().textContent();

describe('the arc-length panel in the app', () => {
  it('lists every method for the curve on screen, with the app’s own length', async () => {
    expect(await page.getByRole('tab', { name: 'Arc length' }).getAttribute('aria-selected')).toBe(
      'true',
    );
    const methods = await page
      .locator('.ml-arc-length-panel table[aria-label="Arc-length methods"] tbody tr')
      .evaluateAll((rows) => rows.map((r) => (r as HTMLElement).dataset.method));
    expect(methods).toEqual([
      'forward-differences',
      'adaptive-forward-differences',
      'gauss-legendre',
      'adaptive-gauss',
      'analytic',
      'parametrization',
    ]);
    const scene = await sceneOf(page);
    const L = parametrizationOf(scene.curves[0]!).length;
    expect(Number(await lengthIn('parametrization'))).toBeCloseTo(L, 8);
    expect(Number(await lengthIn('adaptive-gauss'))).toBeCloseTo(L, 8);
    expect(await page.getByRole('img', { name: 'Arc length s = G(u)' }).isVisible()).toBe(true);
    expect(await page.getByRole('img', { name: 'Speed |P′(u)| = ds/du' }).isVisible()).toBe(true);
  });

  it('follows a dragged control point', async () => {
    const before = await sceneOf(page);
    const start = await screenPosition(page, before.curves[0]!.points[2]!);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x + 60, start.y + 80, { steps: 8 });
    await page.mouse.up();
    const after = await sceneOf(page);
    expect(after.curves[0]!.points[2]).not.toEqual(before.curves[0]!.points[2]);
    const L = parametrizationOf(after.curves[0]!).length;
    expect(L).not.toBeCloseTo(parametrizationOf(before.curves[0]!).length, 3);
    await expect.poll(async () => Number(await lengthIn('adaptive-gauss'))).toBeCloseTo(L, 8);
    expect(uncaughtErrors(page)).toEqual([]);
  });
});
