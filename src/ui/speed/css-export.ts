/**
 * "Copy as CSS" of the speed panel, as a view model (plain TypeScript, no DOM; tested in Node in
 * tests/ui/speed/css-export.test.ts): any distance–time function as the nearest CSS
 * `cubic-bezier()` (core/speed/css-fit.ts, least squares) or as a `linear()` easing with enough
 * stops for a stated error (core/speed/css-linear.ts), each with the error of the text as
 * written, so a course page can animate the same motion.
 *
 * The errors are measured on the text that is copied (the cubic-bezier rounded to 4 decimals,
 * the linear() stops as printed), not on the unrounded fit.
 */
import { cssCubicBezier } from '../../core/speed/css-cubic-bezier';
import { fitCssCubicBezier } from '../../core/speed/css-fit';
import { linearEasingFor } from '../../core/speed/css-linear';
import { formatCssEasing, parseCssEasing } from '../../core/speed/css-text';
import type { DistanceTime } from '../../core/speed/distance-time';
import { formatValue } from '../plot/ticks';

/** Midpoint times at which the copied cubic-bezier is compared with the function. */
const CHECK_SAMPLES = 400;

/** The error bounds a user can ask of linear() (distance fractions of the path). */
export const LINEAR_TOLERANCES = [1e-2, 1e-3, 1e-4] as const;
export type LinearTolerance = (typeof LINEAR_TOLERANCES)[number];

export interface CssExport {
  /** The CSS easing text, ready to paste. */
  readonly text: string;
  /** Largest |easing(t) − s(t)| found, in fractions of the path. */
  readonly maxError: number;
  /** The sentence shown under the text. */
  readonly summary: string;
}

const percent = (fraction: number): string => `${formatValue(fraction * 100, 2)} %`;

/** The nearest cubic-bezier(), its largest and RMS error over 400 midpoints. */
export function cubicBezierExport(source: DistanceTime): CssExport {
  const fit = fitCssCubicBezier(source);
  const text = formatCssEasing(fit.points, { decimals: 4, preferKeyword: false });
  const parsed = parseCssEasing(text);
  const written = parsed.ok ? parsed.points : fit.points;
  const easing = cssCubicBezier(written.x1, written.y1, written.x2, written.y2);
  let maxError = 0;
  let sumOfSquares = 0;
  for (let j = 0; j < CHECK_SAMPLES; j++) {
    const t = (j + 0.5) / CHECK_SAMPLES;
    const error = Math.abs(easing.progress(t) - source.position(t));
    maxError = Math.max(maxError, error);
    sumOfSquares += error * error;
  }
  const rms = Math.sqrt(sumOfSquares / CHECK_SAMPLES);
  const ends =
    Math.abs(source.position(0)) > 1e-9 || Math.abs(source.position(1) - 1) > 1e-9
      ? ' A cubic-bezier always runs from 0 to 1; this function does not.'
      : '';
  return {
    text,
    maxError,
    summary:
      `Nearest cubic-bezier (least squares): largest error ${percent(maxError)} of the path, ` +
      `RMS ${percent(rms)}.` +
      ends,
  };
}

/** A linear() easing within `tolerance`, with its stop count and measured error. */
export function linearExport(source: DistanceTime, tolerance: LinearTolerance): CssExport {
  const easing = linearEasingFor(source, { tolerance });
  const met = easing.withinTolerance
    ? `within the ${percent(tolerance)} asked`
    : `above the ${percent(tolerance)} asked (a vertical tangent or the stop limit)`;
  return {
    text: easing.text,
    maxError: easing.maxError,
    summary:
      `linear() with ${easing.stops.length} stops: largest error ${percent(easing.maxError)} ` +
      `of the path, ${met}.`,
  };
}
