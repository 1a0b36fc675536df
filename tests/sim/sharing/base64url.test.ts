import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { decodeBase64Url, encodeBase64Url } from '../../../src/sim/sharing/base64url';

describe('base64url', () => {
  it('matches the RFC 4648 test vectors (URL alphabet, no padding)', () => {
    const vectors: [string, string][] = [
      ['', ''],
      ['f', 'Zg'],
      ['fo', 'Zm8'],
      ['foo', 'Zm9v'],
      ['foob', 'Zm9vYg'],
      ['fooba', 'Zm9vYmE'],
      ['foobar', 'Zm9vYmFy'],
    ];
    for (const [plain, encoded] of vectors) {
      expect(encodeBase64Url(new TextEncoder().encode(plain))).toBe(encoded);
    }
    expect(encodeBase64Url(new Uint8Array([0xfb, 0xff, 0xbf]))).toBe('-_-_');
  });

  it('agrees with Node’s Buffer base64url on random bytes and decodes back', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 300 }), (data) => {
        const text = encodeBase64Url(data);
        expect(text).toBe(Buffer.from(data).toString('base64url'));
        expect(decodeBase64Url(text)).toEqual({ ok: true, bytes: data });
      }),
      { seed: 3, numRuns: 300 },
    );
  });

  it('tolerates padding and reports a foreign character with its position', () => {
    expect(decodeBase64Url('Zm8=')).toEqual({ ok: true, bytes: new TextEncoder().encode('fo') });
    expect(decodeBase64Url('Zm+v')).toEqual({ ok: false, position: 2, character: '+' });
    expect(decodeBase64Url('Zm😀')).toEqual({ ok: false, position: 2, character: '😀' });
  });

  it('drops a lone final character (a cut-off text) instead of inventing a byte', () => {
    expect(decodeBase64Url('Zm9vY')).toEqual({ ok: true, bytes: new TextEncoder().encode('foo') });
  });

  it('encodes long inputs (chunked) exactly', () => {
    const data = Uint8Array.from({ length: 100_000 }, (_, i) => (i * 7919) & 255);
    expect(encodeBase64Url(data)).toBe(Buffer.from(data).toString('base64url'));
  });
});
