// The rules of the one number field (issue 13, item 5), in Node: the value used and the message
// for every kind of text a user commits.
import { describe, expect, it } from 'vitest';
import {
  formatFieldNumber,
  readNumberEntry,
  refusalMessage,
} from '../../../src/ui/fields/number-entry';

const gauss = { min: 2, max: 24, integer: true } as const;

describe('readNumberEntry', () => {
  it('a number inside the limits is used as typed, without a message', () => {
    expect(readNumberEntry('10', 'Gauss points', gauss, 5)).toEqual({
      kind: 'value',
      value: 10,
      message: null,
    });
  });

  it('100000 Gauss points: the cap is used and the message says so', () => {
    expect(readNumberEntry('100000', 'Gauss points', gauss, 5)).toEqual({
      kind: 'value',
      value: 24,
      message: 'Gauss points: at most 24; using 24',
    });
  });

  it('below the minimum: the minimum, with its reason when one is given', () => {
    expect(readNumberEntry('-3', 't₂', { min: 30, minReason: 't₁', max: 90 }, 40)).toEqual({
      kind: 'value',
      value: 30,
      message: 't₂: at least 30 (t₁); using 30',
    });
  });

  it('t₁ 110 on a 90-frame timeline is clamped to 90 with the reason', () => {
    const entry = readNumberEntry('110', 't₁', { min: 0, max: 90, maxReason: 't₂' }, 20);
    expect(entry).toEqual({ kind: 'value', value: 90, message: 't₁: at most 90 (t₂); using 90' });
  });

  it('a fraction where whole numbers are needed is rounded, with a message', () => {
    expect(readNumberEntry('3.6', 'Order k', { min: 2, max: 10, integer: true }, 4)).toEqual({
      kind: 'value',
      value: 4,
      message: 'Order k: a whole number; using 4',
    });
  });

  it('rounding and clamping together name both reasons', () => {
    const entry = readNumberEntry('30.5', 'Gauss points', gauss, 5);
    expect(entry).toEqual({
      kind: 'value',
      value: 24,
      message: 'Gauss points: a whole number, at most 24; using 24',
    });
  });

  it.each([
    ['NaN', 'Gauss points: “NaN” is not a number; kept 5'],
    ['abc', 'Gauss points: “abc” is not a number; kept 5'],
    ['Infinity', 'Gauss points: “Infinity” is not a number; kept 5'],
    ['', 'Gauss points: a number is needed; kept 5'],
    ['   ', 'Gauss points: a number is needed; kept 5'],
  ])('“%s” is refused and the value in use is named', (text, message) => {
    expect(readNumberEntry(text, 'Gauss points', gauss, 5)).toEqual({ kind: 'invalid', message });
  });

  it('accepts the minus sign the panels print (−)', () => {
    expect(readNumberEntry('−0.5', 'v', {}, 0)).toEqual({
      kind: 'value',
      value: -0.5,
      message: null,
    });
  });

  it('without a previous value the message names none', () => {
    expect(readNumberEntry('x', 'v', {}, null)).toEqual({
      kind: 'invalid',
      message: 'v: “x” is not a number',
    });
  });

  it('1e300 without limits is a number (the store gate decides)', () => {
    expect(readNumberEntry('1e300', 'Key v', {}, 0.5)).toEqual({
      kind: 'value',
      value: 1e300,
      message: null,
    });
  });
});

describe('refusalMessage and formatFieldNumber', () => {
  it('quotes the schema and the kept value', () => {
    expect(refusalMessage('Key v', 'objects[0].speed.keys[1].v must be at most 1000000', 0.5)).toBe(
      'Key v: refused, objects[0].speed.keys[1].v must be at most 1000000; kept 0.5',
    );
  });

  it('prints at most 10 significant digits and never −0', () => {
    expect(formatFieldNumber(1 / 3)).toBe('0.3333333333');
    expect(formatFieldNumber(-0)).toBe('0');
    expect(formatFieldNumber(90.00000000001)).toBe('90');
    expect(formatFieldNumber(Number.NaN)).toBe('');
  });
});
