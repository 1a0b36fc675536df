// Shareable scenes in a real Chromium on the production build: a copied link opens the exact scene
// (same value, same pixels) in a fresh browser profile; a broken link shows what was wrong and
// keeps the earlier scene; a pasted link is one undo step; the embed view fills an iframe.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, BrowserContext, Page } from 'playwright';
import {
  canvasPixels,
  differingPixels,
  launch,
  pauseAt,
  sceneOf,
  uncaughtErrors,
  type LabWindow,
} from './browser';
import { baseUrl } from './browser';

let browser: Browser;
let context: BrowserContext;
let page: Page;
let link = '';

const SIZE = { width: 1000, height: 680 };

async function open(on: BrowserContext, url: string): Promise<Page> {
  const opened = await on.newPage();
  await opened.goto(url);
  await opened.waitForFunction(
    () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
  );
  return opened;
}

beforeAll(async () => {
  browser = await launch();
  context = await browser.newContext({
    viewport: SIZE,
    permissions: ['clipboard-read', 'clipboard-write'],
  });
  page = await open(context, baseUrl());
});
afterAll(async () => {
  await browser?.close();
});

describe('sharing a scene by link', () => {
  it('copies a link that opens the exact scene, with the same pixels, in a fresh profile', async () => {
    // An edit of the user's own: type a coordinate for point 3.
    await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.editor.select({
        curveId: 'curve-1',
        pointIndex: 2,
      }),
    );
    const x = page.getByLabel('x coordinate of the selected point');
    await x.fill('0.123456789012345');
    await x.press('Enter');
    await pauseAt(page, 37);
    await page.getByRole('button', { name: 'Copy a link to this exact scene' }).click();
    await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).toMatch(/#s=/);
    link = await page.evaluate(() => navigator.clipboard.readText());
    expect(link).toBe(page.url());
    const scene = await sceneOf(page);
    expect(scene.curves[0]!.points[2]![0]).toBe(0.123456789012345);

    const fresh = await browser.newContext({ viewport: SIZE });
    const other = await open(fresh, link);
    expect(await sceneOf(other)).toEqual(scene);
    await pauseAt(other, 37);
    const a = await canvasPixels(page);
    const b = await canvasPixels(other);
    expect(a.width).toBe(b.width);
    // Same scene, frame, camera and canvas size: the pictures agree up to rasterizer noise.
    expect(differingPixels(a, b)).toBeLessThan(0.001);
    expect(uncaughtErrors(other)).toEqual([]);
    await fresh.close();
  });

  it('shows what was wrong with a broken link and keeps the earlier scene', async () => {
    const earlier = await sceneOf(page);
    const truncated = link.slice(0, link.indexOf('#s=') + 40);
    for (const broken of [truncated, `${baseUrl()}#s=not*base64!`]) {
      const other = await open(context, broken);
      const alert = other.getByRole('alert').first();
      await alert.waitFor();
      expect(await alert.textContent()).toMatch(
        /This link could not be opened: .+ Showing your last scene instead\./,
      );
      expect(await sceneOf(other)).toEqual(earlier);
      // Dismissible, and the app still works.
      await other.getByRole('button', { name: 'Dismiss this message' }).click();
      expect(await other.getByRole('alert').count()).toBe(0);
      expect(uncaughtErrors(other)).toEqual([]);
      await other.close();
    }
  });

  it('opens a pasted link (hashchange) as one undoable step', async () => {
    const before = await sceneOf(page);
    const other = await open(await browser.newContext({ viewport: SIZE }), baseUrl());
    const defaultLink = await other.evaluate(async () => {
      const lab = (window as unknown as LabWindow).__motionLab;
      return lab.sharing.link();
    });
    const hash = defaultLink.slice(defaultLink.indexOf('#'));
    await page.evaluate((h) => {
      location.hash = h;
    }, hash);
    await expect
      .poll(async () => (await sceneOf(page)).curves[0]!.points[2]![0])
      .not.toBe(0.123456789012345);
    expect(await sceneOf(page)).toEqual(await sceneOf(other));
    await page.keyboard.press('Control+z');
    expect((await sceneOf(page)).curves).toEqual(before.curves);
  });

  it('copies embed code whose iframe shows only the canvas and the timeline, filling the frame', async () => {
    await page.getByRole('button', { name: /Copy the <iframe> code/ }).click();
    await expect
      .poll(() => page.evaluate(() => navigator.clipboard.readText()))
      .toMatch(/^<iframe /);
    const code = await page.evaluate(() => navigator.clipboard.readText());
    expect(code).toMatch(/embed=1/);
    expect(code).toMatch(/width="800" height="500"/);

    const host = await browser.newPage({ viewport: { width: 900, height: 600 } });
    await host.setContent(`<!doctype html><title>Course page</title><h1>Lecture 4</h1>${code}`);
    const frame = host.frames().find((f) => f !== host.mainFrame())!;
    await frame.waitForFunction(
      () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
    );
    expect(await frame.locator('[role="toolbar"]').count()).toBe(0);
    expect(await frame.locator('.side').count()).toBe(0);
    expect(await frame.getByRole('group', { name: 'Timeline' }).isVisible()).toBe(true);
    const canvas = (await frame.locator('canvas.viewport__canvas').boundingBox())!;
    const timeline = (await frame.getByRole('group', { name: 'Timeline' }).boundingBox())!;
    const iframe = (await host.locator('iframe').boundingBox())!;
    expect(canvas.width).toBeCloseTo(iframe.width, -1);
    expect(canvas.height + timeline.height).toBeGreaterThan(iframe.height - 20);
    const full = await frame.getByRole('link', { name: /Open in Motion Lab/ }).getAttribute('href');
    expect(full).toMatch(/#s=/);
    expect(full).not.toMatch(/embed=1/);
    await host.close();
  });

  it('threw no uncaught exception', () => {
    expect(uncaughtErrors(page)).toEqual([]);
  });
});
