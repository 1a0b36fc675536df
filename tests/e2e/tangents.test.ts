// Editing a Hermite curve's tangents in a real Chromium on the production build, as a teacher
// would: switch the curve to Hermite, see a handle at P + T/3 for each point's tangent, drag one
// (only that tangent changes, by where the pointer went; one undo restores it), type one in the
// inspector (NaN refused), derive them again, and send the dragged tangent in a link.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { catmullRomTangents } from '../../src/core/curves/catmull-rom';
import type { Vec3 } from '../../src/core/vector';
import type { CurveSpec } from '../../src/sim/scene';
import {
  canvasPixels,
  differingPixels,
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

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1100, height: 720 });
  // Hold the animation still at frame 0, and let the paused frame reach the scene before any
  // test takes its "before" picture (it is written a moment after the pause).
  await pauseAt(page, 0);
});
afterAll(async () => {
  await browser?.close();
});

const curveOf = async (on: Page = page): Promise<CurveSpec> => (await sceneOf(on)).curves[0]!;
const tip = (p: Vec3, t: Vec3): Vec3 => [p[0] + t[0] / 3, p[1] + t[1] / 3, p[2] + t[2] / 3];
const derivedTangents = (curve: CurveSpec): readonly Vec3[] =>
  catmullRomTangents(curve.points, curve.closed, curve.catmullRom.tension);

async function drag(
  from: { x: number; y: number },
  by: { x: number; y: number },
  shift = false,
): Promise<void> {
  if (shift) await page.keyboard.down('Shift');
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + by.x, from.y + by.y, { steps: 8 });
  await page.mouse.up();
  if (shift) await page.keyboard.up('Shift');
}

describe('Hermite tangents', () => {
  it('switches the curve to Hermite with derived tangents (an empty list)', async () => {
    await page.locator('#toolbar-curve-type').selectOption('hermite');
    const curve = await curveOf();
    expect(curve.type).toBe('hermite');
    expect(curve.tangents).toEqual([]);
  });

  it('drags a tangent handle: only that tangent changes, to 3(tip − P), and one undo restores it', async () => {
    const before = await sceneOf(page);
    const curve = before.curves[0]!;
    const derived = derivedTangents(curve);
    const pixelsBefore = await canvasPixels(page);
    const beadsBefore = await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.beads('equalS'),
    );
    const start = await screenPosition(page, tip(curve.points[2]!, derived[2]!));
    await drag(start, { x: 60, y: 40 });

    const after = await curveOf();
    expect(after.points).toEqual(curve.points);
    expect(after.tangents).toHaveLength(curve.points.length);
    // The derived tangents were written first: the others are exactly as they were drawn.
    for (const i of [0, 1, 3, 4]) expect(after.tangents[i]).toEqual(derived[i]);
    const tangent = after.tangents[2]!;
    // On the XZ work plane through the handle, and under the pointer where it let go.
    expect(tangent[1]).toBeCloseTo(0, 9);
    const end = await screenPosition(page, tip(curve.points[2]!, tangent));
    expect(Math.abs(end.x - (start.x + 60))).toBeLessThan(1.5);
    expect(Math.abs(end.y - (start.y + 40))).toBeLessThan(1.5);
    expect(Math.hypot(tangent[0] - derived[2]![0], tangent[2] - derived[2]![2])).toBeGreaterThan(
      0.3,
    );
    // The point was selected with its tangent: the inspector shows the dragged tangent.
    const tx = page.getByLabel("x component of the selected point's tangent");
    expect(Number(await tx.inputValue())).toBeCloseTo(tangent[0], 9);
    // The curve, its beads and the pixels follow.
    const beadsAfter = await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.beads('equalS'),
    );
    expect(beadsAfter).not.toEqual(beadsBefore);
    expect(differingPixels(pixelsBefore, await canvasPixels(page))).toBeGreaterThan(0.0005);

    // The whole drag, materializing included, is one step back; redo brings it again.
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('Control+z');
    expect(await sceneOf(page)).toEqual(before);
    await page.keyboard.press('Control+Shift+z');
    expect((await curveOf()).tangents[2]).toEqual(tangent);
  });

  it('drags a tangent towards the camera with Shift (it leaves the work plane)', async () => {
    const curve = await curveOf();
    const tangents = curve.tangents.length > 0 ? curve.tangents : derivedTangents(curve);
    const start = await screenPosition(page, tip(curve.points[3]!, tangents[3]!));
    await drag(start, { x: 0, y: -50 }, true);
    const after = await curveOf();
    expect(after.points).toEqual(curve.points);
    expect(after.tangents[3]![1]).toBeGreaterThan(0.1);
    const end = await screenPosition(page, tip(after.points[3]!, after.tangents[3]!));
    expect(Math.abs(end.x - start.x)).toBeLessThan(1.5);
    expect(Math.abs(end.y - (start.y - 50))).toBeLessThan(1.5);
    for (const i of [0, 1, 2, 4]) expect(after.tangents[i]).toEqual(tangents[i]);
  });

  it('refuses NaN in the tangent fields with a message and keeps the old tangent', async () => {
    const curve = await curveOf();
    const at = await screenPosition(page, curve.points[1]!);
    await page.mouse.click(at.x, at.y);
    const before = await sceneOf(page);
    const tx = page.getByLabel("x component of the selected point's tangent");
    const message = page.locator('[data-test="inspector-message"]');
    for (const bad of ['NaN', 'abc', '1e999']) {
      await tx.fill(bad);
      await tx.press('Enter');
      await expect.poll(() => message.textContent()).toMatch(/^tangent x: .* is not a number/);
      expect(await message.isVisible()).toBe(true);
      expect(await tx.getAttribute('aria-invalid')).toBe('true');
      expect(await sceneOf(page)).toEqual(before);
    }
    await tx.fill('0.75');
    await tx.press('Enter');
    const after = await curveOf();
    expect(after.tangents[1]).toEqual([0.75, curve.tangents[1]![1], curve.tangents[1]![2]]);
    expect(await message.textContent()).toBe('');
  });

  it('picks the point, not the tangent, when both handles are under the pointer', async () => {
    // A short tangent puts its handle 1/30 of a unit from the point: a few pixels away.
    const tz = page.getByLabel("z component of the selected point's tangent");
    const tx = page.getByLabel("x component of the selected point's tangent");
    await tx.fill('0.1');
    await tx.press('Enter');
    await tz.fill('0');
    await tz.press('Enter');
    const curve = await curveOf();
    expect(curve.tangents[1]).toEqual([0.1, 0, 0]);
    const point = await screenPosition(page, curve.points[1]!);
    const handle = await screenPosition(page, tip(curve.points[1]!, curve.tangents[1]!));
    expect(Math.hypot(handle.x - point.x, handle.y - point.y)).toBeLessThan(10);
    await drag({ x: (point.x + handle.x) / 2, y: (point.y + handle.y) / 2 }, { x: -40, y: 30 });
    const after = await curveOf();
    expect(after.tangents).toEqual(curve.tangents);
    expect(after.points[1]).not.toEqual(curve.points[1]);
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('Control+z');
    expect((await curveOf()).points).toEqual(curve.points);
  });

  it('sends a dragged tangent in the link: a fresh page opens the same tangents', async () => {
    const curve = await curveOf();
    const link = await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.sharing.link(),
    );
    const fresh = await openApp(browser, link.slice(link.indexOf('#')));
    const opened = await curveOf(fresh);
    expect(opened.type).toBe('hermite');
    expect(opened.tangents).toEqual(curve.tangents);
    expect(uncaughtErrors(fresh)).toEqual([]);
    await fresh.close();
  });

  it('derives the tangents again with the button: an empty list, undoable', async () => {
    const before = await curveOf();
    expect(before.tangents).toHaveLength(before.points.length);
    const derive = page.getByRole('button', { name: /Reset every tangent of this curve/ });
    await derive.click();
    expect((await curveOf()).tangents).toEqual([]);
    expect(await derive.isDisabled()).toBe(true);
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('Control+z');
    expect((await curveOf()).tangents).toEqual(before.tangents);
  });

  it('drags a tangent handle with a finger on a touch screen', async () => {
    const link = await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.sharing.link(),
    );
    const context = await browser.newContext({
      viewport: { width: 900, height: 700 },
      hasTouch: true,
    });
    const touch = await context.newPage();
    await touch.goto(link);
    await touch.waitForFunction(
      () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
    );
    await pauseAt(touch, 0);
    const curve = await curveOf(touch);
    const tangents = curve.tangents.length > 0 ? curve.tangents : derivedTangents(curve);
    const start = await screenPosition(touch, tip(curve.points[3]!, tangents[3]!));
    // Touch events through the DevTools protocol: Chromium turns them into pointer events of
    // pointerType 'touch', as from a real screen.
    const cdp = await context.newCDPSession(touch);
    const at = (dx: number, dy: number) => [{ x: start.x + dx, y: start.y + dy }];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0, 0) });
    for (let step = 1; step <= 6; step += 1) {
      await cdp.send('Input.dispatchTouchEvent', {
        type: 'touchMove',
        touchPoints: at(-8 * step, 6 * step),
      });
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    const after = await curveOf(touch);
    expect(after.points).toEqual(curve.points);
    const end = await screenPosition(touch, tip(after.points[3]!, after.tangents[3]!));
    expect(Math.abs(end.x - (start.x - 48))).toBeLessThan(1.5);
    expect(Math.abs(end.y - (start.y + 36))).toBeLessThan(1.5);
    for (const i of [0, 1, 2, 4]) expect(after.tangents[i]).toEqual(tangents[i]);
    expect(uncaughtErrors(touch)).toEqual([]);
    await context.close();
  });

  it('threw no uncaught exception', () => {
    expect(uncaughtErrors(page)).toEqual([]);
  });
});
