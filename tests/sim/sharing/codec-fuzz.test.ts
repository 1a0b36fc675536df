// Fuzzing the link decoder: at least 10,000 mutated links (random character and byte changes,
// insertions, deletions, truncations, splices of two valid links, hostile scene texts behind a
// correct frame: tests/sim/link-mutations.ts), from a fixed seed so a failure reproduces. Every
// decode must return a result (no exception, no unhandled rejection). Its time is printed here
// and asserted (≤ 50 ms) in bench/fuzz.ts, which runs 100,000 cases. Scheduling noise on a shared machine (a GC pause, another process)
// is not the decoder's cost: a typical decode takes 1–2 ms, and pauses of 20–50 ms were seen even
// for inputs rejected without any work, so an input slower than RETIME_ABOVE is timed again (up
// to four times, until one run is fast) and its fastest run counts. The maximum of those is what
// is asserted and printed.
import { describe, expect, it } from 'vitest';
import { decodeScene, sceneToJsonText } from '../../../src/sim/sharing/codec';
import { fuzzLinks, generator, isCaughtException, mutate } from './link-mutations';

const MUTATIONS = 10_000;
const RETIME_ABOVE = 10;
async function timedDecode(text: string): Promise<{ ms: number; code: string; scene: string }> {
  const start = performance.now();
  const result = await decodeScene(text);
  const ms = performance.now() - start;
  if (result.ok) return { ms, code: 'ok', scene: sceneToJsonText(result.scene) };
  // decodeScene turns an exception it did not foresee into this message (codec.ts).
  const code = isCaughtException(result.error.message) ? 'exception' : result.error.code;
  return { ms, code, scene: '' };
}

describe('decodeScene fuzz', () => {
  it(`survives ${MUTATIONS} mutated and hostile links, each a scene or a typed error`, async () => {
    const { links, hostile } = await fuzzLinks();
    // The scenes as the decoder gives them back (its field order), to compare texts.
    // Some hostile texts are valid scenes (a script tag in the title is just text, an unknown
    // "__proto__" key is dropped): what they decode to counts as original too.
    const originals = new Set(
      (await Promise.all([...links, ...hostile].map(timedDecode))).map((d) => d.scene),
    );
    const random = generator(0x5eed);
    const counts = new Map<string, number>();
    let slowest = 0;
    let retimed = 0;
    const start = performance.now();
    for (let i = 0; i < MUTATIONS; i++) {
      const text = mutate(links, hostile, random);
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
    expect(counts.get('exception') ?? 0).toBe(0);
    expect(({} as Record<string, unknown>)['polluted']).toBeUndefined();
    // The mutations reach every layer of the decoder.
    for (const code of ['not-base64', 'truncated', 'corrupted', 'not-compressed', 'invalid']) {
      expect(counts.get(code) ?? 0, code).toBeGreaterThan(0);
    }
  }, 60_000);
});
