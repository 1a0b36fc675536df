// Issue 13, item 8: the production build carries a Content-Security-Policy (vite.config.ts) and
// runs under it: no violation from the page's own code, the first frame drawn, and the policy
// really in force (an injected inline script does not run and is reported).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import { CONTENT_SECURITY_POLICY } from '../../vite.config';
import { baseUrl, canvasPixels, launch, nonBackgroundPixels, type LabWindow } from './browser';

interface Violation {
  readonly directive: string;
  readonly blocked: string;
}

let browser: Browser;
let page: Page;
const consoleErrors: string[] = [];

/** Collects every securitypolicyviolation event from the first byte of the page on. */
const recordViolations = (): void => {
  const list: Violation[] = [];
  (window as unknown as { __violations: Violation[] }).__violations = list;
  document.addEventListener('securitypolicyviolation', (event) => {
    list.push({ directive: event.effectiveDirective, blocked: event.blockedURI });
  });
};

const violations = (): Promise<Violation[]> =>
  page.evaluate(() => (window as unknown as { __violations: Violation[] }).__violations);

beforeAll(async () => {
  browser = await launch();
  page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
  page.on('console', (message) => {
    if (message.type() === 'error') consoleErrors.push(message.text());
  });
  await page.addInitScript(recordViolations);
  await page.goto(baseUrl());
  await page.waitForFunction(
    () => ((window as unknown as Partial<LabWindow>).__motionLab?.frames ?? 0) > 0,
  );
});
afterAll(async () => {
  await browser?.close();
});

describe('Content-Security-Policy of the production build', () => {
  it('the served page carries the policy, script-src self first of all', async () => {
    const html = await (await fetch(baseUrl())).text();
    expect(html).toContain('http-equiv="Content-Security-Policy"');
    expect(CONTENT_SECURITY_POLICY).toContain("script-src 'self'");
    expect(CONTENT_SECURITY_POLICY).toMatch(/script-src 'self'(;|$)/);
    // Styles are files of the build too (run-time styling goes through the CSSOM, see
    // vite.config.ts): nothing unsafe anywhere.
    expect(CONTENT_SECURITY_POLICY).toMatch(/style-src 'self'(;|$)/);
    expect(CONTENT_SECURITY_POLICY).not.toMatch(/unsafe/);
    const content = await page.evaluate(
      () =>
        document
          .querySelector('meta[http-equiv="Content-Security-Policy"]')
          ?.getAttribute('content') ?? null,
    );
    expect(content).toBe(CONTENT_SECURITY_POLICY);
  });

  it('the app runs under it: first frame drawn, later frames drawn, no violation, no CSP error', async () => {
    const before = await page.evaluate(() => (window as unknown as LabWindow).__motionLab.frames);
    await page.evaluate(() => {
      const lab = (window as unknown as LabWindow).__motionLab;
      lab.playback.play();
      lab.playback.seek(30);
    });
    await page.waitForTimeout(500);
    const after = await page.evaluate(() => (window as unknown as LabWindow).__motionLab.frames);
    expect(after).toBeGreaterThan(before);
    const pixels = await canvasPixels(page);
    expect(
      nonBackgroundPixels(pixels, [pixels.data[0]!, pixels.data[1]!, pixels.data[2]!]),
    ).toBeGreaterThan(0.001);
    // Open every side panel once, so their code runs under the policy too.
    for (const tab of await page.locator('[role="tab"]').all()) await tab.click();
    await page.waitForTimeout(300);
    expect(await violations()).toEqual([]);
    expect(consoleErrors.filter((text) => /Content Security Policy/i.test(text))).toEqual([]);
  });

  it('styles: a <style> element is refused, a constructed sheet adopted by a shadow root applies', async () => {
    const result = await page.evaluate(async () => {
      const styled = document.createElement('p');
      styled.className = 'csp-probe';
      document.body.append(styled);
      const style = document.createElement('style');
      style.textContent = '.csp-probe { margin-left: 13px; }';
      document.head.append(style);
      // What CodeMirror's style-mod does in a shadow root (vite.config.ts).
      const host = document.createElement('div');
      document.body.append(host);
      const shadow = host.attachShadow({ mode: 'open' });
      const inner = document.createElement('p');
      inner.className = 'csp-probe';
      shadow.append(inner);
      const sheet = new CSSStyleSheet();
      sheet.replaceSync('.csp-probe { margin-left: 17px; }');
      shadow.adoptedStyleSheets = [sheet];
      await new Promise((resolve) => setTimeout(resolve, 100));
      const margins = [getComputedStyle(styled).marginLeft, getComputedStyle(inner).marginLeft];
      style.remove();
      styled.remove();
      host.remove();
      return margins;
    });
    expect(result).toEqual(['0px', '17px']);
    const seen = await violations();
    expect(seen.some((v) => v.directive === 'style-src-elem' && v.blocked === 'inline')).toBe(true);
  });

  it('is in force: an inline script injected into the page does not run and is reported', async () => {
    const ran = await page.evaluate(async () => {
      const script = document.createElement('script');
      script.textContent = 'window.__inlineRan = true;';
      document.body.append(script);
      await new Promise((resolve) => setTimeout(resolve, 100));
      return (window as unknown as { __inlineRan?: boolean }).__inlineRan === true;
    });
    expect(ran).toBe(false);
    const seen = await violations();
    expect(seen.some((v) => v.directive === 'script-src-elem' && v.blocked === 'inline')).toBe(
      true,
    );
  });
});
