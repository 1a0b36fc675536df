// "Copy as CSS" in Node: the texts the speed panel copies and the errors it states, checked
// against the function on a grid independent of the exporters' own measurement.
import { describe, expect, it } from 'vitest';
import { cssCubicBezier } from '../../../src/core/speed/css-cubic-bezier';
import { parseCssEasing } from '../../../src/core/speed/css-text';
import { distanceTimeOf } from '../../../src/sim/build-curve';
import type { SpeedSpec } from '../../../src/sim/scene';
import {
  cubicBezierExport,
  LINEAR_TOLERANCES,
  linearExport,
} from '../../../src/ui/speed/css-export';

const sine: SpeedSpec = { kind: 'sine' };
const cruise: SpeedSpec = { kind: 'sine-cruise', t1: 0.25, t2: 0.75 };
const grid = Array.from({ length: 1001 }, (_, i) => i / 1000);

/** Piecewise-linear evaluation of a `linear(…)` text (stops with percentages, as exported). */
function evaluateLinearText(text: string, t: number): number {
  const inner = text.slice('linear('.length, -1);
  const stops = inner.split(',').map((part, i, all) => {
    const [output, input] = part.trim().split(/\s+/);
    const at = input === undefined ? i / (all.length - 1) : Number(input.replace('%', '')) / 100;
    return { input: at, output: Number(output) };
  });
  for (let i = 1; i < stops.length; i++) {
    const a = stops[i - 1]!;
    const b = stops[i]!;
    if (t <= b.input) {
      if (b.input === a.input) return b.output;
      return a.output + ((b.output - a.output) * (t - a.input)) / (b.input - a.input);
    }
  }
  return stops[stops.length - 1]!.output;
}

describe('cubicBezierExport', () => {
  it('a CSS ease is copied as itself, error below 1e-6 (the browser solver’s own tolerance)', () => {
    const copy = cubicBezierExport(
      distanceTimeOf({ kind: 'css', x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 }),
    );
    expect(copy.text).toBe('cubic-bezier(0.25, 0.1, 0.25, 1)');
    // The copied text runs in Chromium's solver (progress, |Δx| < 1e-7), the panel's
    // function in the exact one: they differ by ~2e-7.
    expect(copy.maxError).toBeLessThan(1e-6);
  });

  it('constant speed: a straight cubic-bezier, error below 1e-4 after rounding', () => {
    const copy = cubicBezierExport(distanceTimeOf({ kind: 'constant' }));
    expect(copy.maxError).toBeLessThan(1e-4);
    expect(copy.summary).toMatch(/^Nearest cubic-bezier \(least squares\): largest error /);
  });

  it('the stated error is the copied text’s: re-evaluated on a 1001-point grid', () => {
    const source = distanceTimeOf(cruise);
    const copy = cubicBezierExport(source);
    const parsed = parseCssEasing(copy.text);
    expect(parsed.ok).toBe(true);
    if (!parsed.ok) return;
    const { x1, y1, x2, y2 } = parsed.points;
    const easing = cssCubicBezier(x1, y1, x2, y2);
    const worst = Math.max(...grid.map((t) => Math.abs(easing.progress(t) - source.position(t))));
    // The panel measures at 400 midpoints; the dense grid may find a little more.
    expect(worst).toBeLessThan(copy.maxError * 1.05 + 1e-6);
    expect(worst).toBeGreaterThan(copy.maxError * 0.95);
    // A sine with a cruise is not a cubic: a visible but small error.
    expect(copy.maxError).toBeGreaterThan(1e-4);
    expect(copy.maxError).toBeLessThan(0.05);
  });

  it('says so when the function does not run from 0 to 1', () => {
    const copy = cubicBezierExport(
      distanceTimeOf({
        kind: 'keys',
        monotone: false,
        keys: [
          { t: 0, s: 0, v: null },
          { t: 1, s: 0.8, v: null },
        ],
      }),
    );
    expect(copy.summary).toContain('A cubic-bezier always runs from 0 to 1');
  });
});

describe('linearExport', () => {
  it.each(LINEAR_TOLERANCES)(
    'sine ease at %s: every point of the copied text within ε',
    (tolerance) => {
      const source = distanceTimeOf(sine);
      const copy = linearExport(source, tolerance);
      expect(copy.text.startsWith('linear(')).toBe(true);
      const worst = Math.max(
        ...grid.map((t) => Math.abs(evaluateLinearText(copy.text, t) - source.position(t))),
      );
      expect(worst).toBeLessThanOrEqual(tolerance);
      expect(copy.maxError).toBeLessThanOrEqual(tolerance);
      expect(copy.summary).toMatch(/^linear\(\) with \d+ stops: largest error .* within the /);
    },
  );

  it('a finer ε needs more stops', () => {
    const source = distanceTimeOf(cruise);
    const count = (tolerance: (typeof LINEAR_TOLERANCES)[number]) =>
      Number(/with (\d+) stops/.exec(linearExport(source, tolerance).summary)![1]);
    expect(count(1e-2)).toBeLessThan(count(1e-3));
    expect(count(1e-3)).toBeLessThan(count(1e-4));
  });
});
