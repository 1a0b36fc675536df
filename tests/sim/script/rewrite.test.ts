import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { analyzeScript, rewriteStatementTiming } from '../../../src/sim/script';

const prelude = 'actor A is object "Ball"\nlet gap = 2\n';

/** Rewrite statement `index` and check: the new times, and the text outside the statement unchanged. */
function check(
  source: string,
  index: number,
  start: number,
  end: number,
  laterMayFail = false,
): string {
  const before = analyzeScript(source);
  const result = rewriteStatementTiming(source, index, start, end);
  if (!result.ok) throw new Error(result.reason);
  const after = analyzeScript(result.source);
  if (laterMayFail) {
    // A drag may push a later statement before frame 0 (with previous − 1): its error, not ours.
    for (const d of after.diagnostics) expect(d.from).toBeGreaterThan(after.statements[index]!.to);
  } else {
    expect(after.ok).toBe(true);
  }
  const statement = after.statements[index]!;
  expect(statement.start).toBeCloseTo(start, 6);
  expect(statement.end).toBeCloseTo(end, 6);
  const old = before.statements[index]!;
  expect(result.source.slice(0, old.from)).toBe(source.slice(0, old.from));
  expect(result.source.slice(statement.to)).toBe(source.slice(old.to));
  return result.source.slice(statement.from, statement.to);
}

describe('rewriteStatementTiming', () => {
  it('rewrites from … to', () => {
    expect(check(prelude + 'A: follow curve 1 from 0 to 80 ease sine\n', 0, 10, 70)).toBe(
      'A: follow curve 1 from 10 to 70 ease sine',
    );
  });

  it('rewrites an absolute position and its duration', () => {
    expect(
      check(prelude + 'A: wait for 5\nA: turn to (0, 90, 0) at 20 for 10 slerp', 1, 25, 45),
    ).toBe('A: turn to (0, 90, 0) at 25 for 20 slerp');
  });

  it('keeps relative positions relative: += moves its offset, and flips to -= when it goes negative', () => {
    const source = prelude + 'A: wait for 10\nA: wait at += 5 for 2\nA: wait for 1';
    expect(check(source, 1, 18, 20)).toBe('A: wait at += 8 for 2');
    expect(check(source, 1, 7, 9)).toBe('A: wait at -= 3 for 2');
  });

  it('moves with previous / after previous offsets, a named offset included', () => {
    const source =
      prelude + 'A: wait for 10\nA: wait with previous + gap for 3\nA: wait after previous for 1';
    expect(check(source, 1, 4, 7)).toBe('A: wait with previous + 4 for 3');
    // with previous + gap: 0 + 2 → [2, 5]; after previous → [5, 6].
    expect(check(source, 2, 7, 8)).toBe('A: wait after previous + 2 for 1');
  });

  it('rewrites by F and gives a timing to a statement that had none', () => {
    expect(check(prelude + 'A: wait for 4\nA: turn to (0, 1, 0) by 40 squad', 1, 4, 50)).toBe(
      'A: turn to (0, 1, 0) by 50 squad',
    );
    expect(check(prelude + 'A: turn to (0, 1, 0) slerp', 0, 12, 30)).toBe(
      'A: turn to (0, 1, 0) from 12 to 30 slerp',
    );
    expect(check(prelude + 'A: wait at 3', 0, 3, 9)).toBe('A: wait at 3 for 6');
  });

  it('rewrites the cruise of accelerate … decelerate', () => {
    expect(
      check(
        prelude +
          'A { follow curve 1 from 0 to 60\n accelerate until 20, cruise, decelerate from 35 }',
        1,
        15,
        40,
      ),
    ).toBe('accelerate until 15, cruise, decelerate from 40');
  });

  it('refuses an index out of range, times that end before they start, and a script with errors', () => {
    expect(rewriteStatementTiming(prelude + 'A: wait for 1', 3, 0, 1).ok).toBe(false);
    expect(rewriteStatementTiming(prelude + 'A: wait for 1', 0, 5, 1).ok).toBe(false);
    expect(rewriteStatementTiming('A: wait for (', 0, 0, 1).ok).toBe(false);
    expect(rewriteStatementTiming(prelude + 'A: wait for 1', 0, NaN, 1).ok).toBe(false);
  });

  it('gives the new times for random drags of random statements of a storyboard', () => {
    const source =
      prelude +
      `A: wait for 10
       A: wait at += 5 for 2
       parallel { A: wait for 3
                  A: wait with previous - 1 for 7 }
       label mark at 50
       A: wait at mark + 2 for 3
       A: wait after previous - 1 for 1
       A: turn to (0, 90, 0) at mark + 20 slerp`;
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 6 }),
        fc.integer({ min: 0, max: 200 }),
        fc.integer({ min: 0, max: 50 }),
        (index, start, length) => {
          check(source, index, start, start + length, true);
        },
      ),
      { numRuns: 100 },
    );
  });
});
