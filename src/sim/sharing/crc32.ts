/**
 * CRC-32 (IEEE 802.3, the checksum of zip, gzip and PNG): reflected polynomial 0xEDB88320, initial
 * value and final xor 0xFFFFFFFF, table-driven, one table lookup per byte. A link carries the
 * CRC of its scene text, so a changed character that still decompresses to some text is caught:
 * every error burst of up to 32 bits is detected, and a random change passes with probability
 * 2⁻³². Check value: crc32("123456789") = 0xCBF43926.
 */
const TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

/** The CRC-32 of `bytes` as an unsigned 32-bit integer. */
export function crc32(bytes: Uint8Array): number {
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = TABLE[(c ^ bytes[i]!) & 0xff]! ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
