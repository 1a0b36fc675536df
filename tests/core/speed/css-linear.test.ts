import { describe, expect, it } from 'vitest';
import { cssCubicBezier } from '../../../src/core/speed/css-cubic-bezier';
import {
  evaluateLinearEasing,
  formatLinearEasing,
  linearEasingFor,
  type LinearStop,
} from '../../../src/core/speed/css-linear';
import type { DistanceTime } from '../../../src/core/speed/distance-time';
import { easeParabolic } from '../../../src/core/speed/ease-parabolic';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { easeSineCruise } from '../../../src/core/speed/ease-sine-cruise';
import { generalDistanceTime } from '../../../src/core/speed/general-distance-time';
import { SPEED_PRESETS } from '../../../src/core/speed/presets';
import { createDistanceTime } from '../../../src/core/speed/speed-function';

const sources: readonly (readonly [string, DistanceTime])[] = [
  ...SPEED_PRESETS.map(
    (preset) => [`preset ${preset.id}`, createDistanceTime(preset.spec)] as const,
  ),
  ['parabolic(1, 1)', easeParabolic(1, 1)],
  ['parabolic(0.1, 0.1)', easeParabolic(0.1, 0.1)],
  ['sine-cruise(0, 0.9)', easeSineCruise(0, 0.9)],
  [
    'keys that overshoot and come back',
    generalDistanceTime([
      { t: 0, s: 0, v: 0 },
      { t: 0.4, s: 1.2, v: 0 },
      { t: 1, s: 1, v: 0 },
    ]),
  ],
  ['cubic-bezier(0, 1, 0, 1), vertical tangent at t = 0', cssCubicBezier(0, 1, 0, 1)],
  ['cubic-bezier(1, 0, 1, 0), vertical tangent at t = 1', cssCubicBezier(1, 0, 1, 0)],
  ['cubic-bezier(0.68, -0.55, 0.265, 1.55), overshoot', cssCubicBezier(0.68, -0.55, 0.265, 1.55)],
];

/** A dense check independent of the stops: 20,001 uniform times plus both sides of every stop. */
function denseError(stops: readonly LinearStop[], source: DistanceTime): number {
  let worst = 0;
  const consider = (t: number) => {
    if (t < 0 || t > 1) return;
    worst = Math.max(worst, Math.abs(evaluateLinearEasing(stops, t) - source.position(t)));
  };
  for (let i = 0; i <= 20_000; i++) consider(i / 20_000);
  for (let i = 0; i + 1 < stops.length; i++) {
    const a = stops[i]!.input;
    const b = stops[i + 1]!.input;
    for (let k = 0; k <= 64; k++) consider(a + ((b - a) * k) / 64);
  }
  return worst;
}

/** Reads `linear(…)` back as CSS does: positions in %, the first at 0 %, the last at 100 %. */
function parseLinear(text: string): LinearStop[] {
  const inner = /^linear\((.*)\)$/.exec(text)![1]!;
  const parts = inner.split(',').map((part) => part.trim().split(/\s+/));
  return parts.map(([output, input], i) => ({
    output: Number(output),
    input: i === 0 ? 0 : i === parts.length - 1 ? 1 : Number(input!.replace('%', '')) / 100,
  }));
}

describe('linearEasingFor', () => {
  for (const tolerance of [1e-2, 1e-3, 1e-4]) {
    for (const [name, source] of sources) {
      it(`${name}: within ε = ${tolerance} on a dense grid, as its measured maxError says`, () => {
        const easing = linearEasingFor(source, { tolerance });
        const dense = denseError(easing.stops, source);
        expect(dense).toBeLessThanOrEqual(tolerance);
        expect(easing.maxError).toBeLessThanOrEqual(tolerance);
        expect(easing.withinTolerance).toBe(true);
        expect(easing.stops[0]!.input).toBe(0);
        expect(easing.stops[easing.stops.length - 1]!.input).toBe(1);
        // The text is the stops: reading it back gives the same numbers.
        const parsed = parseLinear(easing.text);
        expect(parsed.length).toBe(easing.stops.length);
        parsed.forEach((stop, i) => {
          expect(stop.output).toBe(easing.stops[i]!.output);
          expect(stop.input).toBe(easing.stops[i]!.input);
        });
      });
    }
  }

  it('needs few stops for smooth eases (sine: 15 at ε = 1e-2, 43 at 1e-3, 113 at 1e-4; regression)', () => {
    expect(linearEasingFor(easeSine, { tolerance: 1e-2 }).stops.length).toBe(15);
    expect(linearEasingFor(easeSine).stops.length).toBe(43);
    expect(linearEasingFor(easeSine, { tolerance: 1e-4 }).stops.length).toBe(113);
  });

  it('is exact for constant speed: linear(0, 1)', () => {
    const easing = linearEasingFor(createDistanceTime({ kind: 'constant' }));
    expect(easing.text).toBe('linear(0, 1)');
    expect(easing.maxError).toBe(0);
  });

  it('rejects a tolerance outside [1e-6, 0.1] or not a number', () => {
    expect(() => linearEasingFor(easeSine, { tolerance: 0 })).toThrow(RangeError);
    expect(() => linearEasingFor(easeSine, { tolerance: 0.5 })).toThrow(RangeError);
    expect(() => linearEasingFor(easeSine, { tolerance: Number.NaN })).toThrow(RangeError);
  });
});

describe('evaluateLinearEasing', () => {
  const stops: LinearStop[] = [
    { input: 0, output: 0 },
    { input: 0.5, output: 0.8 },
    { input: 0.5, output: 0.2 },
    { input: 1, output: 1 },
  ];

  it('interpolates linearly between stops and takes the later stop at a repeated input', () => {
    expect(evaluateLinearEasing(stops, 0.25)).toBeCloseTo(0.4, 15);
    expect(evaluateLinearEasing(stops, 0.5)).toBe(0.2);
    expect(evaluateLinearEasing(stops, 0.75)).toBeCloseTo(0.6, 15);
  });

  it('extrapolates beyond the ends with the end segments, as the spec does', () => {
    expect(evaluateLinearEasing(stops, -0.5)).toBeCloseTo(-0.8, 15);
    expect(evaluateLinearEasing(stops, 1.5)).toBeCloseTo(1.8, 15);
  });

  it('formats positions in percent, trims zeros, and reads back to the same inputs', () => {
    const tiny = Number('1.5e-9') / 100; // an input as linearEasingFor makes them: a percentage / 100
    const text = formatLinearEasing([
      { input: 0, output: 0 },
      { input: 0.125, output: 0.5 },
      { input: tiny, output: 0.25 },
      { input: 1, output: 1 },
    ]);
    expect(text.startsWith('linear(0, 0.5 12.5%, 0.25 ')).toBe(true);
    expect(text.endsWith('0.25 1.5e-9%, 1)')).toBe(true);
    expect(parseLinear(text)[2]!.input).toBe(tiny);
  });
});
