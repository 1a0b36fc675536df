/**
 * Small dense matrices for the least-squares fits: row-major arrays of rows, m × n with m ≥ n in
 * the fits. Plain loops: the fits have at most a few hundred rows and a few dozen columns.
 * @internal
 */

export type Matrix = readonly (readonly number[])[];

/** AᵀA (n × n, symmetric) and AᵀB (n × c) in one pass over the rows. */
export function normalEquations(a: Matrix, b: Matrix): { gram: number[][]; right: number[][] } {
  const n = a[0]?.length ?? 0;
  const c = b[0]?.length ?? 0;
  const gram = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  const right = Array.from({ length: n }, () => new Array<number>(c).fill(0));
  a.forEach((row, r) => {
    for (let i = 0; i < n; i++) {
      const ai = row[i]!;
      if (ai === 0) continue;
      for (let j = i; j < n; j++) gram[i]![j]! += ai * row[j]!;
      for (let k = 0; k < c; k++) right[i]![k]! += ai * b[r]![k]!;
    }
  });
  for (let i = 0; i < n; i++) for (let j = 0; j < i; j++) gram[i]![j] = gram[j]![i]!;
  return { gram, right };
}

/** A·X for A m × n, X n × c. */
export function multiply(a: Matrix, x: Matrix): number[][] {
  const c = x[0]?.length ?? 0;
  return a.map((row) => {
    const out = new Array<number>(c).fill(0);
    row.forEach((value, j) => {
      if (value === 0) return;
      for (let k = 0; k < c; k++) out[k]! += value * x[j]![k]!;
    });
    return out;
  });
}
