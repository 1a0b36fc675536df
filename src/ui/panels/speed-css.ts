/**
 * Import and export of CSS easing text, so a course page can reuse an ease made here and an ease
 * from a style sheet can be opened here: `cubic-bezier(x1, y1, x2, y2)` and the keywords that
 * CSS Easing Functions Level 1 (§2.2) defines as cubic Béziers.
 */
import type { SpeedSpec } from '../../sim/scene';

type CssSpec = Extract<SpeedSpec, { kind: 'css' }>;

/** The keyword easings of CSS as their cubic-bezier control points (CSS Easing Level 1 §2.2). */
export const CSS_KEYWORDS: Readonly<Record<string, readonly [number, number, number, number]>> = {
  linear: [0, 0, 1, 1],
  ease: [0.25, 0.1, 0.25, 1],
  'ease-in': [0.42, 0, 1, 1],
  'ease-out': [0, 0, 0.58, 1],
  'ease-in-out': [0.42, 0, 0.58, 1],
};

export type CssParse =
  { readonly ok: true; readonly spec: CssSpec } | { readonly ok: false; readonly message: string };

const NUMBER = String.raw`\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*`;
const FUNCTION = new RegExp(
  String.raw`^cubic-bezier\(${NUMBER},${NUMBER},${NUMBER},${NUMBER}\)$`,
  'i',
);

/**
 * Read `cubic-bezier(x1, y1, x2, y2)` or a keyword (a trailing `;` and an
 * `animation-timing-function:` / `transition-timing-function:` prefix are accepted). x1 and x2
 * must lie in [0, 1] as CSS requires; |y| is capped at `yLimit` (the scene's bound).
 */
export function parseCssEasing(text: string, yLimit = 1e3): CssParse {
  const cleaned = text
    .trim()
    .replace(/;$/, '')
    .replace(/^[a-z-]*timing-function\s*:\s*/i, '')
    .trim();
  const keyword = CSS_KEYWORDS[cleaned.toLowerCase()];
  if (keyword) {
    const [x1, y1, x2, y2] = keyword;
    return { ok: true, spec: { kind: 'css', x1, y1, x2, y2 } };
  }
  const match = FUNCTION.exec(cleaned);
  if (!match) {
    return {
      ok: false,
      message:
        'Expected cubic-bezier(x1, y1, x2, y2) or ease, ease-in, ease-out, ease-in-out, linear',
    };
  }
  const [x1, y1, x2, y2] = match.slice(1, 5).map(Number) as [number, number, number, number];
  if (![x1, y1, x2, y2].every(Number.isFinite)) {
    return { ok: false, message: 'cubic-bezier needs four finite numbers' };
  }
  if (x1 < 0 || x1 > 1 || x2 < 0 || x2 > 1) {
    return { ok: false, message: `x1 and x2 must lie between 0 and 1 (got ${x1} and ${x2})` };
  }
  if (Math.abs(y1) > yLimit || Math.abs(y2) > yLimit) {
    return { ok: false, message: `y1 and y2 must lie between −${yLimit} and ${yLimit}` };
  }
  return { ok: true, spec: { kind: 'css', x1, y1, x2, y2 } };
}

/** Round to 4 decimals for the text (CSS needs no more), without trailing zeros. */
const short = (x: number): string => String(Math.round(x * 1e4) / 1e4);

/** The CSS text of an ease: `cubic-bezier(0.25, 0.1, 0.25, 1)`. */
export function formatCssEasing(spec: CssSpec): string {
  return `cubic-bezier(${short(spec.x1)}, ${short(spec.y1)}, ${short(spec.x2)}, ${short(spec.y2)})`;
}
