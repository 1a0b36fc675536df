import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { toJsonText } from '../../src/sim/json-text';

describe('toJsonText', () => {
  it('writes what JSON.stringify writes, except −0', () => {
    const value = { a: [1, 2.5, 'x"y', true, null], b: { c: 1e-300, d: 1e21 }, e: undefined };
    expect(toJsonText(value)).toBe(JSON.stringify(value));
    expect(toJsonText([-0, 0])).toBe('[-0,0]');
    expect(Object.is(JSON.parse(toJsonText(-0)), -0)).toBe(true);
  });

  it('reads back every finite double bit for bit, −0 and subnormals included', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        expect(Object.is(JSON.parse(toJsonText(x)), x)).toBe(true);
      }),
      { seed: 9, numRuns: 2000 },
    );
  });

  it('keeps lone surrogates as escapes, so text survives UTF-8', () => {
    const text = toJsonText('a\ud800b');
    expect(text).toBe('"a\\ud800b"');
    expect(JSON.parse(text)).toBe('a\ud800b');
  });

  it('refuses what JSON cannot hold instead of dropping it', () => {
    expect(() => toJsonText(Number.NaN)).toThrow(TypeError);
    expect(() => toJsonText([Infinity])).toThrow(TypeError);
    expect(() => toJsonText(() => 1)).toThrow(TypeError);
    expect(() => toJsonText(1n)).toThrow(TypeError);
  });
});
