/**
 * Timing helpers for the benchmarks. The machine may be shared, so absolute times are noisy:
 * the two sides of a comparison run interleaved, trial by trial, and each trial gives one ratio;
 * medians of those are what the tables report.
 */

export const median = (values: readonly number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.length >> 1;
  return sorted.length % 2 === 1
    ? (sorted[middle] as number)
    : 0.5 * ((sorted[middle - 1] as number) + (sorted[middle] as number));
};

/** Microseconds per call of `run(count)` (which performs `count` calls), one trial. */
export function timeCalls(run: (count: number) => void, count: number): number {
  const start = performance.now();
  run(count);
  return ((performance.now() - start) * 1000) / count;
}

export interface Comparison {
  /** Median microseconds per call of each side. */
  readonly ours: number;
  readonly theirs: number;
  /** Median over trials of ours / theirs. */
  readonly ratio: number;
}

/**
 * Interleaved comparison: `trials` rounds, each timing `count` calls of both sides (the order
 * alternates between rounds), after one untimed warm-up round.
 */
export function compare(
  ours: (count: number) => void,
  theirs: (count: number) => void,
  count: number,
  trials: number,
): Comparison {
  ours(count);
  theirs(count);
  const a: number[] = [];
  const b: number[] = [];
  const ratios: number[] = [];
  for (let trial = 0; trial < trials; trial++) {
    let x: number;
    let y: number;
    if (trial % 2 === 0) {
      x = timeCalls(ours, count);
      y = timeCalls(theirs, count);
    } else {
      y = timeCalls(theirs, count);
      x = timeCalls(ours, count);
    }
    a.push(x);
    b.push(y);
    ratios.push(x / y);
  }
  return { ours: median(a), theirs: median(b), ratio: median(ratios) };
}

/** A deterministic stream of numbers in [0, 1) (a 32-bit LCG), so every run queries alike. */
export function randomFractions(count: number, seed = 12345): Float64Array {
  const out = new Float64Array(count);
  let state = seed >>> 0;
  for (let i = 0; i < count; i++) {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    out[i] = state / 4294967296;
  }
  return out;
}

/** Keeps results alive so the JIT cannot drop the work being timed. */
export const sink = { value: 0 };
