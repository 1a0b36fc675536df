/**
 * Reading the numbers a user types for an orientation key. Text from an input box is checked here,
 * before anything reaches the store: a result is either the numbers or a message that says, in
 * plain words, which field is wrong and why. Nothing is changed on a message.
 */

export type ParseResult<T> =
  { readonly ok: true; readonly value: T } | { readonly ok: false; readonly message: string };

/**
 * A finite decimal number from an input's text: accepts a leading sign, decimals, an exponent and
 * the typographic minus (−) that labels elsewhere use. Rejects empty text, words, NaN, Infinity
 * and numbers too large to be finite (1e999).
 */
export function parseFiniteNumber(text: string, field: string): ParseResult<number> {
  const trimmed = text.trim().replace(/\u2212/g, '-');
  if (trimmed === '') return { ok: false, message: `${field} is empty: type a number.` };
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(trimmed))
    return { ok: false, message: `${field} must be a number, got “${text.trim()}”.` };
  const value = Number(trimmed);
  if (!Number.isFinite(value))
    return { ok: false, message: `${field} is too large, got “${text.trim()}”.` };
  return { ok: true, value };
}

/** Several fields at once: the first message wins, so the user fixes one thing at a time. */
export function parseFiniteNumbers(
  fields: readonly { readonly text: string; readonly name: string }[],
): ParseResult<number[]> {
  const values: number[] = [];
  for (const field of fields) {
    const result = parseFiniteNumber(field.text, field.name);
    if (!result.ok) return result;
    values.push(result.value);
  }
  return { ok: true, value: values };
}

/**
 * A key frame typed by the user: an integer in [0, frames]. A fraction is an error rather than
 * rounded silently, since the user would not see the key move.
 */
export function parseKeyFrame(text: string, frames: number): ParseResult<number> {
  const result = parseFiniteNumber(text, 'Frame');
  if (!result.ok) return result;
  if (!Number.isInteger(result.value))
    return { ok: false, message: `Frame must be a whole number, got ${result.value}.` };
  if (result.value < 0 || result.value > frames)
    return { ok: false, message: `Frame must be between 0 and ${frames}, got ${result.value}.` };
  return result;
}
