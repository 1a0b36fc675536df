// Issue 10 §3 in the production build: pick each frame mode in the Frames tab and see the object's
// drawn rotation change; the S-curve example marks the Frenet flip in red at the inflection; a
// link opened fresh reproduces the frame mode and the frame lab.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import {
  canvasPixels,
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
  page = await openApp(browser, '', { width: 1280, height: 860 });
});
afterAll(async () => {
  await browser?.close();
});

async function openExample(target: Page, id: string): Promise<void> {
  await target.getByRole('combobox', { name: 'Open an example scene' }).selectOption(id);
  await target.waitForFunction(
    (i) => (window as unknown as LabWindow).__motionLab.store.scene.title !== '' && i !== '',
    id,
  );
}

/** The drawn body axes (up +Y and forward +Z columns, unit) of the first instance of a mesh. */
function drawnRotation(target: Page, meshName: string): Promise<number[]> {
  return target.evaluate((name) => {
    const lab = (window as unknown as LabWindow).__motionLab;
    lab.readPixels(); // update and draw now
    const mesh = lab.viewport.root.getObjectByName(name) as unknown as {
      instanceMatrix: { array: ArrayLike<number> };
    };
    const m = Array.from(mesh.instanceMatrix.array).slice(0, 16);
    const unit = (a: number[]) => a.map((x) => x / Math.hypot(...a));
    return [...unit(m.slice(4, 7)), ...unit(m.slice(8, 11))];
  }, meshName);
}

describe('frames in the app', () => {
  it('each frame mode picked in the Frames tab changes the drawn rotation', async () => {
    await openExample(page, 'coaster');
    await page.getByRole('tab', { name: 'Frames', exact: true }).click();
    const modeSelect = page.locator('[data-field="frame-mode"]');
    await modeSelect.waitFor();
    const rotations: Record<string, number[]> = {};
    for (const mode of [
      'facing',
      'frenet',
      'rotation-method',
      'rotation-minimizing',
      'up-vector',
      'banked',
      'anticipating',
    ]) {
      await modeSelect.selectOption(mode);
      await pauseAt(page, 50);
      const scene = await sceneOf(page);
      expect(scene.objects[0]!.frame?.mode ?? 'facing').toBe(mode);
      rotations[mode] = await drawnRotation(page, 'box objects');
    }
    const key = (q: number[]) => q.map((x) => x.toFixed(3)).join(',');
    const distinct = new Set(Object.values(rotations).map(key));
    // 'facing' and 'up-vector' (world up) are the same frame by design; the others differ.
    expect(key(rotations.facing!)).toBe(key(rotations['up-vector']!));
    expect(distinct.size).toBeGreaterThanOrEqual(5);
    expect(key(rotations.banked!)).not.toBe(key(rotations['up-vector']!));
    expect(uncaughtErrors(page)).toEqual([]);
  });

  it('the S-curve example marks the Frenet flip in red at the inflection', async () => {
    await openExample(page, 'frenet-flip');
    await pauseAt(page, 0);
    const markers = await page.evaluate(() => {
      const lab = (window as unknown as LabWindow).__motionLab;
      lab.readPixels();
      return { points: lab.frameLab.markerPositions(), count: lab.frameLab.markers.count };
    });
    expect(markers.count).toBe(1);
    const [flip] = markers.points;
    // The S is point-symmetric about the origin: the inflection is there.
    expect(Math.hypot(...flip!)).toBeLessThan(0.15);
    await page.getByRole('tab', { name: 'Frames', exact: true }).click();
    await expect
      .poll(() => page.locator('[data-test="frame-flaws"]').textContent())
      .toContain('1 Frenet flip');
    // A red pixel where the marker is drawn.
    const at = await screenPosition(page, flip as [number, number, number]);
    const pixels = await canvasPixels(page);
    const box = await page.locator('canvas.viewport__canvas').boundingBox();
    const x0 = Math.round(at.x - box!.x);
    const y0 = Math.round(pixels.height - (at.y - box!.y));
    let red = 0;
    for (let dy = -3; dy <= 3; dy++) {
      for (let dx = -3; dx <= 3; dx++) {
        const i = ((y0 + dy) * pixels.width + (x0 + dx)) * 4;
        const [r, g, b] = [pixels.data[i]!, pixels.data[i + 1]!, pixels.data[i + 2]!];
        if (r > 150 && g < 100 && b < 100) red += 1;
      }
    }
    expect(red).toBeGreaterThan(0);
  });

  it('a link opened fresh reproduces the frame mode, the frame lab and the drawn rotation', async () => {
    await openExample(page, 'knot-seam');
    await page.getByRole('tab', { name: 'Frames', exact: true }).click();
    await page.locator('[data-field="frame-mode"]').selectOption('banked');
    await pauseAt(page, 30);
    const scene = await sceneOf(page);
    const rotation = await drawnRotation(page, 'arrow objects');
    const hash = await page.evaluate(() => location.hash);
    const fresh = await openApp(browser, hash, { width: 1280, height: 860 });
    await pauseAt(fresh, 30);
    expect(await sceneOf(fresh)).toEqual(scene);
    const again = await drawnRotation(fresh, 'arrow objects');
    again.forEach((x, i) => expect(x).toBeCloseTo(rotation[i]!, 5));
    const seam = await fresh.evaluate(() => {
      const lab = (window as unknown as LabWindow).__motionLab;
      lab.readPixels();
      return lab.frameLab.ribbonVertices('rotation-minimizing').length;
    });
    expect(seam).toBe((96 + 1) * 2);
    await fresh.close();
  });
});
