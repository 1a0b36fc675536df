// The Surface panel in the production build: pick A and B with clicks on the mesh, see the
// three default paths drawn and the four lengths in the table, put the object on the valley
// path (it stands on the surface), and open the same from the link on a fresh page.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { createSurface, TWO_HILLS } from '../../src/core/surface';
import {
  launch,
  openApp,
  pauseAt,
  sceneOf,
  screenPosition,
  uncaughtErrors,
  type LabWindow,
} from './browser';

let browser: Browser;
let page: Page;
const hills = createSurface({ kind: 'preset', ...TWO_HILLS });
if (!hills.ok) throw new Error('the preset must build');
const f = hills.surface;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1280, height: 900 });
  page.setDefaultTimeout(30_000);
  await pauseAt(page, 0);
  await page.getByRole('tab', { name: 'Surface' }).click();
  await page.getByRole('button', { name: 'Show surface' }).click();
});
afterAll(async () => {
  await browser?.close();
});

/** The surface paths drawn in 3D, by kind, with their vertex counts. */
function drawnPaths(target: Page) {
  return target.evaluate(async () => {
    for (let i = 0; i < 3; i++) await new Promise((resolve) => requestAnimationFrame(resolve));
    const root = (window as unknown as LabWindow).__motionLab.viewport.root;
    const paths: Record<string, number> = {};
    root.traverse((o) => {
      const geometry = (
        o as unknown as { geometry?: { getAttribute(n: string): { count: number } } }
      ).geometry;
      if (o.name.startsWith('surface path ') && geometry)
        paths[o.name.slice('surface path '.length)] = geometry.getAttribute('position').count;
    });
    return paths;
  });
}

const lengths = (target: Page) =>
  target.locator('[data-role="surface-paths"] [data-role="length"]').allTextContents();

async function pick(which: 'A' | 'B', x: number, z: number): Promise<void> {
  await page.getByRole('button', { name: `Pick ${which}` }).click();
  const at = await screenPosition(page, [x, f.height(x, z), z]);
  await page.mouse.click(at.x, at.y);
}

describe('the Surface panel in the app', () => {
  it('picks A and B with clicks on the mesh', async () => {
    await pick('A', -2, 1.2);
    await expect
      .poll(async () => (await sceneOf(page)).surface!.a[0], { timeout: 30_000 })
      .not.toBe(-2.2);
    await pick('B', 2, -1.3);
    await expect
      .poll(async () => (await sceneOf(page)).surface!.b[0], { timeout: 30_000 })
      .not.toBe(2.2);
    const { a, b } = (await sceneOf(page)).surface!;
    // The click lands within a pixel or two of the aimed point: a few hundredths on the ground.
    expect(Math.hypot(a[0] + 2, a[1] - 1.2)).toBeLessThan(0.05);
    expect(Math.hypot(b[0] - 2, b[1] + 1.3)).toBeLessThan(0.05);
  });

  it('shows three paths in 3D and four lengths in the table, the geodesic the shortest', async () => {
    await expect.poll(async () => (await lengths(page)).length, { timeout: 30_000 }).toBe(4);
    const values = (await lengths(page)).map(Number);
    values.forEach((v) => expect(v).toBeGreaterThan(4));
    expect(Math.min(...values)).toBe(values[3]);
    const paths = await drawnPaths(page);
    expect(Object.keys(paths).sort()).toEqual(['geodesic', 'planeCut', 'valley']);
  });

  it('the object rides the valley path standing on the surface', async () => {
    await page.locator('[data-path="valley"]').getByRole('button', { name: 'Ride' }).click();
    await expect.poll(async () => (await sceneOf(page)).surface!.pathCurveId).not.toBeNull();
    const scene = await sceneOf(page);
    expect(scene.objects[0]!.curveId).toBe(scene.surface!.pathCurveId);
    for (const frame of [20, 60, 100]) {
      await pauseAt(page, frame);
      const [p] = await page.evaluate(async () => {
        await new Promise((resolve) => requestAnimationFrame(resolve));
        return (window as unknown as LabWindow).__motionLab.objectPositions();
      });
      // A 64-point polyline through the path's points: its chords sit within 0.02 of the surface.
      expect(Math.abs(p![1] - f.height(p![0], p![2]))).toBeLessThan(0.02);
    }
  });

  it('a fresh page from the link shows the same surface, points, paths and lengths', async () => {
    await page.evaluate(() => (window as unknown as LabWindow).__motionLab.settled());
    const scene = await sceneOf(page);
    const before = await lengths(page);
    const fresh = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const other = await fresh.newPage();
    other.setDefaultTimeout(30_000);
    await other.goto(page.url());
    await other.waitForFunction(
      () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
    );
    expect((await sceneOf(other)).surface).toEqual(scene.surface);
    await other.getByRole('tab', { name: 'Surface' }).click();
    await expect.poll(async () => lengths(other), { timeout: 30_000 }).toEqual(before);
    expect(await drawnPaths(other)).toEqual(await drawnPaths(page));
    expect(uncaughtErrors(page)).toEqual([]);
    expect(uncaughtErrors(other)).toEqual([]);
    await fresh.close();
  });
});
