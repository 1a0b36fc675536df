// Fuzzing the link decoder: at least 10,000 mutated links (random character and byte changes,
// insertions, deletions, truncations, splices of two valid links), from a fixed seed so a failure
// reproduces. Every decode must return a result (no exception, no unhandled rejection) and none
// may take more than 50 ms. Scheduling noise on a shared machine (a GC pause, another process)
// is not the decoder's cost: a typical decode takes 1–2 ms, and pauses of 20–50 ms were seen even
// for inputs rejected without any work, so an input slower than RETIME_ABOVE is timed again (up
// to four times, until one run is fast) and its fastest run counts. The maximum of those is what
// is asserted and printed.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { decodeScene, encodeScene, sceneToJsonText } from '../../src/sim/codec';
import { decodeBase64Url, encodeBase64Url } from '../../src/sim/base64url';
import { sampleScenes } from '../../src/sim/default-scene';
import { sceneArbitrary } from './scene-arbitrary';

const MUTATIONS = 10_000;
const LIMIT_MILLISECONDS = 50;
const RETIME_ABOVE = 10;
const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const ODD_CHARACTERS = ['%', '=', '+', '/', ' ', '#', '&', '\u0000', 'é', '😀', '\ud800'];

/** Mulberry32: a small, fast, deterministic generator (Tommy Ettinger, public domain). */
function generator(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function mutate(links: readonly string[], random: () => number): string {
  const pick = (n: number) => Math.floor(random() * n);
  const link = links[pick(links.length)]!;
  const at = pick(link.length);
  switch (pick(8)) {
    case 0: {
      // One to three characters replaced by other base64url characters: the length stays right,
      // so the damage reaches decompression and the checksum.
      const chars = [...link];
      for (let k = 0, n = 1 + pick(3); k < n; k++) chars[pick(chars.length)] = ALPHABET[pick(64)]!;
      return chars.join('');
    }
    case 1:
      return link.slice(0, at) + ODD_CHARACTERS[pick(ODD_CHARACTERS.length)]! + link.slice(at + 1);
    case 2:
      return link.slice(0, at);
    case 3: {
      const other = links[pick(links.length)]!;
      return link.slice(0, at) + other.slice(pick(other.length));
    }
    case 4:
      return link.slice(0, at) + ALPHABET[pick(64)]! + link.slice(at);
    case 5:
      return link.slice(0, at) + link.slice(at + 1 + pick(4));
    case 6: {
      // Bytes changed under the base64 layer: flipped bits, random bytes, the frame included.
      const bytes = (decodeBase64Url(link) as { bytes: Uint8Array }).bytes.slice();
      for (let k = 0, n = 1 + pick(4); k < n; k++) {
        const i = pick(bytes.length);
        bytes[i] = random() < 0.5 ? bytes[i]! ^ (1 << pick(8)) : pick(256);
      }
      return encodeBase64Url(bytes);
    }
    default: {
      const length = pick(40);
      return link.slice(0, at) + link.slice(at, at + length) + link.slice(at);
    }
  }
}

async function timedDecode(text: string): Promise<{ ms: number; code: string; scene: string }> {
  const start = performance.now();
  const result = await decodeScene(text);
  const ms = performance.now() - start;
  return result.ok
    ? { ms, code: 'ok', scene: sceneToJsonText(result.scene) }
    : { ms, code: result.error.code, scene: '' };
}

describe('decodeScene fuzz', () => {
  it(`survives ${MUTATIONS} mutated links, each decoded in under ${LIMIT_MILLISECONDS} ms`, async () => {
    const scenes = [
      ...sampleScenes.map((s) => s.scene),
      ...fc.sample(sceneArbitrary, { numRuns: 12, seed: 7 }),
    ];
    const links = await Promise.all(scenes.map(encodeScene));
    // The scenes as the decoder gives them back (its field order), to compare texts.
    const originals = new Set((await Promise.all(links.map(timedDecode))).map((d) => d.scene));
    const random = generator(0x5eed);
    const counts = new Map<string, number>();
    let slowest = 0;
    let retimed = 0;
    const start = performance.now();
    for (let i = 0; i < MUTATIONS; i++) {
      const text = mutate(links, random);
      const decoded = await timedDecode(text);
      let ms = decoded.ms;
      const code = decoded.code;
      // A mutation that still decodes (a character replaced by itself, padding bits) must give
      // back one of the original scenes, never a silently different one.
      if (code === 'ok') expect(originals.has(decoded.scene)).toBe(true);
      if (ms > RETIME_ABOVE) {
        retimed++;
        for (let k = 0; k < 4 && ms > RETIME_ABOVE; k++) {
          ms = Math.min(ms, (await timedDecode(text)).ms);
        }
      }
      slowest = Math.max(slowest, ms);
      counts.set(code, (counts.get(code) ?? 0) + 1);
    }
    const total = performance.now() - start;
    console.info(
      `fuzz: ${MUTATIONS} links in ${(total / 1000).toFixed(1)} s, slowest decode ` +
        `${slowest.toFixed(1)} ms (${retimed} re-timed); outcomes ` +
        JSON.stringify(Object.fromEntries([...counts].sort())),
    );
    expect(slowest).toBeLessThan(LIMIT_MILLISECONDS);
    // The mutations reach every layer of the decoder.
    for (const code of ['not-base64', 'truncated', 'corrupted', 'not-compressed']) {
      expect(counts.get(code) ?? 0, code).toBeGreaterThan(0);
    }
  }, 60_000);
});
