/**
 * base64url (RFC 4648 §5): the URL- and filename-safe alphabet A–Z a–z 0–9 '-' '_', without
 * padding, so an encoded scene can sit in a URL's hash unescaped.
 */
const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const VALUES = (() => {
  const values = new Int16Array(128).fill(-1);
  for (let i = 0; i < ALPHABET.length; i++) values[ALPHABET.charCodeAt(i)] = i;
  return values;
})();

/** Bytes to base64url text, without padding: ⌈4n/3⌉ characters for n bytes. */
export function encodeBase64Url(bytes: Uint8Array): string {
  const parts: string[] = [];
  let chunk = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const a = bytes[i]!;
    const b = bytes[i + 1];
    const c = bytes[i + 2];
    chunk += ALPHABET[a >> 2]! + ALPHABET[((a & 3) << 4) | ((b ?? 0) >> 4)]!;
    if (b !== undefined) chunk += ALPHABET[((b & 15) << 2) | ((c ?? 0) >> 6)]!;
    if (c !== undefined) chunk += ALPHABET[c & 63]!;
    if (chunk.length >= 8192) {
      parts.push(chunk);
      chunk = '';
    }
  }
  parts.push(chunk);
  return parts.join('');
}

export type Base64UrlResult =
  | { readonly ok: true; readonly bytes: Uint8Array }
  | { readonly ok: false; readonly position: number; readonly character: string };

/**
 * base64url text to bytes. Trailing '=' padding is tolerated; any other character outside the
 * alphabet is reported with its position. A final lone character (6 bits, less than a byte, only
 * possible in a cut-off text) is dropped: the caller's framing then sees the missing bytes.
 */
export function decodeBase64Url(text: string): Base64UrlResult {
  let end = text.length;
  while (end > 0 && text.charCodeAt(end - 1) === 61 /* '=' */ && text.length - end < 2) end--;
  const bytes = new Uint8Array(Math.floor((end * 3) / 4));
  let buffer = 0;
  let bits = 0;
  let length = 0;
  for (let i = 0; i < end; i++) {
    const code = text.charCodeAt(i);
    const value = code < 128 ? VALUES[code]! : -1;
    if (value < 0) {
      return { ok: false, position: i, character: String.fromCodePoint(text.codePointAt(i)!) };
    }
    buffer = ((buffer << 6) | value) & 0xffffff;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes[length++] = (buffer >> bits) & 0xff;
    }
  }
  return { ok: true, bytes: bytes.subarray(0, length) };
}
