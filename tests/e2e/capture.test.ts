// The Capture panel in the production build: import a CSV with two bad rows (the message names
// their lines, the rest loads), compare two smoothers side by side, use one's output as the
// object's path, and open the same capture and path from the link on a fresh page.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { smootherResults } from '../../src/sim/capture/edits';
import { launch, openApp, pauseAt, sceneOf, uncaughtErrors, type LabWindow } from './browser';

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1280, height: 900 });
  page.setDefaultTimeout(15_000);
  await pauseAt(page, 0);
  await page.getByRole('tab', { name: 'Capture' }).click();
});
afterAll(async () => {
  await browser?.close();
});

/** A hand-made capture: 12 rows of a noisy line, line 4 has "abc" for x, line 8 lacks z. */
const CSV = [
  't,x,y,z',
  '0,0.00,0,0.01',
  '0.1,0.21,0,-0.02',
  '0.2,abc,0,0.01',
  '0.3,0.58,0,0.03',
  '0.4,0.83,0,-0.01',
  '0.5,1.01,0,0.02',
  '0.6,1.19',
  '0.7,1.42,0,0.00',
  '0.8,1.61,0,-0.03',
  '0.9,1.78,0,0.01',
  '1.0,2.02,0,0.02',
  '1.1,2.19,0,-0.01',
  '1.2,2.41,0,0.00',
].join('\n');

/** The smoothed lines the capture layer draws, by name, with their vertex counts. */
function drawnLines(target: Page) {
  return target.evaluate(async () => {
    for (let i = 0; i < 3; i++) await new Promise((resolve) => requestAnimationFrame(resolve));
    const root = (window as unknown as LabWindow).__motionLab.viewport.root;
    const lines: Record<string, number> = {};
    root.traverse((o) => {
      const geometry = (
        o as unknown as { geometry?: { getAttribute(n: string): { count: number } } }
      ).geometry;
      if (o.name.startsWith('smoothed ') && geometry)
        lines[o.name] = geometry.getAttribute('position').count;
    });
    return lines;
  });
}

describe('the Capture panel in the app', () => {
  it('imports a CSV with two bad rows: both named by line, the other eleven kept', async () => {
    await page.getByLabel('CSV text: t, x, y, z per line').fill(CSV);
    await page.getByRole('button', { name: 'Import pasted CSV' }).click();
    const problems = page.locator('[data-role="csv-problems"] li');
    await expect.poll(() => problems.count()).toBe(2);
    const texts = await problems.allTextContents();
    expect(texts[0]).toMatch(/^line 4: x is not a number: "abc"/);
    expect(texts[1]).toMatch(/^line 8: missing column/);
    const scene = await sceneOf(page);
    const source = scene.capture!.source;
    expect(source.kind).toBe('samples');
    if (source.kind !== 'samples') return;
    expect(source.times).toHaveLength(11);
    expect(source.points[2]).toEqual([0.58, 0, 0.03]);
  });

  it('compares two smoothers side by side: two rows of readouts, two lines in 3D', async () => {
    // The default capture compares three; remove the 5-point cubic to compare two.
    await page
      .locator('[data-smoother="smoother-2"]')
      .getByRole('button', { name: 'Remove' })
      .click();
    const rows = page.locator('[data-role="smoother-readouts"] tbody tr');
    await expect.poll(() => rows.count()).toBe(2);
    const cells = await rows.first().locator('td').allTextContents();
    expect(cells[0]).toBe('—'); // no truth for an imported file
    expect(Number(cells[1])).toBeGreaterThan(0); // residual RMS
    expect(cells[3]).toBe('0.375'); // the 3-point average's Σw² = 3/8
    const lines = await drawnLines(page);
    expect(lines).toEqual({ 'smoothed smoother-1': 11, 'smoothed smoother-3': 11 });
  });

  it('uses the Gaussian’s output as the path the object follows', async () => {
    await page
      .locator('[data-smoother="smoother-3"]')
      .getByRole('button', { name: 'Use as path' })
      .click();
    await expect.poll(async () => (await sceneOf(page)).curves.length).toBe(2);
    const scene = await sceneOf(page);
    const curve = scene.curves[1]!;
    expect(curve.type).toBe('catmull-rom');
    expect(curve.points).toHaveLength(64);
    expect(scene.objects[0]!.curveId).toBe(curve.id);
    // The path starts and ends at the Gaussian's first and last outputs, as the core gives them.
    const [, gaussian] = smootherResults(scene.capture!);
    if (!gaussian!.outcome.ok) throw new Error('the Gaussian must run on 11 samples');
    const out = gaussian!.outcome.smoothing.points;
    expect(curve.points[0]).toEqual(out[0]);
    expect(curve.points[63]).toEqual(out[out.length - 1]);
  });

  it('a fresh page from the link shows the same capture, smoothers and path', async () => {
    await page.evaluate(() => (window as unknown as LabWindow).__motionLab.settled());
    const scene = await sceneOf(page);
    const fresh = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const other = await fresh.newPage();
    await other.goto(page.url());
    await other.waitForFunction(
      () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
    );
    const opened = await sceneOf(other);
    expect(opened.capture).toEqual(scene.capture);
    expect(opened.curves).toEqual(scene.curves);
    expect(await drawnLines(other)).toEqual(await drawnLines(page));
    expect(uncaughtErrors(page)).toEqual([]);
    expect(uncaughtErrors(other)).toEqual([]);
    await fresh.close();
  });
});
