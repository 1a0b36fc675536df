// Issue 5, "Browser tests", as a new user would in the production build: key two orientations
// 170° apart in the Orientation tab, play, and see the slerp ghost turn at constant speed while
// the lerp ghost does not; flip to the long path and see it turn the other way; share the link
// and get the same keys back in a fresh page.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { launch, openApp, pauseAt, sceneOf, uncaughtErrors, type LabWindow } from './browser';

const FRAMES = 120;
const ANGLE = 170;

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1280, height: 860 });
});
afterAll(async () => {
  await browser?.close();
});

interface GhostSample {
  readonly frame: number;
  /** Signed angle about +Y of each ghost, degrees. */
  readonly lerp: number;
  readonly nlerp: number;
  readonly slerp: number;
  /** The lerp ghost's scale over the slerp ghost's: |q|² of lerp. */
  readonly lerpScale: number;
}

/** The ghosts as drawn now, with the frame the orientation layer drew them at. */
function readGhosts(target: Page): Promise<GhostSample | null> {
  return target.evaluate(() => {
    const root = (window as unknown as LabWindow).__motionLab.viewport.root;
    const layer = root.getObjectByName('orientation-layer');
    const ghost = (method: string) => root.getObjectByName(`orientation-ghost-${method}`);
    const slerp = ghost('slerp');
    if (!layer || !slerp || !slerp.visible || !slerp.parent?.visible) return null;
    const about = (method: string): number => {
      const q = ghost(method)!.quaternion;
      return (2 * Math.atan2(q.y, q.w) * 180) / Math.PI;
    };
    return {
      frame: layer.userData.frame as number,
      lerp: about('lerp'),
      nlerp: about('nlerp'),
      slerp: about('slerp'),
      lerpScale: ghost('lerp')!.scale.x / slerp.scale.x,
    };
  });
}

/**
 * Pauses at `frame` and waits until the orientation layer has drawn it: on a loaded machine with
 * a software rasterizer, animation frames can be seconds apart.
 */
async function showFrame(target: Page, frame: number): Promise<void> {
  await pauseAt(target, frame);
  await target.waitForFunction(
    (f) =>
      (window as unknown as LabWindow).__motionLab.viewport.root.getObjectByName(
        'orientation-layer',
      )?.userData.frame === f,
    frame,
    { timeout: 30_000 },
  );
}

/** Sets the selected key by axis–angle through the panel's fields. */
async function setAxisAngle(axis: readonly number[], angle: number): Promise<void> {
  for (const [i, name] of ['x', 'y', 'z'].entries())
    await page.getByLabel(`Axis ${name}`, { exact: true }).fill(String(axis[i]));
  await page.getByLabel('Angle (degrees)', { exact: true }).fill(String(angle));
  await page.getByRole('button', { name: 'Set axis–angle' }).click();
}

const chordAngle = (u: number): number => {
  const half = (ANGLE * Math.PI) / 360;
  return (2 * Math.atan2(u * Math.sin(half), 1 - u + u * Math.cos(half)) * 180) / Math.PI;
};

describe('orientation keys in the app', () => {
  it('keys two orientations 170° apart with the panel', async () => {
    await page.getByRole('tab', { name: 'Orientation' }).click();
    await pauseAt(page, 0);
    await page.getByRole('button', { name: 'Add key at current frame' }).click();
    await setAxisAngle([0, 1, 0], 0);
    await pauseAt(page, FRAMES);
    await page.getByRole('button', { name: 'Add key at current frame' }).click();
    await setAxisAngle([0, 1, 0], ANGLE);
    await page.getByLabel('Show lerp, nlerp and slerp ghosts').check();

    const orientation = (await sceneOf(page)).objects[0]!.orientation;
    expect(orientation.mode).toBe('keys');
    expect(orientation.ghosts).toBe(true);
    expect(orientation.keys.map((k) => k.frame)).toEqual([0, FRAMES]);
    expect(orientation.keys[0]!.q).toEqual([1, 0, 0, 0]);
    const half = (ANGLE * Math.PI) / 360;
    [Math.cos(half), 0, Math.sin(half), 0].forEach((c, i) =>
      expect(orientation.keys[1]!.q[i]).toBeCloseTo(c, 14),
    );
    await expect
      .poll(() => page.locator('.orientation-keys li').count(), { timeout: 30_000 })
      .toBe(2);
  });

  it('plays: the slerp ghost turns at constant speed, the lerp ghost does not', async () => {
    await showFrame(page, 0);
    await page.getByRole('button', { name: 'Play (Space)' }).click();
    // The timeline loops: sample the ghosts as drawn until enough distinct frames were seen.
    const samples: GhostSample[] = [];
    const deadline = Date.now() + 30_000;
    while (new Set(samples.map((s) => s.frame)).size < 6 && Date.now() < deadline) {
      await page.waitForTimeout(120);
      const sample = await readGhosts(page);
      if (sample && sample.frame > 0 && sample.frame < FRAMES) samples.push(sample);
    }
    await page.evaluate(() => (window as unknown as LabWindow).__motionLab.playback.pause());
    expect(new Set(samples.map((s) => s.frame)).size).toBeGreaterThanOrEqual(4);
    // slerp: 170° · f / 120 at every frame drawn, i.e. equal angle increments per frame.
    for (const s of samples) expect(s.slerp).toBeCloseTo((ANGLE * s.frame) / FRAMES, 6);
    const rates = samples
      .slice(1)
      .map((s, i) => (s.slerp - samples[i]!.slerp) / (s.frame - samples[i]!.frame));
    for (const rate of rates.filter(Number.isFinite)) expect(rate).toBeCloseTo(ANGLE / FRAMES, 6);
    // lerp: the chord's angle, off the constant-speed line by up to 6.7° (at a quarter).
    for (const s of samples) expect(s.lerp).toBeCloseTo(chordAngle(s.frame / FRAMES), 6);
    const worst = Math.max(...samples.map((s) => Math.abs(s.lerp - (ANGLE * s.frame) / FRAMES)));
    expect(worst).toBeGreaterThan(1);
    // And it shrinks off the unit sphere: |q|² < 1 between the keys.
    for (const s of samples) expect(s.lerpScale).toBeLessThan(1);
  });

  it('the long path turns the other way round', async () => {
    await showFrame(page, 30);
    const short = await readGhosts(page);
    expect(short!.slerp).toBeCloseTo(ANGLE / 4, 6);
    await page.getByLabel('Take the long way round (q₂ → −q₂)').check();
    await expect
      .poll(async () => (await readGhosts(page))!.slerp, { timeout: 30_000 })
      .toBeLessThan(0);
    const long = await readGhosts(page);
    // 190° the other way: −47.5° at a quarter of the way.
    expect(long!.slerp).toBeCloseTo(-(360 - ANGLE) / 4, 6);
    await showFrame(page, 60);
    const later = await readGhosts(page);
    expect(later!.slerp).toBeLessThan(long!.slerp);
    expect((await sceneOf(page)).objects[0]!.orientation.longPath).toBe(true);
  });

  it('shares the link: a fresh page opens with the same keys', async () => {
    await pauseAt(page, 45);
    const before = (await sceneOf(page)).objects[0]!.orientation;
    const link = await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.sharing.link(),
    );
    const fresh = await openApp(browser, new URL(link).hash);
    try {
      const after = (await sceneOf(fresh)).objects[0]!.orientation;
      expect(after).toEqual(before);
      await fresh.getByRole('tab', { name: 'Orientation' }).click();
      await expect
        .poll(() => fresh.locator('.orientation-keys li').count(), { timeout: 30_000 })
        .toBe(2);
      await showFrame(fresh, 30);
      expect((await readGhosts(fresh))!.slerp).toBeCloseTo(-(360 - ANGLE) / 4, 6);
      expect(uncaughtErrors(fresh)).toEqual([]);
    } finally {
      await fresh.close();
    }
    expect(uncaughtErrors(page)).toEqual([]);
  });
});

/** The gizmo as the page has it now: shown, its proxy's rotation [w, x, y, z], the orbit switch. */
function gizmoState(target: Page) {
  return target.evaluate(() => {
    const lab = (window as unknown as LabWindow).__motionLab;
    const gizmo = lab.orientationGizmo();
    const q = gizmo?.proxy.quaternion;
    return {
      built: lab.viewport.root.getObjectByName('orientation-gizmo') !== undefined,
      visible: gizmo?.visible ?? false,
      proxy: q ? [q.w, q.x, q.y, q.z] : null,
      orbitEnabled: lab.viewport.controls.enabled,
    };
  });
}

/**
 * A point of the page on the gizmo's ring about `axis`, found with the gizmo's own picking
 * (TransformControls.pointerHover) on a circle of screen points around its centre: the lowest
 * one on screen, the front of the ring, where a sideways drag turns it.
 */
function ringPoint(target: Page, axis: 'X' | 'Y' | 'Z'): Promise<{ x: number; y: number }> {
  return target.evaluate((wanted) => {
    const lab = (window as unknown as LabWindow).__motionLab;
    const controls = lab.orientationGizmo()!.controls!;
    lab.viewport.render();
    const rect = lab.viewport.canvas.getBoundingClientRect();
    const p = lab.orientationGizmo()!.proxy.position;
    const centre = lab.screenPosition([p.x, p.y, p.z]);
    let best: { x: number; y: number } | null = null;
    for (let radius = 6; radius < 300; radius += 2) {
      for (let degrees = 0; degrees < 360; degrees += 4) {
        const x = centre.x + radius * Math.cos((degrees * Math.PI) / 180);
        const y = centre.y + radius * Math.sin((degrees * Math.PI) / 180);
        const pointer = {
          x: ((x - rect.left) / rect.width) * 2 - 1,
          y: -((y - rect.top) / rect.height) * 2 + 1,
          button: 0,
        } as unknown as PointerEvent;
        controls.pointerHover(pointer);
        if (controls.axis === wanted && (best === null || y > best.y)) best = { x, y };
      }
    }
    controls.axis = null;
    if (best === null) throw new Error(`no ${wanted} ring on screen`);
    return best;
  }, axis);
}

/** Opens the Orientation tab at frame 0 and keys the identity there: the key is then selected. */
async function keyIdentityAtStart(target: Page): Promise<void> {
  await target.getByRole('tab', { name: 'Orientation' }).click();
  await pauseAt(target, 0);
  await target.getByRole('button', { name: 'Add key at current frame' }).click();
  for (const [i, name] of ['x', 'y', 'z'].entries())
    await target.getByLabel(`Axis ${name}`, { exact: true }).fill(String([0, 1, 0][i]));
  await target.getByLabel('Angle (degrees)', { exact: true }).fill('0');
  await target.getByRole('button', { name: 'Set axis–angle' }).click();
  await expect
    .poll(async () => (await sceneOf(target)).objects[0]!.orientation.keys[0]?.q)
    .toEqual([1, 0, 0, 0]);
  await expect.poll(async () => (await gizmoState(target)).visible, { timeout: 30_000 }).toBe(true);
}

/** Checks the key after a drag about Y: a turn of more than 5° about y, unit, and the proxy's. */
async function expectTurnedAboutY(target: Page): Promise<void> {
  const q = (await sceneOf(target)).objects[0]!.orientation.keys[0]!.q;
  expect(Math.hypot(...q)).toBeCloseTo(1, 14);
  expect(q[1]).toBeCloseTo(0, 12);
  expect(q[3]).toBeCloseTo(0, 12);
  expect(Math.abs(2 * Math.atan2(q[2], q[0]))).toBeGreaterThan((5 * Math.PI) / 180);
  const proxy = (await gizmoState(target)).proxy!;
  expect(Math.abs(proxy.reduce((sum, c, i) => sum + c * q[i]!, 0))).toBeCloseTo(1, 12);
}

describe('the rotate gizmo of an orientation key', () => {
  it('is built only once a key is selected, and a mouse drag on a ring turns the key (one undo step)', async () => {
    const fresh = await openApp(browser, '', { width: 1280, height: 860 });
    try {
      // The first frame did not wait for it: nothing of the gizmo exists before a key is selected.
      expect((await gizmoState(fresh)).built).toBe(false);
      await keyIdentityAtStart(fresh);
      expect((await gizmoState(fresh)).built).toBe(true);
      const camera = await fresh.evaluate(() =>
        (window as unknown as LabWindow).__motionLab.viewport.cameraView(),
      );

      const start = await ringPoint(fresh, 'Y');
      await fresh.mouse.move(start.x, start.y);
      await fresh.mouse.down();
      await fresh.mouse.move(start.x + 40, start.y, { steps: 4 });
      // The orbit camera holds still while the ring is dragged.
      expect((await gizmoState(fresh)).orbitEnabled).toBe(false);
      await fresh.mouse.move(start.x + 90, start.y, { steps: 4 });
      await fresh.mouse.up();
      expect((await gizmoState(fresh)).orbitEnabled).toBe(true);
      await expectTurnedAboutY(fresh);
      expect(
        await fresh.evaluate(() =>
          (window as unknown as LabWindow).__motionLab.viewport.cameraView(),
        ),
      ).toEqual(camera);
      // The panel's numbers follow: the axis is y, the angle the key's.
      await expect
        .poll(() => fresh.getByLabel('Axis y', { exact: true }).inputValue())
        .toMatch(/^-?1$/);

      // One undo takes the whole drag back.
      await fresh.keyboard.press('Control+z');
      await expect
        .poll(async () => (await sceneOf(fresh)).objects[0]!.orientation.keys[0]!.q)
        .toEqual([1, 0, 0, 0]);
      const proxy = (await gizmoState(fresh)).proxy!;
      expect(Math.abs(proxy[0]!)).toBeCloseTo(1, 14);

      // R hides and shows it; Escape leaves it.
      await fresh.keyboard.press('r');
      expect((await gizmoState(fresh)).visible).toBe(false);
      await fresh.keyboard.press('r');
      expect((await gizmoState(fresh)).visible).toBe(true);
      await fresh.keyboard.press('Escape');
      expect((await gizmoState(fresh)).visible).toBe(false);
      await fresh.keyboard.press('r');
      // Another tab closes the Orientation panel: no key is selected, the gizmo goes.
      await fresh.getByRole('tab', { name: 'Speed' }).click();
      expect((await gizmoState(fresh)).visible).toBe(false);
      expect(uncaughtErrors(fresh)).toEqual([]);
    } finally {
      await fresh.close();
    }
  });

  it('a finger drags a ring too (touch pointer events)', async () => {
    const context = await browser.newContext({
      viewport: { width: 1280, height: 860 },
      hasTouch: true,
    });
    const touch = await context.newPage();
    try {
      await touch.goto(page.url().split('#')[0]!);
      await touch.waitForFunction(
        () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
      );
      await keyIdentityAtStart(touch);
      const start = await ringPoint(touch, 'Y');
      const cdp = await context.newCDPSession(touch);
      const at = (dx: number) => [{ x: start.x + dx, y: start.y }];
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
      for (let dx = 10; dx <= 90; dx += 10)
        await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(dx) });
      expect((await gizmoState(touch)).orbitEnabled).toBe(false);
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
      await expect.poll(async () => (await gizmoState(touch)).orbitEnabled).toBe(true);
      await expectTurnedAboutY(touch);
    } finally {
      await context.close();
    }
  });
});
