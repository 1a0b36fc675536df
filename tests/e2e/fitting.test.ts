// The fitting panel and the fit layer in the production build: load the lecture's timed points,
// see the fitted curve and its control points in 3D, get a clear message for too few points,
// and share the fit by link.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { fitBSpline } from '../../src/core/fitting/bspline-fit';
import { launch, openApp, pauseAt, sceneOf, uncaughtErrors, type LabWindow } from './browser';

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1280, height: 900 });
  page.setDefaultTimeout(15_000);
  await pauseAt(page, 0);
  await page.getByRole('tab', { name: 'Fitting' }).click();
});
afterAll(async () => {
  await browser?.close();
});

/** What the fit layer draws: control point count and the first control point, curve visibility. */
function fitLayer(target: Page) {
  return target.evaluate(async () => {
    for (let i = 0; i < 3; i++) await new Promise((resolve) => requestAnimationFrame(resolve));
    const root = (window as unknown as LabWindow).__motionLab.viewport.root;
    const controls = root.getObjectByName('fit control points') as unknown as {
      count: number;
      instanceMatrix: { array: ArrayLike<number> };
    };
    const curve = root.getObjectByName('fitted curve')!;
    const m = controls.instanceMatrix.array;
    return {
      controlPoints: controls.count,
      first: [m[12]!, m[13]!, m[14]!],
      curveVisible: curve.visible,
    };
  });
}

describe('the fitting panel in the app', () => {
  it('fits the lecture’s timed points and draws the curve and control points in 3D', async () => {
    await page.getByRole('button', { name: 'Load lecture example' }).click();
    const scene = await sceneOf(page);
    expect(scene.fit!.samples).toHaveLength(7);
    const fit = fitBSpline(scene.fit!.samples, { order: 4, controlPoints: 5, solver: 'qr' });
    if (!fit.ok) throw new Error('the lecture example must fit');
    const drawn = await fitLayer(page);
    expect(drawn.controlPoints).toBe(5);
    expect(drawn.curveVisible).toBe(true);
    drawn.first.forEach((c, i) => expect(c).toBeCloseTo(fit.controlPoints[0]![i]!, 5));
    await expect.poll(() => page.locator('.ml-fitting-panel').textContent()).toContain('κ(N) =');
    const rows = page
      .getByRole('table', { name: 'Timed samples and residuals' })
      .locator('tbody tr');
    await expect.poll(() => rows.count()).toBe(7);
  });

  it('says clearly when there are too few points, and draws no curve', async () => {
    const count = page.getByLabel('control points n');
    await count.fill('9');
    await count.press('Enter');
    await count.blur();
    await expect
      .poll(() => page.locator('.ml-fitting-panel .ml-error').textContent())
      .toBe('Too few points: 9 control points need at least 9 samples, got 7.');
    expect((await fitLayer(page)).curveVisible).toBe(false);
    await page.keyboard.press('Control+z');
    await expect.poll(() => page.locator('.ml-fitting-panel .ml-error').textContent()).toBe('');
  });

  it('shares the fit by link', async () => {
    await page.evaluate(() => (window as unknown as LabWindow).__motionLab.settled());
    const scene = await sceneOf(page);
    const fresh = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const other = await fresh.newPage();
    await other.goto(page.url());
    await other.waitForFunction(
      () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
    );
    expect((await sceneOf(other)).fit).toEqual(scene.fit);
    expect((await fitLayer(other)).controlPoints).toBe(scene.fit!.controlPoints);
    expect(uncaughtErrors(page)).toEqual([]);
    expect(uncaughtErrors(other)).toEqual([]);
    await fresh.close();
  });
});
