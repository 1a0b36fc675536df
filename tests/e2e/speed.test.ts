// Issue 4, "Browser tests", as a new user would in the production build: pick the
// constant-acceleration preset, drag t₁ in the ease-curve editor, see v(t) change and the trail
// dots respread; bend a key's tangent until the object runs backwards, see the warning and take
// the monotone fix; share the link and get the same ease back in a fresh page.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { easeParabolic } from '../../src/core/speed/ease-parabolic';
import { findBackwardMotion } from '../../src/core/speed/backward-motion';
import { generalDistanceTime } from '../../src/core/speed/general-distance-time';
import { evaluateObject } from '../../src/sim/evaluate';
import type { Scene } from '../../src/sim/scene';
import { launch, openApp, pauseAt, sceneOf, uncaughtErrors, type LabWindow } from './browser';

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1280, height: 900 });
  page.setDefaultTimeout(15_000);
  await pauseAt(page, 0);
  await page.getByRole('tab', { name: 'Speed' }).click();
});
afterAll(async () => {
  await browser?.close();
});

type Dot = [number, number, number];

/** The trail dots as drawn: the instance translations of the trail's InstancedMesh. */
function trailDots(target: Page): Promise<Dot[]> {
  return target.evaluate(() => {
    const root = (window as unknown as LabWindow).__motionLab.viewport.root;
    const mesh = root.getObjectByName('motion trail dots') as unknown as {
      count: number;
      instanceMatrix: { array: ArrayLike<number> };
    } | null;
    if (!mesh) return [];
    const dots: [number, number, number][] = [];
    for (let i = 0; i < mesh.count; i++) {
      const m = mesh.instanceMatrix.array;
      dots.push([m[i * 16 + 12]!, m[i * 16 + 13]!, m[i * 16 + 14]!]);
    }
    return dots;
  });
}

/** Waits a few animation frames, so the app's loop has drawn the latest scene into its layers. */
async function rendered(target: Page): Promise<void> {
  await target.evaluate(async () => {
    for (let i = 0; i < 3; i++) await new Promise((resolve) => requestAnimationFrame(resolve));
  });
}

/** The page position of data (x, y) in the plot whose title is `title`. */
async function dataPoint(
  target: Page,
  title: string,
  x: number,
  y: number,
): Promise<{ x: number; y: number }> {
  const canvas = target
    .locator('figure', { has: target.locator('figcaption', { hasText: title }) })
    .locator('canvas');
  const box = (await canvas.boundingBox())!;
  const geometry = await canvas.evaluate((node) => ({
    area: node.dataset.plotArea!.split(' ').map(Number),
    xRange: node.dataset.xRange!.split(' ').map(Number),
    yRange: node.dataset.yRange!.split(' ').map(Number),
  }));
  const [left, top, width, height] = geometry.area as [number, number, number, number];
  const [x0, x1] = geometry.xRange as [number, number];
  const [y0, y1] = geometry.yRange as [number, number];
  return {
    x: box.x + left + ((x - x0) / (x1 - x0)) * width,
    y: box.y + top + (1 - (y - y0) / (y1 - y0)) * height,
  };
}

async function drag(
  target: Page,
  title: string,
  from: readonly [number, number],
  to: readonly [number, number],
): Promise<void> {
  const a = await dataPoint(target, title, from[0], from[1]);
  const b = await dataPoint(target, title, to[0], to[1]);
  await target.mouse.move(a.x, a.y);
  await target.mouse.down();
  await target.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2, { steps: 4 });
  await target.mouse.move(b.x, b.y, { steps: 4 });
  await target.mouse.up();
}

/** The largest plotted value, from the plot's text summary ("v(t): 243 points, from 0 to 0.0111."). */
async function plottedMaximum(target: Page, title: string, series: string): Promise<number> {
  const figure = target.locator('figure', {
    has: target.locator('figcaption', { hasText: title }),
  });
  const summary = (await figure.locator('p').textContent()) ?? '';
  const match = new RegExp(
    `${series.replace(/[()]/g, '\\$&')}: \\d+ points, from \\S+ to ([^ ]+?)\\.(\\s|$)`,
  ).exec(summary);
  if (!match) throw new Error(`no series ${series} in "${summary}"`);
  return Number(match[1]!.replace('−', '-'));
}

function expectedDots(scene: Scene): Dot[] {
  const object = scene.objects[0]!;
  return Array.from({ length: scene.timeline.frames + 1 }, (_, f) => [
    ...evaluateObject(scene, object, f).position,
  ]) as Dot[];
}

function expectDotsNear(actual: readonly Dot[], expected: readonly Dot[]): void {
  expect(actual).toHaveLength(expected.length);
  let worst = 0;
  actual.forEach((p, i) => {
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(p[c]! - expected[i]![c]!));
  });
  // The instance matrices are float32: a few ulps of coordinates of size ~5.
  expect(worst).toBeLessThan(1e-5);
}

const distance = (a: Dot, b: Dot) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('the ease-curve editor in the app', () => {
  it('drags t₁ of the constant-acceleration preset: v(t) changes and the trail respreads', async () => {
    await page.getByRole('button', { name: 'Constant acceleration', exact: true }).click();
    await page.getByLabel('Motion trail (a dot per frame)').check();
    let scene = await sceneOf(page);
    const frames = scene.timeline.frames;
    expect(scene.objects[0]!.speed).toEqual({ kind: 'parabolic', t1: 0.25, t2: 0.75 });
    expect(scene.objects[0]!.trail).toBe(true);
    await rendered(page);
    const before = await trailDots(page);
    expectDotsNear(before, expectedDots(scene));
    // Slow at the start (accelerating from rest), fast in the cruise: the dots say so.
    expect(distance(before[0]!, before[1]!)).toBeLessThan(distance(before[60]!, before[61]!) / 10);
    const v0 = easeParabolic(0.25, 0.75).cruiseSpeed / frames;
    // The summary gives four significant digits.
    expect(Math.abs((await plottedMaximum(page, 'Velocity v(t)', 'v(t)')) / v0 - 1)).toBeLessThan(
      5e-4,
    );

    // Drag the t₁ handle (at frame 30, s = v₀t₁/2) to frame 54.
    const title = 'Distance–time curve s(t)';
    const sAtT1 = easeParabolic(0.25, 0.75).position(0.25);
    await drag(page, title, [0.25 * frames, sAtT1], [54, sAtT1]);
    scene = await sceneOf(page);
    expect(scene.objects[0]!.speed).toEqual({ kind: 'parabolic', t1: 54 / frames, t2: 0.75 });
    await rendered(page);
    const v1 = easeParabolic(54 / frames, 0.75).cruiseSpeed / frames;
    expect(Math.abs((await plottedMaximum(page, 'Velocity v(t)', 'v(t)')) / v1 - 1)).toBeLessThan(
      5e-4,
    );
    expect(v1).toBeGreaterThan(v0);
    const after = await trailDots(page);
    expectDotsNear(after, expectedDots(scene));
    // A longer acceleration: at frame 40 the object has not come as far as before.
    expect(distance(after[0]!, after[40]!)).toBeLessThan(distance(before[0]!, before[40]!));
    // One drag, one undo step.
    await page.keyboard.press('Control+z');
    expect((await sceneOf(page)).objects[0]!.speed).toEqual({
      kind: 'parabolic',
      t1: 0.25,
      t2: 0.75,
    });
    await page.keyboard.press('Control+Shift+z');
    expect((await sceneOf(page)).objects[0]!.speed).toEqual({
      kind: 'parabolic',
      t1: 0.45,
      t2: 0.75,
    });
  });

  it('warns when a steep tangent makes the object run backwards, and the fix removes it', async () => {
    await page.getByRole('button', { name: 'Distance–time keys', exact: true }).click();
    let scene = await sceneOf(page);
    const frames = scene.timeline.frames;
    const speed = scene.objects[0]!.speed;
    if (speed.kind !== 'keys') throw new Error('keys expected');
    expect(speed.keys.map((k) => [k.t, k.s])).toEqual([
      [0, 0],
      [0.5, 0.4],
      [1, 1],
    ]);
    await rendered(page);
    const warning = page.locator('.ml-speed-panel .ml-warning');
    await expect.poll(() => warning.textContent()).toBe('');
    // Key 2's automatic tangent has slope (1 − 0)/(1 − 0) = 1; its handle sits 0.08 along it.
    const dt = 0.08 / Math.SQRT2;
    await drag(
      page,
      'Distance–time curve s(t)',
      [(0.5 + dt) * frames, 0.4 + dt],
      [0.52 * frames, 0.8],
    );
    scene = await sceneOf(page);
    const steep = scene.objects[0]!.speed;
    if (steep.kind !== 'keys') throw new Error('keys expected');
    expect(steep.keys[1]!.v!).toBeGreaterThan(10);
    const backwards = findBackwardMotion(generalDistanceTime(steep.keys));
    expect(backwards.length).toBeGreaterThan(0);
    await expect
      .poll(() => warning.textContent())
      .toMatch(/runs backwards between frames [\d.]+ and [\d.]+/);
    const text = (await warning.textContent())!;
    const [, a, b] = /between frames ([\d.]+) and ([\d.]+)/.exec(text)!;
    expect(Number(a)).toBeCloseTo(backwards[0]!.start * frames, 1);
    expect(Number(b)).toBeCloseTo(backwards[0]!.end * frames, 1);

    await page.getByRole('button', { name: 'Make monotone' }).click();
    scene = await sceneOf(page);
    const fixed = scene.objects[0]!.speed;
    if (fixed.kind !== 'keys') throw new Error('keys expected');
    expect(fixed.monotone).toBe(true);
    expect(findBackwardMotion(generalDistanceTime(fixed.keys))).toEqual([]);
    await expect.poll(() => warning.textContent()).toBe('');
    await rendered(page);
    // The trail follows the fixed ease, and every dot is at least as far along as the one before.
    const dots = await trailDots(page);
    expectDotsNear(dots, expectedDots(scene));
    const along = Array.from(
      { length: frames + 1 },
      (_, f) => evaluateObject(scene, scene.objects[0]!, f).distanceFraction,
    );
    along.slice(1).forEach((s, f) => expect(s).toBeGreaterThanOrEqual(along[f]! - 1e-15));
    expect(uncaughtErrors(page)).toEqual([]);
  });

  it('shares the link and opens the same ease in a fresh page', async () => {
    await page.evaluate(() => (window as unknown as LabWindow).__motionLab.settled());
    const link = page.url();
    expect(link).toMatch(/#s=/);
    const scene = await sceneOf(page);
    const heading = await page.locator('.ml-speed-panel > p').first().textContent();
    const fresh = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const other = await fresh.newPage();
    await other.goto(link);
    await other.waitForFunction(
      () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
    );
    expect((await sceneOf(other)).objects).toEqual(scene.objects);
    await other.getByRole('tab', { name: 'Speed' }).click();
    await expect
      .poll(() => other.locator('.ml-speed-panel > p').first().textContent())
      .toBe(heading);
    await pauseAt(other, 0);
    await rendered(other);
    expectDotsNear(await trailDots(other), expectedDots(scene));
    expect(uncaughtErrors(other)).toEqual([]);
    await fresh.close();
  });
});
