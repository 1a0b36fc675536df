// Issue 2, "5. First page": the app opens on a three.js scene with one curve, beads at equal Δu
// and at equal Δs, and an object moving at constant arc-length speed. Checked in a real Chromium
// on the production build: the canvas draws, frames advance, and the equal-Δs beads the app draws
// are equally spaced along the curve to the arc-length parametrization's stated bound.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright';
import type { Curve } from '../../src/core/curves/curve';
import { gaussLegendreRule, speedIntegral } from '../../src/core/arc-length/gauss-legendre';
import { curveOf } from '../../src/sim/build-curve';
import type { Vec3 } from '../../src/core/vector';
import {
  canvasPixels,
  launch,
  nonBackgroundPixels,
  openApp,
  sceneOf,
  uncaughtErrors,
  type LabWindow,
} from './browser';

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launch();
  page = await openApp(browser, '', { width: 1000, height: 700 });
});
afterAll(async () => {
  await browser?.close();
});

const RULE = gaussLegendreRule(24);

/** Arc length from 0 to u by composite 24-point Gauss–Legendre, split at the curve's breakpoints. */
function lengthTo(curve: Curve, u: number): number {
  let total = 0;
  const cuts = [...curve.breakpoints.filter((b) => b > 0 && b < u), u];
  let a = 0;
  for (const b of cuts) {
    const pieces = 16;
    for (let i = 0; i < pieces; i += 1) {
      total += speedIntegral(
        curve,
        a + ((b - a) * i) / pieces,
        a + ((b - a) * (i + 1)) / pieces,
        RULE,
      );
    }
    a = b;
  }
  return total;
}

/** The parameter of the curve point nearest `p`: dense search, then Newton on (P − p)·P′ = 0. */
function parameterOf(curve: Curve, p: Vec3): number {
  const samples = 4000;
  let best = 0;
  let bestDistance = Infinity;
  for (let i = 0; i <= samples; i += 1) {
    const q = curve.point(i / samples);
    const d = (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2 + (q[2] - p[2]) ** 2;
    if (d < bestDistance) {
      bestDistance = d;
      best = i / samples;
    }
  }
  let u = best;
  for (let k = 0; k < 30; k += 1) {
    const q = curve.point(u);
    const d1 = curve.firstDerivative(u);
    const d2 = curve.secondDerivative(u);
    const r: Vec3 = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    const g = r[0] * d1[0] + r[1] * d1[1] + r[2] * d1[2];
    const dg = d1[0] ** 2 + d1[1] ** 2 + d1[2] ** 2 + r[0] * d2[0] + r[1] * d2[1] + r[2] * d2[2];
    if (!(dg > 0)) break;
    const next = Math.min(1, Math.max(0, u - g / dg));
    if (Math.abs(next - u) < 1e-15) break;
    u = next;
  }
  return u;
}

describe('the first page', () => {
  it('draws the scene: a good part of the canvas is not background', async () => {
    const pixels = await canvasPixels(page);
    expect(pixels.width).toBeGreaterThan(100);
    // Background #f4f5f7; grid, curve, beads and the arrow cover a few per cent of the view.
    expect(nonBackgroundPixels(pixels, [0xf4, 0xf5, 0xf7])).toBeGreaterThan(0.02);
  });

  it('animates: rendered frames and the playback frame advance on their own', async () => {
    const before = await page.evaluate(() => {
      const lab = (window as unknown as LabWindow).__motionLab;
      return { frames: lab.frames, frame: lab.playback.frame, playing: lab.playback.playing };
    });
    expect(before.playing).toBe(true);
    await page.waitForFunction(
      (n) => (window as unknown as LabWindow).__motionLab.frames > n + 2,
      before.frames,
    );
    const frame = await page.evaluate(
      () => (window as unknown as LabWindow).__motionLab.playback.frame,
    );
    expect(frame).not.toBe(before.frame);
  });

  it('shows one curve with beads at equal Δu and at equal Δs, and a moving object', async () => {
    const scene = await sceneOf(page);
    expect(scene.curves).toHaveLength(1);
    expect(scene.objects.length).toBeGreaterThanOrEqual(1);
    expect(scene.objects[0]!.speed.kind).toBe('constant');
    const counts = await page.evaluate(() => {
      const lab = (window as unknown as LabWindow).__motionLab;
      return { u: lab.beads('equalU').length, s: lab.beads('equalS').length };
    });
    expect(counts.u).toBe(scene.view.beads.count);
    expect(counts.s).toBe(scene.view.beads.count);
  });

  it('spaces the equal-Δs beads equally in arc length, to 1e-9 of the length', async () => {
    const scene = await sceneOf(page);
    const spec = scene.curves[0]!;
    const beads = await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.beads('equalS'),
    );
    const curve = curveOf(spec);
    const lengths = beads.map((b) => lengthTo(curve, parameterOf(curve, b)));
    const total = lengthTo(curve, 1);
    const steps = spec.closed ? beads.length : beads.length - 1;
    const step = total / steps;
    const worst = Math.max(...lengths.slice(1).map((s, i) => Math.abs(s - lengths[i]! - step)));
    // The parametrization's u(s) bound is 1e-11; 1e-9·L leaves room for the nearest-point search.
    expect(worst / total).toBeLessThan(1e-9);
    // The equal-Δu beads are not equally spaced on this curve: that is the lecture's point.
    const uBeads = await page.evaluate(() =>
      (window as unknown as LabWindow).__motionLab.beads('equalU'),
    );
    const uLengths = uBeads.map((b) => lengthTo(curve, parameterOf(curve, b)));
    const uWorst = Math.max(...uLengths.slice(1).map((s, i) => Math.abs(s - uLengths[i]! - step)));
    expect(uWorst / step).toBeGreaterThan(0.05);
  });

  it('moves the object at constant arc-length speed: equal arc length in equal frames', async () => {
    const scene = await sceneOf(page);
    const spec = scene.curves[0]!;
    const curve = curveOf(spec);
    const total = lengthTo(curve, 1);
    const frames = scene.timeline.frames;
    const travelled: number[] = [];
    for (const frame of [0, frames / 4, frames / 2, (3 * frames) / 4]) {
      const position = await page.evaluate(async (f) => {
        const lab = (window as unknown as LabWindow).__motionLab;
        lab.playback.pause();
        lab.playback.seek(f);
        const drawn = lab.frames;
        while (lab.frames === drawn) await new Promise((resolve) => requestAnimationFrame(resolve));
        return lab.objectPositions()[0]!;
      }, frame);
      travelled.push(lengthTo(curve, parameterOf(curve, position)));
    }
    travelled.forEach((s, i) => {
      expect(Math.abs(s - (i * total) / 4) / total).toBeLessThan(1e-9);
    });
  });

  it('threw no uncaught exception', () => {
    expect(uncaughtErrors(page)).toEqual([]);
  });
});
