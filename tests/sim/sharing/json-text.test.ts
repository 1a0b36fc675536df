import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { checkJsonShape, nestsDeeperThan, toJsonText } from '../../../src/sim/sharing/json-text';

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

describe('nestsDeeperThan', () => {
  it('counts lists and objects, not brackets inside strings or after escapes', () => {
    expect(nestsDeeperThan('[[[]]]', 3)).toBe(false);
    expect(nestsDeeperThan('[[[[]]]]', 3)).toBe(true);
    expect(nestsDeeperThan('{"a":{"b":[1]}}', 3)).toBe(false);
    expect(nestsDeeperThan('{"a":{"b":[{}]}}', 3)).toBe(true);
    expect(nestsDeeperThan('["[[[[[[", "\\"]', 1)).toBe(false);
    expect(nestsDeeperThan('["\\"[[[[", 1]', 1)).toBe(false);
    expect(nestsDeeperThan('["\\\\", [[[]]]]', 3)).toBe(true);
  });

  it('agrees with the depth of JSON.stringify output of random nested values', () => {
    const depth = (value: unknown): number =>
      typeof value === 'object' && value !== null
        ? 1 + Math.max(0, ...Object.values(value).map(depth))
        : 0;
    fc.assert(
      fc.property(fc.jsonValue({ maxDepth: 6 }), (value) => {
        const text = JSON.stringify(value);
        const d = depth(value);
        expect(nestsDeeperThan(text, d)).toBe(false);
        if (d > 0) expect(nestsDeeperThan(text, d - 1)).toBe(true);
      }),
      { seed: 13, numRuns: 500 },
    );
  });

  it('refuses 1 MB of "[" and passes exactly the limit', () => {
    expect(nestsDeeperThan('['.repeat(1_000_000), 16)).toBe(true);
    expect(nestsDeeperThan('['.repeat(16) + ']'.repeat(16), 16)).toBe(false);
    expect(nestsDeeperThan('['.repeat(17) + ']'.repeat(17), 16)).toBe(true);
  });
});

describe('checkJsonShape', () => {
  it('counts the items of every list (commas at its own level, not in strings or nested lists)', () => {
    expect(checkJsonShape('[1,2,3]', 16, 3)).toBe(null);
    expect(checkJsonShape('[1,2,3,4]', 16, 3)).toBe('too-many-items');
    expect(checkJsonShape('[[1,2,3],[1,2,3],[1,2,3]]', 16, 3)).toBe(null);
    expect(checkJsonShape('["a,b,c,d,e"]', 16, 3)).toBe(null);
    // Commas between object fields are not list items.
    expect(checkJsonShape('{"a":1,"b":2,"c":3,"d":4}', 16, 3)).toBe(null);
    expect(checkJsonShape('{"a":[1,2],"b":[1,2,3,4]}', 16, 3)).toBe('too-many-items');
    expect(checkJsonShape('['.repeat(20), 16, 3)).toBe('too-deep');
  });

  it('agrees with the longest list of random JSON values', () => {
    const longest = (value: unknown): number =>
      typeof value === 'object' && value !== null
        ? Math.max(Array.isArray(value) ? value.length : 0, ...Object.values(value).map(longest))
        : 0;
    fc.assert(
      fc.property(fc.jsonValue({ maxDepth: 4 }), (value) => {
        const text = JSON.stringify(value);
        const n = longest(value);
        expect(checkJsonShape(text, 16, Math.max(1, n))).toBe(null);
        if (n > 1) expect(checkJsonShape(text, 16, n - 1)).toBe('too-many-items');
      }),
      { seed: 21, numRuns: 500 },
    );
  });
});
