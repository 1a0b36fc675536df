import { describe, expect, it } from 'vitest';
import { compileScript, type CompileResult } from '../../../src/sim/script';
import { createCamera } from '../../../src/sim/camera/edits';
import type { Scene } from '../../../src/sim/scene';
import { twoObjectScene } from './fixtures';

/** A deterministic stream in [0, 1) (32-bit LCG), so a failure names its case number. */
function random(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 4294967296;
  };
}

const TOKENS = [
  'actor',
  'Ball',
  'is',
  'object',
  '"Ball"',
  'camera',
  'shape',
  'follow',
  'curve',
  '1',
  '2',
  '"Loop"',
  'from',
  'to',
  'for',
  'by',
  'at',
  '+=',
  '-=',
  'with',
  'after',
  'previous',
  'ease',
  'sine',
  'linear',
  'css',
  '(',
  ')',
  ',',
  '{',
  '}',
  ':',
  ';',
  '=',
  '+',
  '-',
  '*',
  '/',
  '^',
  'accelerate',
  'until',
  'cruise',
  'decelerate',
  'smoothly',
  'turn',
  'face',
  'look',
  'along',
  'path',
  'morph',
  'wait',
  'trail',
  'on',
  'off',
  'orient',
  'every',
  'slerp',
  'squad',
  'label',
  'let',
  'x',
  'sequence',
  'parallel',
  'repeat',
  'times',
  'scene',
  'frames',
  'fps',
  't',
  's',
  'frame',
  'sin',
  'clamp',
  'lerp',
  '0',
  '0.5',
  '20',
  '80',
  '1e308',
  '1e-9',
  '999',
  '#c\n',
  '\n',
  '"',
  '\\',
  '@',
  'é',
];

const CORPUS = [
  'actor Ball is object "Ball"\nBall {\n  follow curve 1 from 0 to 80 ease sine\n  accelerate until 20, cruise, decelerate from 60\n}',
  'actor Ball is object "Ball"\nBall: turn to (0, 90, 0) from 10 to 40 slerp\nBall: turn to (0, 360 * t, 0) for 30 every 3',
  'scene 120 frames at 30 fps\nactor A is object "Ball"\nlet d = 12\nrepeat 3 { A: wait for d }\nlabel hit\nA: face (0, 0, 0) at hit + 2',
  'actor A is object "Ball"\nparallel at += 5 { A: trail on\n A: look along path with previous - 1 }\nsequence { A: wait for 4 }',
  'actor A is object "Ball"\nA: follow curve "Loop" from 5 to 95 ease = clamp(lerp(0, 1, t) ^ 2, 0, 1)\nA: turn to (s * 90, 0, sin(frame)) by 100',
  'actor A is object "Ball"\nactor C is camera "Main"\nC: look at A\nA: morph Star to Circle for 30\nA: orient by frenet',
];

/**
 * What is wrong with a result (null: nothing). Checked in plain code and asserted once per test:
 * an `expect` per diagnostic cost more than the compile itself (~1 ms a case).
 */
function problemOf(result: CompileResult, source: string): string | null {
  if (typeof result.ok !== 'boolean') return 'ok is not a boolean';
  for (const d of result.diagnostics) {
    if (!(Number.isInteger(d.line) && d.line >= 1)) return `line ${d.line}`;
    if (!(Number.isInteger(d.column) && d.column >= 1)) return `column ${d.column}`;
    if (!(d.from >= 0 && d.from <= source.length)) return `from ${d.from}`;
  }
  if (result.ok) {
    const json = JSON.stringify(result.scene);
    if (json.includes('null') && /NaN|Infinity/.test(json))
      return 'a non-finite number in the scene';
  }
  return null;
}

/** Compile every source; the failures, each with its case number and source. */
function fuzz(sources: Iterable<string>, scene: Scene): { failures: string[]; compiled: number } {
  const failures: string[] = [];
  let compiled = 0;
  let index = 0;
  for (const source of sources) {
    let problem: string | null;
    try {
      const result = compileScript(source, scene);
      if (result.ok) compiled++;
      problem = problemOf(result, source);
    } catch (error) {
      problem = `uncaught ${String(error)}`;
    }
    if (problem !== null) failures.push(`case ${index}: ${problem} in ${JSON.stringify(source)}`);
    index++;
  }
  return { failures, compiled };
}

function mutate(source: string, next: () => number): string {
  let text = source;
  const edits = 1 + Math.floor(next() * 4);
  for (let k = 0; k < edits; k++) {
    const at = Math.floor(next() * (text.length + 1));
    const length = Math.floor(next() * 8);
    const choice = next();
    if (choice < 0.3) text = text.slice(0, at) + text.slice(at + length);
    else if (choice < 0.6)
      text =
        text.slice(0, at) + ' ' + TOKENS[Math.floor(next() * TOKENS.length)] + ' ' + text.slice(at);
    else if (choice < 0.8)
      text = text.slice(0, at) + text.slice(at, at + length).repeat(2) + text.slice(at + length);
    else
      text =
        text.slice(0, at) + String.fromCharCode(32 + Math.floor(next() * 95)) + text.slice(at + 1);
  }
  return text;
}

describe('motion-script fuzz', () => {
  // With a camera named "Main", so camera actors are compiled too.
  const scene: Scene = {
    ...twoObjectScene(),
    cameras: [createCamera('curve-1', { id: 'camera-1', name: 'Main' })],
  };

  it(
    'compiles 5,000 random token scripts without an uncaught exception',
    { timeout: 60_000 },
    () => {
      const next = random(2026);
      function* sources() {
        for (let c = 0; c < 5000; c++) {
          const count = 1 + Math.floor(next() * 16);
          const parts: string[] = [];
          for (let i = 0; i < count; i++) parts.push(TOKENS[Math.floor(next() * TOKENS.length)]!);
          yield parts.join(next() < 0.5 ? ' ' : '\n');
        }
      }
      expect(fuzz(sources(), scene).failures).toEqual([]);
    },
  );

  it(
    'compiles 5,000 mutations of valid scripts without an uncaught exception',
    { timeout: 60_000 },
    () => {
      const next = random(1981);
      function* sources() {
        for (let c = 0; c < 5000; c++) yield mutate(CORPUS[c % CORPUS.length]!, next);
      }
      const { failures, compiled } = fuzz(sources(), scene);
      expect(failures).toEqual([]);
      // The mutations keep enough scripts valid that the compiler, not only the parser, is fuzzed.
      expect(compiled).toBeGreaterThan(100);
    },
  );

  it('compiles every corpus script (the fuzz starts from valid input)', () => {
    for (const source of CORPUS) {
      const result = compileScript(source, scene);
      expect(result.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    }
  });

  it(
    'stops deep nesting and huge inputs with an error, not a stack overflow',
    { timeout: 30_000 },
    () => {
      const deep =
        'actor A is object "Ball"\nA: wait for ' + '('.repeat(5000) + '1' + ')'.repeat(5000);
      const result = compileScript(deep, scene);
      expect(result.ok).toBe(false);
      const blocks = 'actor A is object "Ball"\n' + 'sequence { '.repeat(3000) + '}'.repeat(3000);
      expect(typeof compileScript(blocks, scene).ok).toBe('boolean');
      expect(compileScript('#'.repeat(200_000), scene).ok).toBe(false);
    },
  );
});
