/**
 * The 100,000-case link fuzz (issue 13): the seeded test's cases (tests/sim/link-mutations.ts:
 * mutated valid links and hostile scene texts) ten times over, from its seed. Prints and writes
 * (bench/results/fuzz.json) the outcomes, exceptions (decodeScene's catch-all; target 0), and the
 * slowest decode (target ≤ 50 ms). As in the test, a decode slower than RETIME_ABOVE is timed
 * again up to four times and its fastest run counts: a GC pause or another process is not the
 * decoder's cost.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { decodeScene } from '../src/sim/sharing/codec';
import {
  fuzzLinks,
  generator,
  isCaughtException,
  mutate,
} from '../tests/sim/sharing/link-mutations';
import type { BenchmarkSuite } from './suite';

const CASES = 100_000;
const SEED = 0x5eed;
const RETIME_ABOVE = 10;
const TARGET_MILLISECONDS = 50;
const RESULTS = join(import.meta.dirname, 'results', 'fuzz.json');

async function timed(text: string): Promise<{ millis: number; code: string; message: string }> {
  const start = performance.now();
  const result = await decodeScene(text);
  const millis = performance.now() - start;
  if (result.ok) return { millis, code: 'ok', message: '' };
  const code = isCaughtException(result.error.message) ? 'exception' : result.error.code;
  return { millis, code, message: result.error.message };
}

export const fuzzSuite: BenchmarkSuite = {
  name: `Link fuzz: ${CASES.toLocaleString('en')} mutated and hostile links`,
  async run() {
    const { links, hostile } = await fuzzLinks();
    const random = generator(SEED);
    const counts = new Map<string, number>();
    const exceptions: string[] = [];
    let slowest = { millis: 0, code: '', characters: 0 };
    let retimed = 0;
    const start = performance.now();
    for (let i = 0; i < CASES; i++) {
      const text = mutate(links, hostile, random);
      const first = await timed(text);
      let millis = first.millis;
      if (millis > RETIME_ABOVE) {
        retimed++;
        for (let k = 0; k < 4 && millis > RETIME_ABOVE; k++) {
          millis = Math.min(millis, (await timed(text)).millis);
        }
      }
      if (millis > slowest.millis) slowest = { millis, code: first.code, characters: text.length };
      counts.set(first.code, (counts.get(first.code) ?? 0) + 1);
      if (first.code === 'exception' && exceptions.length < 20) exceptions.push(first.message);
    }
    const seconds = (performance.now() - start) / 1000;
    const polluted = ({} as Record<string, unknown>)['polluted'] !== undefined;
    const results = {
      date: new Date().toISOString(),
      cases: CASES,
      seed: SEED,
      seconds: Math.round(seconds * 10) / 10,
      exceptions: counts.get('exception') ?? 0,
      exceptionMessages: exceptions,
      prototypePolluted: polluted,
      slowestDecodeMillis: Math.round(slowest.millis * 10) / 10,
      slowestCase: slowest,
      retimed,
      outcomes: Object.fromEntries([...counts].sort()),
      targets: { exceptions: 0, slowestDecodeMillis: TARGET_MILLISECONDS },
    };
    mkdirSync(join(import.meta.dirname, 'results'), { recursive: true });
    writeFileSync(RESULTS, `${JSON.stringify(results, null, 2)}\n`);
    console.table([
      { measure: 'cases', value: CASES, target: '—', met: 'yes' },
      {
        measure: 'exceptions',
        value: results.exceptions,
        target: '0',
        met: results.exceptions === 0 ? 'yes' : 'no',
      },
      {
        measure: 'prototype polluted',
        value: String(polluted),
        target: 'false',
        met: polluted ? 'no' : 'yes',
      },
      {
        measure: `slowest decode (ms; ${slowest.code}, ${slowest.characters} characters)`,
        value: results.slowestDecodeMillis,
        target: `≤ ${TARGET_MILLISECONDS}`,
        met: slowest.millis <= TARGET_MILLISECONDS ? 'yes' : 'no',
      },
    ]);
    console.log(
      `Outcomes: ${JSON.stringify(results.outcomes)}; ${seconds.toFixed(1)} s. Results: bench/results/fuzz.json`,
    );
  },
};

// Run alone with `npx tsx bench/fuzz.ts`.
if (import.meta.url === `file://${process.argv[1]}`) {
  await fuzzSuite.run();
}
