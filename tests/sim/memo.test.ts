import { describe, expect, it } from 'vitest';
import { memoPerValue } from '../../src/sim/memo';

describe('memoPerValue', () => {
  it('computes once per key object and answers the same value after', () => {
    let calls = 0;
    const lengthOf = memoPerValue((list: readonly number[]) => {
      calls++;
      return { length: list.length };
    });
    const a = [1, 2, 3];
    const first = lengthOf(a);
    expect(lengthOf(a)).toBe(first);
    expect(calls).toBe(1);
  });

  it('keeps equal but distinct values apart (identity, not contents: scenes are immutable)', () => {
    let calls = 0;
    const copy = memoPerValue((list: readonly number[]) => (calls++, [...list]));
    expect(copy([1])).not.toBe(copy([1]));
    expect(calls).toBe(2);
  });

  it('caches an undefined result too', () => {
    let calls = 0;
    const nothing = memoPerValue((_key: object): undefined => void calls++);
    const key = {};
    nothing(key);
    nothing(key);
    expect(calls).toBe(1);
  });
});
