import { describe, expect, it } from 'vitest';
import { formatCssEasing, parseCssEasing } from '../../../src/core/speed/css-text';
import { cssCubicBezier } from '../../../src/core/speed/css-cubic-bezier';
import { cubicBezierEasingFor, fitCssCubicBezier } from '../../../src/core/speed/css-fit';
import type { DistanceTime } from '../../../src/core/speed/distance-time';
import { easeParabolic } from '../../../src/core/speed/ease-parabolic';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { constantSpeed } from '../../../src/core/speed/constant-speed';
import { generalDistanceTime } from '../../../src/core/speed/general-distance-time';

describe('fitCssCubicBezier', () => {
  it('recovers a CSS curve from its own distance–time function', () => {
    const fit = fitCssCubicBezier(cssCubicBezier(0.3, 0.2, 0.6, 0.9));
    expect(fit.rmsError).toBeLessThan(1e-9);
    expect(fit.points.x1).toBeCloseTo(0.3, 5);
    expect(fit.points.y1).toBeCloseTo(0.2, 5);
    expect(fit.points.x2).toBeCloseTo(0.6, 5);
    expect(fit.points.y2).toBeCloseTo(0.9, 5);
  });

  it('exports constant speed as linear', () => {
    const fit = fitCssCubicBezier(constantSpeed);
    expect(fit.maxError).toBeLessThan(1e-12);
  });

  it('exports a cubic polynomial ease exactly (the Hermite start is already the answer)', () => {
    const smoothstep = generalDistanceTime([
      { t: 0, s: 0, v: 0 },
      { t: 1, s: 1, v: 0 },
    ]);
    const fit = fitCssCubicBezier(smoothstep);
    expect(fit.maxError).toBeLessThan(1e-12);
    expect(fit.points.x1).toBeCloseTo(1 / 3, 10);
    expect(fit.points.y1).toBeCloseTo(0, 10);
  });

  it('approximates the sine ease and the lecture’s parabolic ease closely', () => {
    const sine = fitCssCubicBezier(easeSine);
    expect(sine.maxError).toBeLessThan(0.01);
    const parabolic = fitCssCubicBezier(easeParabolic(20 / 60, 35 / 60));
    expect(parabolic.maxError).toBeLessThan(0.03);
    for (const fit of [sine, parabolic]) {
      expect(fit.points.x1).toBeGreaterThanOrEqual(0);
      expect(fit.points.x1).toBeLessThanOrEqual(1);
      expect(fit.points.x2).toBeGreaterThanOrEqual(0);
      expect(fit.points.x2).toBeLessThanOrEqual(1);
    }
  });

  it('is no worse than any keyword start on the sine ease (least squares beats its starts)', () => {
    const fit = fitCssCubicBezier(easeSine);
    const easeInOut = cssCubicBezier(0.42, 0, 0.58, 1);
    let keywordSquares = 0;
    for (let j = 0; j < 100; j++) {
      const t = (j + 0.5) / 100;
      keywordSquares += (easeInOut.position(t) - easeSine.position(t)) ** 2;
    }
    expect(fit.rmsError).toBeLessThanOrEqual(Math.sqrt(keywordSquares / 100));
  });
});

describe('fitCssCubicBezier with the monotone constraint', () => {
  it('keeps 0 ≤ y1 ≤ y2 ≤ 1 for a source that never runs back, so the export never does either', () => {
    const fit = fitCssCubicBezier(easeSine);
    expect(fit.points.y1).toBeGreaterThanOrEqual(0);
    expect(fit.points.y1).toBeLessThanOrEqual(fit.points.y2);
    expect(fit.points.y2).toBeLessThanOrEqual(1);
    expect(formatCssEasing(fit.points)).toBe('cubic-bezier(0.364, 0, 0.636, 1)');
  });

  it('is matched or beaten by the unconstrained fit, which may overshoot', () => {
    const constrained = fitCssCubicBezier(easeSine);
    const free = fitCssCubicBezier(easeSine, { monotone: false });
    expect(free.rmsError).toBeLessThanOrEqual(constrained.rmsError * (1 + 1e-9));
    expect(free.points.y1).toBeLessThan(0);
  });
});

describe('cubicBezierEasingFor', () => {
  /** The error of pasted text, measured independently: parse it, evaluate as a browser does. */
  function errorOfText(text: string, source: DistanceTime): number {
    const parsed = parseCssEasing(text);
    if (!parsed.ok) throw new Error(parsed.message);
    const { x1, y1, x2, y2 } = parsed.points;
    const curve = cssCubicBezier(x1, y1, x2, y2);
    let worst = 0;
    for (let i = 0; i <= 1000; i++) {
      worst = Math.max(worst, Math.abs(curve.progress(i / 1000) - source.position(i / 1000)));
    }
    return worst;
  }

  it('writes the sine ease as cubic-bezier(0.364, 0, 0.636, 1), within 3e-4 as written', () => {
    const easing = cubicBezierEasingFor(easeSine);
    expect(easing.text).toBe('cubic-bezier(0.364, 0, 0.636, 1)');
    expect(easing.points).toEqual({ x1: 0.364, y1: 0, x2: 0.636, y2: 1 });
    expect(easing.maxError).toBe(errorOfText(easing.text, easeSine));
    expect(easing.maxError).toBeLessThan(3e-4);
    expect(easing.rmsError).toBeLessThanOrEqual(easing.maxError);
  });

  it('reports honestly how roughly a three-phase ease fits one cubic-bezier (lecture example)', () => {
    const lecture = easeParabolic(20 / 60, 35 / 60);
    const easing = cubicBezierEasingFor(lecture);
    expect(easing.maxError).toBe(errorOfText(easing.text, lecture));
    expect(easing.maxError).toBeGreaterThan(1e-3);
    expect(easing.maxError).toBeLessThan(0.05);
  });

  it('writes constant speed as a curve with x(u) = y(u): off only by the browser solver’s 1e-7', () => {
    const easing = cubicBezierEasingFor(constantSpeed);
    expect(easing.points.x1).toBe(easing.points.y1);
    expect(easing.points.x2).toBe(easing.points.y2);
    expect(easing.maxError).toBeLessThan(1e-7);
  });
});
