/**
 * What a number field does with the text the user committed (Enter or leaving the field): the
 * value to use, and a short message when that is not what was typed (issue 13, item 5). Plain
 * TypeScript, no DOM, so every case is tested in Node (tests/ui/fields/number-entry.test.ts).
 *
 * - Empty, NaN, Infinity or words: nothing is used; the message says so and the field goes back
 *   to the value in use.
 * - A number outside [min, max]: the nearest end is used and the message names the limit and its
 *   reason ("Gauss points: at most 24; using 24").
 * - `integer`: a fraction is rounded to the nearest whole number, with a message.
 */

export interface NumberLimits {
  readonly min?: number;
  readonly max?: number;
  /** Why min is the limit, e.g. "t₂": shown as "at least 30 (t₂)". */
  readonly minReason?: string;
  readonly maxReason?: string;
  /** Whole numbers only (a fraction is rounded, with a message). */
  readonly integer?: boolean;
}

export type NumberEntry =
  | {
      readonly kind: 'value';
      /** The value to apply. */
      readonly value: number;
      /** Why `value` differs from the text (clamped or rounded), or null when it does not. */
      readonly message: string | null;
    }
  | {
      readonly kind: 'invalid';
      /** Why nothing is applied; the field shows the value in use again. */
      readonly message: string;
    };

/** Text of a number as a field shows it: at most `digits` significant digits, no "-0". */
export function formatFieldNumber(value: number, digits = 10): string {
  if (!Number.isFinite(value)) return '';
  const rounded = Number(value.toPrecision(digits));
  return String(Object.is(rounded, -0) ? 0 : rounded);
}

const limitText = (value: number, reason: string | undefined): string =>
  reason ? `${formatFieldNumber(value)} (${reason})` : formatFieldNumber(value);

/**
 * Reads `text` as a number for the field named `quantity` and applies `limits`. `previous` is the
 * value in use, named in the message when the text is refused.
 */
export function readNumberEntry(
  text: string,
  quantity: string,
  limits: NumberLimits,
  previous: number | null,
): NumberEntry {
  const trimmed = text.trim();
  // Number('') is 0 and Number(' ') too: an empty field is no number.
  const parsed = trimmed === '' ? Number.NaN : Number(trimmed.replace('−', '-'));
  const kept = previous === null ? '' : `; kept ${formatFieldNumber(previous)}`;
  if (!Number.isFinite(parsed)) {
    const what = trimmed === '' ? 'a number is needed' : `“${trimmed}” is not a number`;
    return { kind: 'invalid', message: `${quantity}: ${what}${kept}` };
  }
  let value = parsed;
  const reasons: string[] = [];
  if (limits.integer && !Number.isInteger(value)) {
    value = Math.round(value);
    reasons.push('a whole number');
  }
  if (limits.max !== undefined && value > limits.max) {
    value = limits.max;
    reasons.push(`at most ${limitText(limits.max, limits.maxReason)}`);
  } else if (limits.min !== undefined && value < limits.min) {
    value = limits.min;
    reasons.push(`at least ${limitText(limits.min, limits.minReason)}`);
  }
  if (reasons.length === 0) return { kind: 'value', value, message: null };
  return {
    kind: 'value',
    value,
    message: `${quantity}: ${reasons.join(', ')}; using ${formatFieldNumber(value)}`,
  };
}

/**
 * The message for an edit the store's gate refused (sim/store.ts CommitResult): the schema's
 * sentence, and the value kept.
 */
export function refusalMessage(quantity: string, reason: string, previous: number | null): string {
  const kept = previous === null ? '' : `; kept ${formatFieldNumber(previous)}`;
  return `${quantity}: refused, ${reason}${kept}`;
}
