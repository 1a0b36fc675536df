// Issue 13: no valid-looking link may freeze the tab. The links that froze it (a single Bézier
// of degree 999: no first frame in 30 s; a 2,000 × 1,000 fit: the same) are now refused by the
// schema with a message naming the cap, and the page opens its fallback scene and draws. In an
// embed, a hash change replaces the scene without an undo step.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { encodeScene, encodeText } from '../../src/sim/sharing/codec';
import { createCurveSpec, createScene, defaultScene } from '../../src/sim/default-scene';
import { buildHash } from '../../src/sim/sharing/link';
import { launch, openApp, uncaughtErrors, type LabWindow } from './browser';

let browser: Browser;
beforeAll(async () => {
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

/** The texts of the error notices shown now. */
const errorNotices = (page: Page): Promise<string[]> =>
  page.locator('.notice--error .notice__text').allTextContents();

const points = (n: number) =>
  Array.from({ length: n }, (_, i) => [Math.cos(i / 10) * 4, 0, Math.sin(i / 10) * 4] as const);

describe('links that froze the tab', () => {
  it('one Bézier of 1,000 points (degree 999): refused naming the cap, the page draws', async () => {
    const curve = createCurveSpec({
      type: 'bezier',
      bezier: { mode: 'single' },
      points: points(1000),
    });
    const scene = createScene({ curves: [curve] });
    // encodeText: encodeScene itself refuses to make such a link.
    const link = await encodeText(JSON.stringify(scene));
    const page = await openApp(browser, buildHash({ scene: link }));
    const errors = await errorNotices(page);
    expect(errors.join(' ')).toMatch(
      /curves\[0\]\.bezier\.mode must be 'piecewise-cubic' for a curve of 1000 points \(one Bézier curve may have at most 41 points/,
    );
    const shown = await page.evaluate(
      () => (window as unknown as LabWindow).__motionLab.store.scene,
    );
    expect(shown.curves.every((c) => c.points.length <= 41 || c.bezier.mode !== 'single')).toBe(
      true,
    );
    expect(uncaughtErrors(page)).toEqual([]);
    await page.close();
  });

  it('a fit of 2,000 samples × 1,000 control points: refused naming the cap', async () => {
    const samples = Array.from({ length: 2000 }, (_, j) => ({
      t: j / 20,
      p: [j / 100, Math.sin(j / 50), 0],
    }));
    const scene = {
      ...defaultScene(),
      fit: { samples, order: 4, controlPoints: 1000, solver: 'qr' },
    };
    const page = await openApp(
      browser,
      buildHash({ scene: await encodeText(JSON.stringify(scene)) }),
    );
    expect((await errorNotices(page)).join(' ')).toMatch(/fit\.controlPoints must be at most 200/);
    expect(uncaughtErrors(page)).toEqual([]);
    await page.close();
  });
});

describe('embed mode', () => {
  it('a hash change opens the new scene without an undo step (outside an embed it makes one)', async () => {
    const first = await encodeScene({ ...defaultScene(), title: 'First' });
    const second = await encodeScene({ ...defaultScene(), title: 'Second' });
    for (const embed of [true, false]) {
      const page = await openApp(browser, buildHash({ scene: first, embed }));
      await page.evaluate(
        (hash) => {
          location.hash = hash;
        },
        buildHash({ scene: second, embed }),
      );
      await page.waitForFunction(
        () => (window as unknown as LabWindow).__motionLab.store.scene.title === 'Second',
      );
      const canUndo = await page.evaluate(
        () => (window as unknown as LabWindow).__motionLab.store.canUndo,
      );
      expect(canUndo).toBe(!embed);
      await page.close();
    }
  });
});
