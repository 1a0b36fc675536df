// The CSS easings of src/core/speed against the browser itself: Chromium's Web Animations
// (`element.animate(…, { easing })`, `getComputedTiming().progress`) on the same curves and times.
import { afterAll, describe, expect, it } from 'vitest';
import { cssCubicBezier } from '../../src/core/speed/css-cubic-bezier';
import { evaluateLinearEasing, linearEasingFor } from '../../src/core/speed/css-linear';
import type { DistanceTime } from '../../src/core/speed/distance-time';
import { generalDistanceTime } from '../../src/core/speed/general-distance-time';
import { SPEED_PRESETS } from '../../src/core/speed/presets';
import { createDistanceTime } from '../../src/core/speed/speed-function';

/**
 * Animation time is exact in whole milliseconds (Chromium keeps it in 0.1 ms steps), so with a
 * duration of 100,000 ms the time fraction of `currentTime = m` is m / 100,000, the same double
 * the test passes to the core.
 */
const DURATION = 100_000;

/** 51 times in [0, 1]: a grid of 41 and the ends closely, where vertical tangents are steepest. */
const TIME_STEPS: readonly number[] = [
  ...Array.from({ length: 41 }, (_, i) => i * 2_500),
  1,
  5,
  10,
  50,
  100,
  99_900,
  99_950,
  99_990,
  99_995,
  99_999,
];

/** 24 curves: the keywords, vertical end tangents, x1 = x2, y outside [0, 1], steep ones. */
const CURVES: readonly (readonly [number, number, number, number])[] = [
  [0.25, 0.1, 0.25, 1],
  [0.42, 0, 1, 1],
  [0, 0, 0.58, 1],
  [0.42, 0, 0.58, 1],
  [0, 0, 1, 1],
  [0, 1, 0, 1],
  [1, 0, 1, 0],
  [1, 0, 0, 1],
  [0, 1, 1, 0],
  [0.5, 0.5, 0.5, 0.5],
  [0.3, 0.8, 0.3, 0.1],
  [0.68, -0.55, 0.265, 1.55],
  [0.5, -0.5, 0.5, 1.5],
  [0.3, 2, 0.7, -1],
  [0.6, -3, 0.4, 4],
  [0, 2, 1, -1],
  [0.05, 0.95, 0.05, 0.95],
  [0.95, 0.05, 0.95, 0.05],
  [0.001, 1, 0.001, 1],
  [0.999, 0, 0.999, 0],
  [0, 0, 0, 1],
  [1, 0, 1, 1],
  [0.9, 0.1, 0.1, 0.9],
  [0.175, 0.885, 0.32, 1.275],
];

const host = document.createElement('div');
document.body.append(host);
afterAll(() => host.remove());

/** Chromium's progress of `easing` at the time fraction step / DURATION. */
function browserProgress(easing: string, steps: readonly number[]): number[] {
  const animation = host.animate([{ opacity: 0 }, { opacity: 1 }], {
    duration: DURATION,
    easing,
    fill: 'both',
  });
  animation.pause();
  const progress = steps.map((step) => {
    animation.currentTime = step;
    return animation.effect!.getComputedTiming().progress!;
  });
  animation.cancel();
  return progress;
}

describe('cssCubicBezier(…).progress against Chromium', () => {
  it('accepts every test curve as an easing (the comparison below is not vacuous)', () => {
    for (const [x1, y1, x2, y2] of CURVES) {
      const easing = `cubic-bezier(${x1}, ${y1}, ${x2}, ${y2})`;
      expect(() => browserProgress(easing, [0])).not.toThrow();
    }
  });

  it('agrees to 1e-6 on 24 curves × 51 times, vertical tangents and overshoot included', () => {
    let worst = 0;
    const failures: string[] = [];
    for (const [x1, y1, x2, y2] of CURVES) {
      const easing = `cubic-bezier(${x1}, ${y1}, ${x2}, ${y2})`;
      const browser = browserProgress(easing, TIME_STEPS);
      const curve = cssCubicBezier(x1, y1, x2, y2);
      TIME_STEPS.forEach((step, i) => {
        const difference = Math.abs(curve.progress(step / DURATION) - browser[i]!);
        worst = Math.max(worst, difference);
        if (!(difference <= 1e-6))
          failures.push(`${easing} at t = ${step / DURATION}: ${difference}`);
      });
    }
    expect(failures).toEqual([]);
    // The same arithmetic in the same order, so far closer than 1e-6: observed 6.9e-13 (the
    // compiled solver may fuse multiply-adds). A regression bound, an order above that.
    expect(worst).toBeLessThan(1e-11);
  });
});

const LINEAR_SOURCES: readonly (readonly [string, DistanceTime])[] = [
  ...SPEED_PRESETS.map((preset) => [preset.id, createDistanceTime(preset.spec)] as const),
  [
    'keys that overshoot and come back',
    generalDistanceTime([
      { t: 0, s: 0, v: 0 },
      { t: 0.4, s: 1.2, v: 0 },
      { t: 1, s: 1, v: 0 },
    ]),
  ],
  ['cubic-bezier(0, 1, 0, 1)', cssCubicBezier(0, 1, 0, 1)],
  ['cubic-bezier(0.68, -0.55, 0.265, 1.55)', cssCubicBezier(0.68, -0.55, 0.265, 1.55)],
];

describe('linearEasingFor(…).text in Chromium', () => {
  for (const tolerance of [1e-3, 1e-4]) {
    it(`is accepted, and its progress is within ε = ${tolerance} of the function (${LINEAR_SOURCES.length} functions × 51 times)`, () => {
      const failures: string[] = [];
      let worstAgainstStops = 0;
      for (const [name, source] of LINEAR_SOURCES) {
        const easing = linearEasingFor(source, { tolerance });
        expect(CSS.supports('transition-timing-function', easing.text)).toBe(true);
        const browser = browserProgress(easing.text, TIME_STEPS);
        TIME_STEPS.forEach((step, i) => {
          const t = step / DURATION;
          const error = Math.abs(browser[i]! - source.position(t));
          if (!(error <= tolerance)) failures.push(`${name} at t = ${t}: ${error}`);
          worstAgainstStops = Math.max(
            worstAgainstStops,
            Math.abs(browser[i]! - evaluateLinearEasing(easing.stops, t)),
          );
        });
      }
      expect(failures).toEqual([]);
      // Chromium interpolates the same stops: observed agreement to 2.2e-16.
      expect(worstAgainstStops).toBeLessThan(1e-9);
    });
  }
});
