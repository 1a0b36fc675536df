// Issue 13, items 4 and 5, as a user would in the production build: every number field shows
// the value actually in use after a commit, says why when that is not what was typed, and an
// edit the store's schema gate refuses is shown at the field that caused it, while the link
// still holds the scene on screen.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { launch, openApp, pauseAt, sceneOf, uncaughtErrors, type LabWindow } from './browser';

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1280, height: 900 });
  page.setDefaultTimeout(15_000);
  await pauseAt(page, 0);
});
afterAll(async () => {
  await browser?.close();
});

/** The message shown at the field whose input has `data-field`. */
const messageAt = (field: string) =>
  page.locator(`.number-field:has(input[data-field="${field}"]) .number-field__message`);

/** Types `text` into the field and commits it with Enter. */
async function commit(field: string, text: string): Promise<void> {
  const input = page.locator(`input[data-field="${field}"]`);
  await input.fill(text);
  await input.press('Enter');
}

describe('number fields show the value in use', () => {
  it('Gauss points 100000: the field shows 24 and says why; NaN restores 24 with a message', async () => {
    await page.getByRole('tab', { name: 'Arc length' }).click();
    await commit('gauss-points', '100000');
    const input = page.locator('input[data-field="gauss-points"]');
    expect(await input.inputValue()).toBe('24');
    expect(await messageAt('gauss-points').textContent()).toBe(
      'Gauss points: at most 24; using 24',
    );
    await expect
      .poll(() => page.locator('tr[data-method="gauss-legendre"] th').textContent(), {
        timeout: 15_000,
      })
      .toContain('24 points');
    await commit('gauss-points', 'NaN');
    expect(await input.inputValue()).toBe('24');
    expect(await messageAt('gauss-points').textContent()).toBe(
      'Gauss points: “NaN” is not a number; kept 24',
    );
    expect(await input.getAttribute('aria-invalid')).toBe('true');
    await commit('intervals', '100000');
    expect(await page.locator('input[data-field="intervals"]').inputValue()).toBe('4096');
    expect(await messageAt('intervals').textContent()).toBe(
      'forward-difference steps: at most 4096; using 4096',
    );
  });

  it('t₁ 110 is clamped to t₂ with a message; empty restores it', async () => {
    await page.getByRole('tab', { name: 'Speed' }).click();
    await page.locator('button[data-preset="sine-cruise"]').click();
    const scene = await sceneOf(page);
    const frames = scene.timeline.frames;
    const t2 = scene.objects[0]!.speed.kind === 'sine-cruise' ? scene.objects[0]!.speed.t2 : 0;
    const limit = t2 * frames;
    await commit('t1', '110');
    const input = page.locator('input[data-field="t1"]');
    expect(Number(await input.inputValue())).toBe(limit);
    expect(await messageAt('t1').textContent()).toBe(`t₁: at most ${limit} (t₂); using ${limit}`);
    const after = await sceneOf(page);
    expect(after.objects[0]!.speed).toMatchObject({ kind: 'sine-cruise', t1: t2 });
    await commit('t1', '');
    expect(Number(await input.inputValue())).toBe(limit);
    expect(await messageAt('t1').textContent()).toBe(`t₁: a number is needed; kept ${limit}`);
  });

  it('speed key v = 1e300 is refused at the field, and the link still equals the scene on screen', async () => {
    await page.locator('button[data-preset="sine"]').click();
    await page.locator('button[data-preset="as-keys"]').click();
    // Select the first key: click its handle in the editor.
    const keyed = await sceneOf(page);
    const spec = keyed.objects[0]!.speed;
    if (spec.kind !== 'keys') throw new Error('expected keys');
    const key = spec.keys[0]!;
    const canvas = page
      .locator('figure', { has: page.locator('figcaption', { hasText: 'Distance–time curve' }) })
      .locator('canvas');
    // The editor shows the keys (the key row asks for a selection) before the click.
    await expect
      .poll(() => page.getByText(/keys; select one to edit it/).count(), { timeout: 10_000 })
      .toBe(1);
    const box = (await canvas.boundingBox())!;
    const geometry = await canvas.evaluate((node) => ({
      area: node.dataset.plotArea!.split(' ').map(Number),
      xRange: node.dataset.xRange!.split(' ').map(Number),
      yRange: node.dataset.yRange!.split(' ').map(Number),
    }));
    const [left, top, width, height] = geometry.area as [number, number, number, number];
    const [x0, x1] = geometry.xRange as [number, number];
    const [y0, y1] = geometry.yRange as [number, number];
    const frames = keyed.timeline.frames;
    await page.mouse.click(
      box.x + left + ((key.t * frames - x0) / (x1 - x0)) * width,
      box.y + top + (1 - (key.s - y0) / (y1 - y0)) * height,
    );
    const input = page.locator('input[data-field="key-v"]');
    await expect.poll(() => input.isDisabled(), { timeout: 10_000 }).toBe(false);
    const before = await sceneOf(page);
    const shown = await input.inputValue();
    await commit('key-v', '1e300');
    const message = messageAt('key-v');
    await expect.poll(() => message.textContent()).toMatch(/^Key v: refused, .*v must be/);
    expect(await message.textContent()).toContain(`kept ${shown}`);
    expect(await input.inputValue()).toBe(shown);
    expect(await input.getAttribute('aria-invalid')).toBe('true');
    expect(await sceneOf(page)).toEqual(before);
    // No banner saying the scene cannot be shared: the store never held the refused scene.
    expect(await page.locator('.notice--error').count()).toBe(0);
    await page.evaluate(() => (window as unknown as LabWindow).__motionLab.settled());
    const link = page.url();
    const other = await openApp(browser, link.slice(link.indexOf('#')));
    expect(await sceneOf(other)).toEqual(await sceneOf(page));
    await other.close();
    expect(uncaughtErrors(page)).toEqual([]);
  });
});
