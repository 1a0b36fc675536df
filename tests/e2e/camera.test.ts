// Issue 10 §3 in the production build: the arena example's camera view in the picture-in-picture
// inset shows the object it looks at (pixels of the object's colour inside the inset); the
// Cameras tab switches the view off and to the main view; a link opened fresh reproduces the
// cameras and the view (the same scene, the same picture).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import {
  canvasPixels,
  differingPixels,
  launch,
  openApp,
  pauseAt,
  sceneOf,
  uncaughtErrors,
  type LabWindow,
  type Pixels,
} from './browser';

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1280, height: 860 });
});
afterAll(async () => {
  await browser?.close();
});

type Rect = { x: number; y: number; width: number; height: number };

/** Pixels near the box's colour #e4572e inside `rect` (drawing-buffer pixels, bottom-up). */
function objectPixels(p: Pixels, rect: Rect): number {
  let count = 0;
  for (let y = rect.y; y < rect.y + rect.height; y++) {
    for (let x = rect.x; x < rect.x + rect.width; x++) {
      const i = (y * p.width + x) * 4;
      const [r, g, b] = [p.data[i]!, p.data[i + 1]!, p.data[i + 2]!];
      if (r > 140 && r - g > 60 && r - b > 80) count += 1;
    }
  }
  return count;
}

async function drawAndRead(target: Page): Promise<{ pixels: Pixels; inset: Rect | null }> {
  const pixels = await canvasPixels(target);
  const inset = await target.evaluate(
    () => (window as unknown as LabWindow).__motionLab.viewport.lastInset,
  );
  return { pixels, inset };
}

describe('cameras in the app', () => {
  it('the camera inset shows the object from the camera; off and main switch it', async () => {
    await page
      .getByRole('combobox', { name: 'Open an example scene' })
      .selectOption('arena-camera');
    await pauseAt(page, 0);
    const shown = await drawAndRead(page);
    expect(shown.inset).not.toBeNull();
    const inside = objectPixels(shown.pixels, shown.inset!);
    expect(inside).toBeGreaterThan(20);

    await page.getByRole('tab', { name: 'Cameras', exact: true }).click();
    const view = page.locator('[data-field="camera-view"]');
    await view.selectOption('off');
    await pauseAt(page, 0);
    const off = await drawAndRead(page);
    expect(off.inset).toBeNull();
    expect(objectPixels(off.pixels, shown.inset!)).toBeLessThan(inside / 2);

    await view.selectOption('main');
    await pauseAt(page, 0);
    const main = await drawAndRead(page);
    expect(main.inset).not.toBeNull();
    // The camera's view fills the canvas now: the box is seen large, outside the inset too.
    const full = { x: 0, y: 0, width: main.pixels.width, height: main.pixels.height };
    expect(objectPixels(main.pixels, full)).toBeGreaterThan(inside);
    await expect
      .poll(() => page.locator('[data-test="camera-status"]').textContent())
      .toContain('status: ok');
    expect(uncaughtErrors(page)).toEqual([]);
  });

  it('a link opened fresh reproduces the cameras and the view', async () => {
    await page.getByRole('combobox', { name: 'Open an example scene' }).selectOption('coi-modes');
    await pauseAt(page, 40);
    const scene = await sceneOf(page);
    expect(scene.cameras?.length).toBe(3);
    const before = await drawAndRead(page);
    const hash = await page.evaluate(() => location.hash);
    const fresh = await openApp(browser, hash, { width: 1280, height: 860 });
    await pauseAt(fresh, 40);
    expect(await sceneOf(fresh)).toEqual(scene);
    const after = await drawAndRead(fresh);
    expect(after.inset).toEqual(before.inset);
    const region = (p: Pixels, r: Rect): Pixels => {
      const data = new Uint8Array(r.width * r.height * 4);
      for (let y = 0; y < r.height; y++) {
        const from = ((r.y + y) * p.width + r.x) * 4;
        data.set(p.data.subarray(from, from + r.width * 4), y * r.width * 4);
      }
      return { width: r.width, height: r.height, data };
    };
    expect(
      differingPixels(region(before.pixels, before.inset!), region(after.pixels, after.inset!)),
    ).toBeLessThan(0.01);
    await fresh.close();
  });
});
