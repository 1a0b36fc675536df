// The orientation panel's input parsing: typed text is checked before anything reaches the store.
import { describe, expect, it } from 'vitest';
import {
  parseFiniteNumber,
  parseFiniteNumbers,
  parseKeyFrame,
} from '../../../../src/ui/orientation/input';

describe('parseFiniteNumber', () => {
  it('reads decimals, signs, exponents and the typographic minus', () => {
    expect(parseFiniteNumber(' 12.5 ', 'x')).toEqual({ ok: true, value: 12.5 });
    expect(parseFiniteNumber('-3', 'x')).toEqual({ ok: true, value: -3 });
    expect(parseFiniteNumber('\u22122.5', 'x')).toEqual({ ok: true, value: -2.5 });
    expect(parseFiniteNumber('1e2', 'x')).toEqual({ ok: true, value: 100 });
    expect(parseFiniteNumber('.5', 'x')).toEqual({ ok: true, value: 0.5 });
  });

  it.each([
    ['', 'is empty'],
    ['   ', 'is empty'],
    ['NaN', 'must be a number'],
    ['Infinity', 'must be a number'],
    ['abc', 'must be a number'],
    ['1,5', 'must be a number'],
    ['12px', 'must be a number'],
    ['1e999', 'too large'],
  ])('rejects “%s” with a message naming the field', (text, words) => {
    const result = parseFiniteNumber(text, 'Euler y');
    expect(result.ok).toBe(false);
    if (!result.ok) {
      expect(result.message).toContain('Euler y');
      expect(result.message).toContain(words);
    }
  });

  it('reports the first bad field of several', () => {
    const result = parseFiniteNumbers([
      { text: '1', name: 'a' },
      { text: 'x', name: 'b' },
      { text: '', name: 'c' },
    ]);
    expect(result).toEqual({ ok: false, message: 'b must be a number, got “x”.' });
  });

  it('accepts only whole key frames on the timeline', () => {
    expect(parseKeyFrame('30', 120)).toEqual({ ok: true, value: 30 });
    expect(parseKeyFrame('120', 120)).toEqual({ ok: true, value: 120 });
    expect(parseKeyFrame('2.5', 120).ok).toBe(false);
    expect(parseKeyFrame('-1', 120).ok).toBe(false);
    expect(parseKeyFrame('121', 120).ok).toBe(false);
  });
});
