/**
 * Test-only references for the exact derivatives of the curves: Richardson-extrapolated central
 * differences (Burden & Faires, Numerical Analysis, §4.2). The central difference
 * D(h) = (f(u + h) − f(u − h)) / 2h has error c₂h² + c₄h⁴ + …; combining D(h), D(h/2), … in a
 * Neville table removes one even power per level, so four levels leave O(h⁸) plus round-off
 * ≈ ε·|f|/h. Never used by src: the curves have closed-form derivatives.
 */
import type { Vec3 } from '../../../src/core/vector';

export function richardsonDerivative(
  f: (u: number) => Vec3,
  u: number,
  h = 1e-2,
  levels = 4,
): Vec3 {
  const table: Vec3[][] = [];
  for (let level = 0; level < levels; level++) {
    const step = h / 2 ** level;
    const plus = f(u + step);
    const minus = f(u - step);
    const row: Vec3[] = [
      [
        (plus[0] - minus[0]) / (2 * step),
        (plus[1] - minus[1]) / (2 * step),
        (plus[2] - minus[2]) / (2 * step),
      ],
    ];
    for (let j = 1; j <= level; j++) {
      const factor = 4 ** j;
      const finer = row[j - 1] as Vec3;
      const coarser = (table[level - 1] as Vec3[])[j - 1] as Vec3;
      row.push([
        (factor * finer[0] - coarser[0]) / (factor - 1),
        (factor * finer[1] - coarser[1]) / (factor - 1),
        (factor * finer[2] - coarser[2]) / (factor - 1),
      ]);
    }
    table.push(row);
  }
  return (table[levels - 1] as Vec3[])[levels - 1] as Vec3;
}

/** Largest |aᵢ − bᵢ| relative to max(1, |b|∞): the measure for comparing against references. */
export function relativeDifference(a: Vec3, b: Vec3): number {
  const scale = Math.max(1, Math.abs(b[0]), Math.abs(b[1]), Math.abs(b[2]));
  return Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2])) / scale;
}

/** n values strictly inside (a, b), evenly spread, for sampling away from breakpoints. */
export function interiorSamples(a: number, b: number, n: number): number[] {
  return Array.from({ length: n }, (_, i) => a + ((b - a) * (i + 0.5)) / n);
}
