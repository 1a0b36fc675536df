/**
 * Any distance–time function as a CSS `linear()` easing (CSS Easing Functions Level 2, "linear
 * easing function"): stops ⟨output, input %⟩ joined by straight lines, which a browser
 * interpolates exactly. Unlike `cubic-bezier()` it follows any s(t) — several phases, keys,
 * overshoot — to a stated error ε, at the price of more stops.
 *
 * Stops are chosen adaptively: each piece between the function's breakpoints (where a is only
 * piecewise defined) is bisected until the chord over [a, b] is within ε/2 of s at 7 interior
 * points and the linear-interpolation bound (b − a)²/8 · max|s″| is below 0.9ε, with max|s″|
 * estimated as 1.25 × the largest exact |a(t)| at those points (the margin covers a varying
 * inside the interval). Beside a vertical tangent (a CSS cubic-bezier with x1 = 0 or x2 = 1, where
 * s ~ t^⅓ and a is unbounded) h²·|a| still falls as h shrinks, so the splitting ends; an interval
 * no double can split is kept. The numbers are then rounded for writing (outputs to ε/100, each
 * input so that its shift times the local slope is below ε/100), and `maxError` is measured on the
 * stops as written, against s at 16 points per interval and at every stop.
 *
 * The tests check |linear(t) − s(t)| ≤ ε on a dense grid for every preset, keyed curves that
 * overshoot and CSS curves with vertical tangents (ε = 1e-2 … 1e-4), and in Chromium that the text
 * is accepted and its progress agrees within ε. Typical sizes: the sine ease needs 15 stops at
 * ε = 1e-2, 43 at 1e-3, 113 at 1e-4 (bisection overshoots the optimum by up to 2×).
 *
 * Domain: any DistanceTime on t ∈ [0, 1]; ε ∈ [1e-6, 0.1] (RangeError otherwise). At most
 * 20,000 stops are made; past that (or beside a vertical tangent at t = 1, where times are no
 * finer than one ulp of 1) `withinTolerance` says whether ε was met.
 */
import { requireFinite } from '../errors';
import type { DistanceTime } from './distance-time';

/** One stop: the output (distance fraction) at an input (time fraction, 0 … 1; CSS writes %). */
export interface LinearStop {
  readonly input: number;
  readonly output: number;
}

export interface LinearEasing {
  /** The stops as written in `text` (rounded), sorted by input, first at 0 and last at 1. */
  readonly stops: readonly LinearStop[];
  /** `linear(0, 0.0123 5%, …, 1)`, ready to paste as a CSS easing. */
  readonly text: string;
  /** The requested bound ε: every |linear(t) − s(t)| is meant to be below it. */
  readonly tolerance: number;
  /** The largest |linear(t) − s(t)| measured (16 points per interval and every stop). */
  readonly maxError: number;
  /**
   * maxError ≤ ε. False only beside a steep vertical tangent at t = 1 (a CSS cubic-bezier with
   * x2 = 1), where times are no finer than one ulp of 1 and ε is below what stops reach there, or
   * when the stop limit (20,000) was reached.
   */
  readonly withinTolerance: boolean;
}

export interface LinearEasingOptions {
  /** The error bound ε in distance fractions (default 1e-3: 0.1 % of the path). */
  readonly tolerance?: number;
}

const CHECK_POINTS = 7;
/** Most stops written: a guard for functions no ε-budget can follow (a text of ~400 KB). */
const MAXIMUM_STOPS = 20_000;
const MEASURE_POINTS = 16;
/** Safety factor on the sampled max|a| in the interpolation bound (a varies inside an interval). */
const ACCELERATION_MARGIN = 1.25;

/** The stops and text of a `linear()` easing within `tolerance` of `source` on [0, 1]. */
export function linearEasingFor(
  source: DistanceTime,
  options: LinearEasingOptions = {},
): LinearEasing {
  const tolerance = requireFinite(options.tolerance ?? 1e-3, 'tolerance');
  if (!(tolerance >= 1e-6 && tolerance <= 0.1)) {
    throw new RangeError(`tolerance must lie in [1e-6, 0.1], got ${tolerance}`);
  }
  const half = tolerance / 2;
  const inputs: number[] = [0];
  const refine = (start: number, end: number, sStart: number, sEnd: number): void => {
    const width = end - start;
    let chordError = 0;
    let largestAcceleration = 0;
    for (let k = 1; k <= CHECK_POINTS; k++) {
      const t = start + (width * k) / (CHECK_POINTS + 1);
      const chord = sStart + ((sEnd - sStart) * k) / (CHECK_POINTS + 1);
      chordError = Math.max(chordError, Math.abs(source.position(t) - chord));
      largestAcceleration = Math.max(largestAcceleration, Math.abs(source.acceleration(t)));
    }
    const bound = (width * width * ACCELERATION_MARGIN * largestAcceleration) / 8;
    const middle = start + width / 2;
    // An interval that no double splits (width ≈ one ulp of t) is kept as it is.
    const unsplittable = !(middle > start && middle < end);
    const full = inputs.length >= MAXIMUM_STOPS;
    if (unsplittable || full || (chordError <= half && bound <= 0.9 * tolerance)) {
      inputs.push(end);
      return;
    }
    const sMiddle = source.position(middle);
    refine(start, middle, sStart, sMiddle);
    refine(middle, end, sMiddle, sEnd);
  };
  const breakpoints = [...new Set([0, ...source.breakpoints.filter((b) => b > 0 && b < 1), 1])];
  for (let i = 0; i + 1 < breakpoints.length; i++) {
    const start = breakpoints[i]!;
    const end = breakpoints[i + 1]!;
    // s is continuous at breakpoints (only v and a jump), so a piece's ends are s(start), s(end).
    refine(start, end, source.position(start), source.position(end));
  }
  const stops = writtenStops(inputs, source, tolerance);
  const maxError = measuredError(stops, source);
  return {
    stops,
    text: formatLinearEasing(stops),
    tolerance,
    maxError,
    withinTolerance: maxError <= tolerance,
  };
}

/**
 * The CSS `linear()` function of sorted stops at input `t` (the spec's algorithm): the segment
 * whose first stop is the last with input ≤ t (the first segment before it, the last after),
 * interpolated linearly; a segment of zero width gives its second output.
 */
export function evaluateLinearEasing(stops: readonly LinearStop[], t: number): number {
  if (stops.length === 0) return t;
  if (stops.length === 1) return stops[0]!.output;
  let index = 0;
  for (let i = 0; i < stops.length; i++) if (stops[i]!.input <= t) index = i;
  if (index === stops.length - 1) index -= 1;
  const a = stops[index]!;
  const b = stops[index + 1]!;
  if (a.input === b.input) return b.output;
  return a.output + ((b.output - a.output) * (t - a.input)) / (b.input - a.input);
}

/**
 * `linear(out, out in%, …, out)`: the first and last stops carry no position (0 % and 100 % by
 * default). Outputs are written as their shortest round-trip text, inputs as the shortest
 * percentage p with p / 100 = input exactly, so reading the text back gives the same stops.
 */
export function formatLinearEasing(stops: readonly LinearStop[]): string {
  const parts = stops.map((stop, i) => {
    const output = String(stop.output);
    if (i === 0 || i === stops.length - 1) return output;
    return `${output} ${percentText(stop.input)}%`;
  });
  return `linear(${parts.join(', ')})`;
}

function percentText(input: number): string {
  for (let digits = 1; digits < 21; digits++) {
    const text = trimmed((input * 100).toPrecision(digits));
    if (Number(text) / 100 === input) return text;
  }
  return String(input * 100);
}

/**
 * Round the stops for writing: outputs to ε/100 (at least two decimals); each inner input to the
 * fewest significant digits (3 … 17) whose rounding, times the steeper neighbouring segment's
 * slope, moves the line by at most ε/100. The first stop is at 0, the last at 1, exactly.
 */
function writtenStops(
  inputs: readonly number[],
  source: DistanceTime,
  tolerance: number,
): LinearStop[] {
  const outputDecimals = Math.max(2, Math.ceil(-Math.log10(tolerance)) + 2);
  const outputs = inputs.map((input) => Number(source.position(input).toFixed(outputDecimals)) + 0);
  return inputs.map((input, i) => {
    const output = outputs[i]!;
    if (i === 0 || i === inputs.length - 1) return { input, output };
    const slope = Math.max(
      Math.abs((output - outputs[i - 1]!) / (input - inputs[i - 1]!)),
      Math.abs((outputs[i + 1]! - output) / (inputs[i + 1]! - input)),
    );
    const allowed = tolerance / 100 / Math.max(slope, 1e-300);
    const digits = Math.min(17, Math.max(3, Math.ceil(Math.log10(input / allowed)) + 1));
    return { input: Number((input * 100).toPrecision(digits)) / 100, output };
  });
}

/** Decimal text without trailing zeros in its mantissa ("1.2500e-9" → "1.25e-9", "50.0" → "50"). */
function trimmed(text: string): string {
  const [mantissa, exponent] = text.split('e') as [string, string | undefined];
  const short = mantissa.includes('.') ? mantissa.replace(/0+$/, '').replace(/\.$/, '') : mantissa;
  return exponent === undefined ? short : `${short}e${exponent}`;
}

function measuredError(stops: readonly LinearStop[], source: DistanceTime): number {
  let worst = 0;
  const consider = (t: number) => {
    worst = Math.max(worst, Math.abs(evaluateLinearEasing(stops, t) - source.position(t)));
  };
  for (let i = 0; i + 1 < stops.length; i++) {
    const start = stops[i]!.input;
    const end = stops[i + 1]!.input;
    consider(start);
    for (let k = 1; k < MEASURE_POINTS; k++) consider(start + ((end - start) * k) / MEASURE_POINTS);
  }
  consider(1);
  return worst;
}
