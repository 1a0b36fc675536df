// The Keyframes panel in the production build: draw two key shapes with the pointer, scrub and
// see the inbetween drawn where the core puts it, add a moving point and bend its path and see
// the inbetweens follow it, then open the link fresh and get the same key shapes.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { inbetweenAt } from '../../src/sim/inbetween/evaluate';
import { planeTransform } from '../../src/ui/inbetween/model';
import { launch, openApp, pauseAt, sceneOf, uncaughtErrors, type LabWindow } from './browser';

let browser: Browser;
let page: Page;
const plane = planeTransform(360);

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1280, height: 900 });
  page.setDefaultTimeout(15_000);
  await pauseAt(page, 0);
  await page.getByRole('tab', { name: 'Keyframes' }).click();
});
afterAll(async () => {
  await browser?.close();
});

/** Page coordinates of a plane point on the drawing canvas. */
async function onCanvas(p: readonly [number, number]): Promise<{ x: number; y: number }> {
  const box = (await page.locator('.keyframes__canvas').boundingBox())!;
  const [cx, cy] = plane.toCanvas(p);
  return { x: box.x + (cx * box.width) / 360, y: box.y + (cy * box.height) / 360 };
}

async function click(p: readonly [number, number]): Promise<void> {
  const at = await onCanvas(p);
  await page.mouse.click(at.x, at.y);
}

async function drag(from: readonly [number, number], to: readonly [number, number]): Promise<void> {
  const a = await onCanvas(from);
  const b = await onCanvas(to);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2, { steps: 3 });
  await page.mouse.move(b.x, b.y, { steps: 3 });
  await page.mouse.up();
}

/** The colour of the drawing canvas at a plane point (RGBA). */
function pixelAt(p: readonly [number, number]): Promise<number[]> {
  const [cx, cy] = plane.toCanvas(p);
  return page.evaluate(
    async ([x, y]) => {
      await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
      const canvas = document.querySelector('.keyframes__canvas') as HTMLCanvasElement;
      return [...canvas.getContext('2d')!.getImageData(Math.round(x!), Math.round(y!), 1, 1).data];
    },
    [cx, cy],
  );
}

const INBETWEEN_RED = [0xe4, 0x57, 0x2e];
const isRed = (rgba: number[]): boolean =>
  rgba[3]! > 200 && rgba.slice(0, 3).every((c, i) => Math.abs(c - INBETWEEN_RED[i]!) < 40);

const SQUARE: [number, number][] = [
  [-2, 2],
  [-2, -2],
  [2, -2],
  [2, 2],
];
const BIG: [number, number][] = [
  [-4, 4],
  [-4, -4],
  [4, -4],
  [4, 4],
];

describe('key shapes drawn with the pointer', () => {
  it('draws two key shapes and shows the inbetween where the core puts it when scrubbed', async () => {
    await page.getByRole('button', { name: 'Key at this frame' }).click();
    for (const p of SQUARE) await click(p);
    await page.getByRole('checkbox', { name: 'closed', exact: true }).check();
    await pauseAt(page, 60);
    await page.getByRole('button', { name: 'Key at this frame' }).click();
    for (let i = 0; i < 4; i++) await drag(SQUARE[i]!, BIG[i]!);
    const scene = await sceneOf(page);
    expect(scene.keyframes!.keys.map((k) => k.frame)).toEqual([0, 60]);
    expect(scene.keyframes!.keys[0]!.points).toEqual(SQUARE);
    expect(scene.keyframes!.keys[1]!.points).toEqual(BIG);
    expect(scene.keyframes!.keys[1]!.closed).toBe(true);

    await pauseAt(page, 30);
    const at = inbetweenAt(scene.keyframes!, 30);
    // Halfway between the squares of half-width 2 and 4: the corner at (3, 3).
    const corner = at.points.reduce((best, p) => (p[0] + p[1] > best[0] + best[1] ? p : best));
    expect(corner[0]).toBeCloseTo(3, 1);
    expect(corner[1]).toBeCloseTo(3, 1);
    expect(isRed(await pixelAt([3, 0]))).toBe(true);
    expect(isRed(await pixelAt([2, 0]))).toBe(false);
    await expect
      .poll(() => page.locator('.keyframes__status').textContent())
      .toMatch(/50% of pair 1/);
  });

  it('adds a moving point, bends its path, and the inbetweens follow it', async () => {
    await pauseAt(page, 30);
    await page.getByRole('button', { name: 'Add moving point' }).click();
    await click([2, 2]);
    await click([4, 4]);
    let scene = await sceneOf(page);
    expect(scene.keyframes!.mode).toBe('reeves');
    expect(scene.keyframes!.movingPoints).toHaveLength(1);
    expect(scene.keyframes!.movingPoints[0]!.via).toEqual([[3, 3]]);
    await drag([3, 3], [5, 1]);
    scene = await sceneOf(page);
    expect(scene.keyframes!.movingPoints[0]!.via).toEqual([[5, 1]]);
    const at = inbetweenAt(scene.keyframes!, 30);
    const m = at.movingPoints[0]!;
    // Halfway in time along its bent path it has left the straight line x = y for the via side.
    expect(m.at[0] - m.at[1]).toBeGreaterThan(1);
    const nearest = at.points.reduce((best, p) =>
      (p[0] - m.at[0]) ** 2 + (p[1] - m.at[1]) ** 2 <
      (best[0] - m.at[0]) ** 2 + (best[1] - m.at[1]) ** 2
        ? p
        : best,
    );
    expect(Math.abs(nearest[0] - m.at[0]) + Math.abs(nearest[1] - m.at[1])).toBeLessThan(0.2);
    // The moving point is drawn (green) where the core says it is at this frame.
    const green = await pixelAt(m.at);
    expect(
      Math.abs(green[0]! - 0x76) + Math.abs(green[1]! - 0xb0) + Math.abs(green[2]! - 0x41),
    ).toBeLessThan(60);
  });

  it('opens the link fresh with the same key shapes and moving point', async () => {
    await page.evaluate(() => (window as unknown as LabWindow).__motionLab.settled());
    const hash = await page.evaluate(() => location.hash);
    const before = await sceneOf(page);
    const fresh = await openApp(browser, hash, { width: 1280, height: 900 });
    const after = await sceneOf(fresh);
    expect(after.keyframes).toEqual(before.keyframes);
    expect(uncaughtErrors(page)).toEqual([]);
    expect(uncaughtErrors(fresh)).toEqual([]);
    await fresh.close();
  });
});
