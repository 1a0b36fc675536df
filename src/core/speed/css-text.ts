/**
 * The CSS text of a cubic-bezier easing, so an ease made here can be pasted into a course page
 * and one from a stylesheet loaded here: `cubic-bezier(x1, y1, x2, y2)` and the keywords of CSS
 * Easing Functions Level 1 §2.2 (ease, ease-in, ease-out, ease-in-out, linear = cubic-bezier(0, 0,
 * 1, 1)). Parsing is case-insensitive and accepts CSS <number> syntax ("0.25", ".5", "-1e-1",
 * "+2"); x1 and x2 outside [0, 1] make the text invalid, as in CSS.
 */
import type { CubicBezierPoints } from './css-cubic-bezier';

export type CssEasingKeyword = 'ease' | 'ease-in' | 'ease-out' | 'ease-in-out' | 'linear';

export const CSS_EASING_KEYWORDS: Readonly<Record<CssEasingKeyword, CubicBezierPoints>> = {
  ease: { x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 },
  'ease-in': { x1: 0.42, y1: 0, x2: 1, y2: 1 },
  'ease-out': { x1: 0, y1: 0, x2: 0.58, y2: 1 },
  'ease-in-out': { x1: 0.42, y1: 0, x2: 0.58, y2: 1 },
  linear: { x1: 0, y1: 0, x2: 1, y2: 1 },
};

export type CssEasingParse =
  | {
      readonly ok: true;
      readonly points: CubicBezierPoints;
      readonly keyword: CssEasingKeyword | null;
    }
  | { readonly ok: false; readonly reason: 'syntax' | 'x-out-of-range'; readonly message: string };

const NUMBER = String.raw`\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?)\s*`;
const CUBIC_BEZIER = new RegExp(`^cubic-bezier\\(${NUMBER},${NUMBER},${NUMBER},${NUMBER}\\)$`, 'i');

/** Parse `ease-in-out`, `cubic-bezier(0.42, 0, 0.58, 1)`, … (surrounding spaces ignored). */
export function parseCssEasing(text: string): CssEasingParse {
  const trimmed = text.trim();
  const keyword = trimmed.toLowerCase();
  if (Object.hasOwn(CSS_EASING_KEYWORDS, keyword)) {
    const name = keyword as CssEasingKeyword;
    return { ok: true, points: CSS_EASING_KEYWORDS[name], keyword: name };
  }
  const match = CUBIC_BEZIER.exec(trimmed);
  if (match === null) {
    return {
      ok: false,
      reason: 'syntax',
      message: `not a CSS easing: expected a keyword or cubic-bezier(x1, y1, x2, y2), got "${trimmed}"`,
    };
  }
  const [x1, y1, x2, y2] = match.slice(1, 5).map(Number) as [number, number, number, number];
  if (!(x1 >= 0 && x1 <= 1 && x2 >= 0 && x2 <= 1)) {
    return {
      ok: false,
      reason: 'x-out-of-range',
      message: `cubic-bezier x1 and x2 must lie in [0, 1], got x1 = ${x1}, x2 = ${x2}`,
    };
  }
  return { ok: true, points: { x1, y1, x2, y2 }, keyword: null };
}

export interface CssFormatOptions {
  /** Decimal places kept (trailing zeros dropped); 3 by default, as hand-written CSS has. */
  readonly decimals?: number;
  /** Write the keyword when the rounded points equal one exactly (default true). */
  readonly preferKeyword?: boolean;
}

/** The CSS text of the points, e.g. `cubic-bezier(0.25, 0.1, 0.25, 1)` or `ease`. */
export function formatCssEasing(points: CubicBezierPoints, options: CssFormatOptions = {}): string {
  const decimals = options.decimals ?? 3;
  const round = (value: number) => {
    const text = value.toFixed(decimals);
    const number = Number(text);
    return Object.is(number, -0) ? 0 : number;
  };
  const rounded = [points.x1, points.y1, points.x2, points.y2].map(round);
  if (options.preferKeyword ?? true) {
    for (const [name, keywordPoints] of Object.entries(CSS_EASING_KEYWORDS)) {
      const values = [keywordPoints.x1, keywordPoints.y1, keywordPoints.x2, keywordPoints.y2];
      if (values.every((value, i) => value === rounded[i])) return name;
    }
  }
  return `cubic-bezier(${rounded.map(String).join(', ')})`;
}
