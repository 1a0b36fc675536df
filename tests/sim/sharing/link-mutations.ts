// The link fuzz's cases, shared by the seeded test (tests/sim/codec-fuzz.test.ts, 10,000 cases)
// and the benchmark (bench/fuzz.ts, 100,000): valid links of the sample scenes and random valid
// scenes, hostile scene texts behind a correct frame and checksum, and a deterministic mutator.
import fc from 'fast-check';
import { decodeBase64Url, encodeBase64Url } from '../../../src/sim/sharing/base64url';
import { encodeScene, encodeText } from '../../../src/sim/sharing/codec';
import { defaultScene, sampleScenes } from '../../../src/sim/default-scene';
import { sceneArbitrary } from '../scene-arbitrary';

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const ODD_CHARACTERS = ['%', '=', '+', '/', ' ', '#', '&', '\u0000', 'é', '😀', '\ud800'];

/** Mulberry32: a small, fast, deterministic generator (Tommy Ettinger, public domain). */
export function generator(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function mutate(
  links: readonly string[],
  hostile: readonly string[],
  random: () => number,
): string {
  const pick = (n: number) => Math.floor(random() * n);
  // One case in fifty is a hostile scene text (valid frame and checksum), half of them as they are
  // (most are large: more would make the seeded test slow).
  const fromHostile = random() < 0.02;
  const link = fromHostile ? hostile[pick(hostile.length)]! : links[pick(links.length)]!;
  if (fromHostile && random() < 0.5) return link;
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

/** Scene texts a hostile link could hold: each must be refused politely (or read as data). */
export function hostileTexts(): string[] {
  const base = defaultScene();
  const json = (value: unknown) => JSON.stringify(value);
  const curve = base.curves[0]!;
  return [
    '['.repeat(100_000),
    '{"a":'.repeat(5000) + '1' + '}'.repeat(5000),
    '['.repeat(17) + ']'.repeat(17),
    json({ ...base, curves: [{ ...curve, points: Array(130_000).fill([0, 0, 0]) }] }),
    json({ ...base, curves: Array(27_000).fill(curve) }),
    json({ ...base, objects: Array(5000).fill(base.objects[0]) }),
    json({
      ...base,
      curves: [
        {
          ...curve,
          type: 'bezier',
          bezier: { mode: 'single' },
          points: Array(999).fill([1, 2, 3]),
        },
      ],
    }),
    json({
      ...base,
      fit: {
        samples: Array(2000).fill({ t: 0, p: [0, 0, 0] }),
        order: 4,
        controlPoints: 1000,
        solver: 'qr',
      },
    }),
    json({ ...base, notes: 'x'.repeat(100_000) }),
    json(base).replace('"title"', '"__proto__":{"polluted":true},"title"'),
    json(base).replace('"title"', '"constructor":{"prototype":{"polluted":true}},"title"'),
    json(base).replace(/"frames":\d+/, '"frames":1e999'),
    json({ ...base, title: '</script><script>alert(1)</script>' }),
    json({ ...base, version: '1' }),
    json({ ...base, version: 2 ** 53 }),
    json([base]),
    'null',
    '"a scene"',
    '1e999',
    json({ ...base, timeline: { ...base.timeline, fps: -0 } }),
  ];
}

/** The links the fuzz starts from: valid scenes, and hostile texts in a correct frame. */
export async function fuzzLinks(): Promise<{ links: string[]; hostile: string[] }> {
  const scenes = [
    ...sampleScenes.map((s) => s.scene),
    ...fc.sample(sceneArbitrary, { numRuns: 12, seed: 7 }),
  ];
  const links = await Promise.all(scenes.map(encodeScene));
  const hostile = await Promise.all(hostileTexts().map(encodeText));
  return { links, hostile };
}

/** Whether a decode error is decodeScene's catch-all for an exception (codec.ts `decodeScene`). */
export const isCaughtException = (message: string): boolean =>
  message.startsWith('The link could not be read (');
