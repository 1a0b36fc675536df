// The Script panel in the production build: write a script and see the object move, see an
// error marker at the right place with the scene kept, drag the statement's bar on the timeline
// and see its line change, and open the link fresh and get the same script and motion.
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
  await page.getByRole('tab', { name: 'Script' }).click();
  await page.locator('.cm-content').waitFor();
});
afterAll(async () => {
  await browser?.close();
});

function positionAt(target: Page, frame: number): Promise<number[]> {
  return target.evaluate(async (f) => {
    const lab = (window as unknown as LabWindow).__motionLab;
    lab.playback.pause();
    lab.playback.seek(f);
    for (let i = 0; i < 2; i++) await new Promise((resolve) => requestAnimationFrame(resolve));
    return [...lab.objectPositions()[0]!];
  }, frame);
}

/** Types text into the editor: words as inserted text, newlines as Enter (see the report). */
async function typeScript(text: string): Promise<void> {
  const lines = text.split('\n');
  for (let i = 0; i < lines.length; i++) {
    if (lines[i] !== '') await page.keyboard.insertText(lines[i]!);
    if (i < lines.length - 1) await page.keyboard.press('Enter');
  }
}

const editorText = (): Promise<string> =>
  page.evaluate(() =>
    (
      document
        .querySelector('.script__editor')!
        .shadowRoot!.querySelector('.cm-content') as HTMLElement
    ).innerText.replace(/\u00a0/g, ' '),
  );

describe('the motion script in the app', () => {
  it('a written script moves the object: it reaches the path’s end at frame 60 and stays', async () => {
    await page.locator('.cm-content').click();
    await typeScript(
      'actor Ball is object "Object 1"\nBall: follow curve 1 from 0 to 60 ease sine\n',
    );
    await expect
      .poll(async () => (await sceneOf(page)).script?.source ?? '')
      .toContain('from 0 to 60 ease sine');
    const scene = await sceneOf(page);
    expect(scene.objects[0]!.speed.kind).toBe('keys');
    const start = await positionAt(page, 0);
    const middle = await positionAt(page, 30);
    const end = await positionAt(page, 60);
    const later = await positionAt(page, 100);
    expect(Math.hypot(middle[0]! - start[0]!, middle[2]! - start[2]!)).toBeGreaterThan(1);
    expect(later[0]).toBeCloseTo(end[0]!, 6);
    expect(later[2]).toBeCloseTo(end[2]!, 6);
    await expect
      .poll(() => page.locator('.script__messages').textContent())
      .toMatch(/Compiled: 1 statement/);
  });

  it('an error is marked with line:column and the scene keeps the last script that compiled', async () => {
    const good = (await sceneOf(page)).script!.source;
    await typeScript('Ball: turn to (0, 90');
    await expect.poll(() => page.locator('.script__messages').textContent()).toMatch(/^3:\d+: /);
    await expect
      .poll(() => page.locator('.cm-lintRange-error, .cm-lintPoint-error').count())
      .toBeGreaterThan(0);
    expect((await sceneOf(page)).script!.source).toBe(good);
    for (let i = 0; i < 'Ball: turn to (0, 90'.length; i++) await page.keyboard.press('Backspace');
    await expect.poll(() => page.locator('.script__messages').textContent()).toMatch(/Compiled/);
  });

  it('dragging the statement’s bar rewrites the numbers in its line', async () => {
    await pauseAt(page, 0);
    const bar = page.locator('.statement-bars rect[data-statement="0"]');
    const box = (await bar.boundingBox())!;
    const strip = (await page.locator('.statement-bars svg').boundingBox())!;
    const frames = (await sceneOf(page)).timeline.frames;
    const shift = 30;
    const pixels = (shift * strip.width) / frames;
    await page.mouse.move(box.x + box.width / 3, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 3 + pixels / 2, box.y + box.height / 2, { steps: 3 });
    await page.mouse.move(box.x + box.width / 3 + pixels, box.y + box.height / 2, { steps: 3 });
    await page.mouse.up();
    await expect
      .poll(async () => (await sceneOf(page)).script!.source)
      .toMatch(/follow curve 1 from (29|30|31) to (89|90|91) ease sine/);
    const source = (await sceneOf(page)).script!.source;
    const [, a, b] = /from (\d+) to (\d+)/.exec(source)!;
    expect(Number(b) - Number(a)).toBe(60);
    await expect.poll(editorText).toContain(`from ${a} to ${b} ease sine`);
    // The object now waits at the start until the statement's new start.
    const start = await positionAt(page, 0);
    const beforeStart = await positionAt(page, Number(a) - 1);
    expect(beforeStart[0]).toBeCloseTo(start[0]!, 6);
  });

  it('opens the link fresh with the same script and motion', async () => {
    await page.evaluate(() => (window as unknown as LabWindow).__motionLab.settled());
    const hash = await page.evaluate(() => location.hash);
    const before = await sceneOf(page);
    const fresh = await openApp(browser, hash, { width: 1280, height: 900 });
    const after = await sceneOf(fresh);
    expect(after.script).toEqual(before.script);
    expect(after.objects).toEqual(before.objects);
    expect(await positionAt(fresh, 70)).toEqual(await positionAt(page, 70));
    expect(uncaughtErrors(page)).toEqual([]);
    expect(uncaughtErrors(fresh)).toEqual([]);
    await fresh.close();
  });
});
