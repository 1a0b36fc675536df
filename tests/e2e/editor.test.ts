// The 3D editor as a new user meets it, in a real Chromium on the production build: place four
// points by clicking, drag one and see the beads move, undo and redo, play with Space, and type
// a coordinate (NaN is refused with a message).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import type { Vec3 } from '../../src/core/vector';
import {
  canvasPixels,
  differingPixels,
  launch,
  openApp,
  sceneOf,
  screenPosition,
  uncaughtErrors,
  type LabWindow,
} from './browser';

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1100, height: 720 });
  // Hold the animation still, so pixels change only because of what the test does.
  await page.evaluate(() => (window as unknown as LabWindow).__motionLab.playback.pause());
});
afterAll(async () => {
  await browser?.close();
});

const CLICKS = [
  [0.22, 0.62],
  [0.4, 0.35],
  [0.6, 0.6],
  [0.78, 0.38],
] as const;

async function newCurvePoints(): Promise<Vec3[]> {
  const scene = await sceneOf(page);
  return [...scene.curves[scene.curves.length - 1]!.points];
}

describe('drawing and editing a curve', () => {
  it('places four points where the user clicks, on the XZ work plane', async () => {
    await page.getByRole('button', { name: /Start a new curve/ }).click();
    const box = (await page.locator('canvas.viewport__canvas').boundingBox())!;
    const clicked: { x: number; y: number }[] = [];
    for (const [fx, fy] of CLICKS) {
      const x = box.x + fx * box.width;
      const y = box.y + fy * box.height;
      await page.mouse.click(x, y);
      clicked.push({ x, y });
    }
    const points = await newCurvePoints();
    expect(points).toHaveLength(4);
    for (let i = 0; i < 4; i += 1) {
      expect(points[i]![1]).toBeCloseTo(0, 9);
      const shown = await screenPosition(page, points[i]!);
      expect(Math.abs(shown.x - clicked[i]!.x)).toBeLessThan(1.5);
      expect(Math.abs(shown.y - clicked[i]!.y)).toBeLessThan(1.5);
    }
    const scene = await sceneOf(page);
    expect(scene.objects.some((o) => o.curveId === scene.curves[scene.curves.length - 1]!.id)).toBe(
      true,
    );
  });

  it('drags a point on the work plane; the beads and the pixels follow; one undo step', async () => {
    await page.keyboard.press('Escape'); // leave draw mode
    const before = await sceneOf(page);
    const beadsBefore = await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.beads('equalS'),
    );
    const pixelsBefore = await canvasPixels(page);
    const points = await newCurvePoints();
    const start = await screenPosition(page, points[1]!);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x + 70, start.y + 50, { steps: 8 });
    await page.mouse.up();

    const moved = await newCurvePoints();
    expect(moved[1]![1]).toBeCloseTo(0, 9);
    expect(Math.hypot(moved[1]![0] - points[1]![0], moved[1]![2] - points[1]![2])).toBeGreaterThan(
      0.1,
    );
    const end = await screenPosition(page, moved[1]!);
    expect(Math.abs(end.x - (start.x + 70))).toBeLessThan(1.5);
    expect(Math.abs(end.y - (start.y + 50))).toBeLessThan(1.5);
    for (const i of [0, 2, 3]) expect(moved[i]).toEqual(points[i]);

    const beadsAfter = await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.beads('equalS'),
    );
    expect(beadsAfter).not.toEqual(beadsBefore);
    expect(differingPixels(pixelsBefore, await canvasPixels(page))).toBeGreaterThan(0.0005);

    // The whole drag (eight moves) is one step back.
    await page.keyboard.press('Control+z');
    expect(await sceneOf(page)).toEqual(before);
    await page.keyboard.press('Control+Shift+z');
    expect((await newCurvePoints())[1]).toEqual(moved[1]);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+y');
    expect((await newCurvePoints())[1]).toEqual(moved[1]);
  });

  it('inserts a point after the selected one with I and deletes it with Delete', async () => {
    const points = await newCurvePoints();
    const at = await screenPosition(page, points[1]!);
    await page.mouse.click(at.x, at.y);
    await page.keyboard.press('i');
    const inserted = await newCurvePoints();
    expect(inserted).toHaveLength(5);
    expect(inserted[2]).toEqual([
      (points[1]![0] + points[2]![0]) / 2,
      (points[1]![1] + points[2]![1]) / 2,
      (points[1]![2] + points[2]![2]) / 2,
    ]);
    await page.keyboard.press('Delete');
    expect(await newCurvePoints()).toEqual(points);
  });

  it('refuses NaN and text in the point inspector with a message, and takes a number', async () => {
    const points = await newCurvePoints();
    const at = await screenPosition(page, points[0]!);
    await page.mouse.click(at.x, at.y);
    const before = await sceneOf(page);
    const x = page.getByLabel('x coordinate of the selected point');
    for (const bad of ['NaN', 'abc', '1e999']) {
      await x.fill(bad);
      await x.press('Enter');
      const message = page.locator('[data-test="inspector-message"]');
      await expect.poll(() => message.textContent()).toMatch(/not a number/);
      expect(await message.isVisible()).toBe(true);
      expect(await x.getAttribute('aria-invalid')).toBe('true');
      expect(await sceneOf(page)).toEqual(before);
    }
    await x.fill('1.25');
    await x.press('Enter');
    expect((await newCurvePoints())[0]![0]).toBe(1.25);
    expect(await page.locator('[data-test="inspector-message"]').textContent()).toBe('');
  });

  it('plays and pauses with Space; the frame counter advances', async () => {
    await page
      .locator('body')
      .click({ position: { x: 5, y: 5 } })
      .catch(() => undefined);
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    const readout = page.locator('[data-test="frame-readout"]');
    const first = await readout.textContent();
    const frameBefore = await page.evaluate(
      () => (window as unknown as LabWindow).__motionLab.playback.frame,
    );
    await page.keyboard.press(' ');
    expect(
      await page.evaluate(() => (window as unknown as LabWindow).__motionLab.playback.playing),
    ).toBe(true);
    await expect.poll(() => readout.textContent(), { timeout: 15_000 }).not.toBe(first);
    await page.keyboard.press(' ');
    const state = await page.evaluate(() => {
      const lab = (window as unknown as LabWindow).__motionLab;
      return { playing: lab.playback.playing, frame: lab.playback.frame };
    });
    expect(state.playing).toBe(false);
    expect(state.frame).not.toBe(frameBefore);
    // Arrow keys step whole frames while paused.
    await page.keyboard.press('Home');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    expect(
      await page.evaluate(() => (window as unknown as LabWindow).__motionLab.playback.frame),
    ).toBe(2);
    await expect.poll(() => readout.textContent()).toMatch(/^Frame 2 \//);
  });

  it('threw no uncaught exception', () => {
    expect(uncaughtErrors(page)).toEqual([]);
  });
});

describe('on a phone', () => {
  it('puts the side panel below the view, fits the width, and adds a point with a tap', async () => {
    const context = await browser.newContext({
      viewport: { width: 390, height: 844 },
      hasTouch: true,
      isMobile: true,
    });
    const phone = await context.newPage();
    await phone.goto(page.url().split('#')[0]!);
    await phone.waitForFunction(
      () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
    );
    const view = (await phone.locator('canvas.viewport__canvas').boundingBox())!;
    const side = (await phone.locator('#side-panel').boundingBox())!;
    expect(side.y).toBeGreaterThanOrEqual(view.y + view.height - 1);
    expect(view.width).toBeGreaterThan(380);
    expect(await phone.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
      391,
    );

    await phone.evaluate(() => (window as unknown as LabWindow).__motionLab.playback.pause());
    const before = (await sceneOf(phone)).curves[0]!.points.length;
    await phone.getByRole('button', { name: /Draw mode/ }).tap();
    await phone.touchscreen.tap(view.x + view.width * 0.5, view.y + view.height * 0.7);
    await expect.poll(async () => (await sceneOf(phone)).curves[0]!.points.length).toBe(before + 1);
    expect(uncaughtErrors(phone)).toEqual([]);
    await context.close();
  });
});
