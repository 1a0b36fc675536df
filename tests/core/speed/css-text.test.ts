import { describe, expect, it } from 'vitest';
import {
  CSS_EASING_KEYWORDS,
  formatCssEasing,
  parseCssEasing,
} from '../../../src/core/speed/css-text';

describe('parseCssEasing', () => {
  it.each(Object.entries(CSS_EASING_KEYWORDS))('reads the keyword %s', (keyword, points) => {
    expect(parseCssEasing(keyword)).toEqual({ ok: true, points, keyword });
    expect(parseCssEasing(`  ${keyword.toUpperCase()} `)).toMatchObject({ ok: true, keyword });
  });

  it('reads cubic-bezier with any spacing, case and CSS number syntax', () => {
    expect(parseCssEasing('cubic-bezier(0.25, 0.1, 0.25, 1)')).toEqual({
      ok: true,
      points: { x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 },
      keyword: null,
    });
    expect(parseCssEasing('Cubic-Bezier( .5 ,-1e-1,1,+2 )')).toEqual({
      ok: true,
      points: { x1: 0.5, y1: -0.1, x2: 1, y2: 2 },
      keyword: null,
    });
  });

  it('rejects x outside [0, 1] as CSS does, and says why', () => {
    expect(parseCssEasing('cubic-bezier(1.1, 0, 0.5, 1)')).toMatchObject({
      ok: false,
      reason: 'x-out-of-range',
    });
  });

  it('rejects text that is not an easing', () => {
    for (const text of [
      '',
      'ease-sideways',
      'cubic-bezier(0, 0, 1)',
      'cubic-bezier(a, 0, 1, 1)',
      'steps(4)',
    ]) {
      expect(parseCssEasing(text)).toMatchObject({ ok: false, reason: 'syntax' });
    }
  });
});

describe('formatCssEasing', () => {
  it('writes cubic-bezier with three decimals and no trailing zeros', () => {
    expect(formatCssEasing({ x1: 0.3, y1: 0.12345, x2: 0.7, y2: 1 })).toBe(
      'cubic-bezier(0.3, 0.123, 0.7, 1)',
    );
    expect(formatCssEasing({ x1: 0.3, y1: -0.0001, x2: 0.7, y2: 1 })).toBe(
      'cubic-bezier(0.3, 0, 0.7, 1)',
    );
  });

  it('writes the keyword when the points are one, unless told not to', () => {
    expect(formatCssEasing({ x1: 0.42, y1: 0, x2: 0.58, y2: 1 })).toBe('ease-in-out');
    expect(formatCssEasing({ x1: 0.42, y1: 0, x2: 0.58, y2: 1 }, { preferKeyword: false })).toBe(
      'cubic-bezier(0.42, 0, 0.58, 1)',
    );
  });

  it('round-trips through parseCssEasing', () => {
    const points = { x1: 0.123, y1: -0.456, x2: 0.789, y2: 1.5 };
    const parsed = parseCssEasing(formatCssEasing(points));
    expect(parsed).toEqual({ ok: true, points, keyword: null });
  });
});
