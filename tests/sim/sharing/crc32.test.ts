import { describe, expect, it } from 'vitest';
import { crc32 } from '../../../src/sim/sharing/crc32';

const bytes = (text: string) => new TextEncoder().encode(text);

describe('crc32', () => {
  it('gives the standard check value crc32("123456789") = 0xCBF43926', () => {
    expect(crc32(bytes('123456789'))).toBe(0xcbf43926);
  });

  it('gives 0 for no bytes and the known value for "The quick brown fox…"', () => {
    expect(crc32(new Uint8Array(0))).toBe(0);
    expect(crc32(bytes('The quick brown fox jumps over the lazy dog'))).toBe(0x414fa339);
  });

  it('detects every single-bit change of a message', () => {
    const message = bytes('{"version":1,"title":"Motion along a curve"}');
    const reference = crc32(message);
    for (let bit = 0; bit < message.length * 8; bit++) {
      const changed = message.slice();
      changed[bit >> 3]! ^= 1 << (bit & 7);
      expect(crc32(changed)).not.toBe(reference);
    }
  });
});
