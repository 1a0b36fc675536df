/**
 * Axis ticks at "nice" numbers (1, 2 or 5 times a power of ten) and their labels.
 *
 * Algorithm: after Heckbert, "Nice numbers for graph labels", Graphics Gems I (1990), pp. 61–63:
 * the span divided by the wanted number of intervals is rounded to the nearest nice number (one
 * rounding, not Heckbert's two, so 60 frames get ticks every 10 rather than every 20). Ticks are computed as integer multiples of the step (k · step), not by
 * repeated addition, so no round-off accumulates along the axis.
 */

/** The range an axis shows, min < max. */
export interface AxisRange {
  readonly min: number;
  readonly max: number;
}

/** The nice number closest to `x` > 0 (round) or the smallest nice number ≥ x (ceil). */
export function niceNumber(x: number, round: boolean): number {
  const exponent = Math.floor(Math.log10(x));
  const power = 10 ** exponent;
  const fraction = x / power;
  let nice: number;
  if (round) nice = fraction < 1.5 ? 1 : fraction < 3 ? 2 : fraction < 7 ? 5 : 10;
  else nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  return nice * power;
}

/** Tick step and values inside [min, max] (inclusive up to round-off), about `count` of them. */
export function niceTicks(
  range: AxisRange,
  count = 5,
): { readonly step: number; readonly values: readonly number[] } {
  const span = range.max - range.min;
  if (!(span > 0) || !Number.isFinite(span)) return { step: 0, values: [range.min] };
  const step = niceNumber(span / Math.max(1, count - 1), true);
  const first = Math.ceil(range.min / step - 1e-9);
  const last = Math.floor(range.max / step + 1e-9);
  const values: number[] = [];
  // toPrecision(12) removes the last-bit noise of k · step (0.6000000000000001 → 0.6); + 0 turns −0
  // into 0.
  for (let k = first; k <= last; k++) values.push(Number((k * step).toPrecision(12)) + 0);
  return { step, values };
}

/**
 * A range for data spanning [low, high]: widened to nice tick values so the outermost ticks sit
 * on the frame. An empty or degenerate span (a constant series) is widened to ±1 around it (or
 * ±10 % of its size), so a flat line is still drawn inside the frame.
 */
export function niceRange(low: number, high: number, count = 5): AxisRange {
  if (!Number.isFinite(low) || !Number.isFinite(high)) return { min: 0, max: 1 };
  if (high < low) [low, high] = [high, low];
  if (high - low <= 1e-12 * Math.max(1, Math.abs(low), Math.abs(high))) {
    const pad = low === 0 ? 1 : Math.abs(low) * 0.1;
    low -= pad;
    high += pad;
  }
  const step = niceNumber((high - low) / Math.max(1, count - 1), true);
  const clean = (x: number) => Number(x.toPrecision(12)) + 0;
  return {
    min: clean(Math.floor(low / step + 1e-9) * step),
    max: clean(Math.ceil(high / step - 1e-9) * step),
  };
}

/** The label of a tick value: as many decimals as the step needs, exponent form if huge or tiny. */
export function formatTick(value: number, step: number): string {
  if (value === 0 || Math.abs(value) < step * 1e-9) return '0';
  const magnitude = Math.abs(value);
  if (magnitude >= 1e6 || magnitude < 1e-4) {
    const digits = Math.max(0, Math.min(6, -Math.floor(Math.log10(step / magnitude))));
    return value.toExponential(digits).replace('e+', 'e');
  }
  const decimals = step > 0 ? Math.max(0, Math.min(10, -Math.floor(Math.log10(step) + 1e-9))) : 2;
  return value.toFixed(decimals).replace('-', '−');
}

/** A value for text (tables, summaries): about `digits` significant digits, no trailing zeros. */
export function formatValue(value: number, digits = 4): string {
  if (!Number.isFinite(value)) return String(value);
  if (value === 0) return '0';
  const magnitude = Math.abs(value);
  if (magnitude >= 1e6 || magnitude < 1e-3)
    return value.toExponential(digits - 1).replace('e+', 'e');
  return Number(value.toPrecision(digits)).toString().replace('-', '−');
}
