/**
 * The built arc-length table and its queries (method in ../parametrization.ts): s(u) by one
 * evaluation of the cell's S, u(s) by a uniform index, the cell's first guess and its fixed
 * Newton steps (or, next to a cusp, the bracketed solve of cusps.ts).
 */
import type { Curve } from '../../curves/curve';
import { requireFinite } from '../../errors';
import type { ArcLength, Parameter } from '../../units';
import type { Vec3 } from '../../vector';
import type { Evaluations } from '../method-result';
import type { ArcLengthParametrization } from '../parametrization';
import {
  CELL_END as IMPORTED_CELL_END,
  CELL_GUESS as IMPORTED_CELL_GUESS,
  CELL_INVERSE_LENGTH as IMPORTED_CELL_INVERSE_LENGTH,
  CELL_KIND as IMPORTED_CELL_KIND,
  CELL_LENGTH as IMPORTED_CELL_LENGTH,
  CELL_MIDPOINT as IMPORTED_CELL_MIDPOINT,
  CELL_NEWTON_STEPS as IMPORTED_CELL_NEWTON_STEPS,
  CELL_NOISE as IMPORTED_CELL_NOISE,
  CELL_RADIUS as IMPORTED_CELL_RADIUS,
  CELL_S as IMPORTED_CELL_S,
  CELL_START as IMPORTED_CELL_START,
  CELL_START_LENGTH as IMPORTED_CELL_START_LENGTH,
  CELL_STRIDE as IMPORTED_CELL_STRIDE,
  CUSP_AT_END as IMPORTED_CUSP_AT_END,
  CUSP_AT_START as IMPORTED_CUSP_AT_START,
  ITERATE as IMPORTED_ITERATE,
  REGULAR as IMPORTED_REGULAR,
  evaluateGuess,
  evaluateS,
  newtonStep,
} from './cell-model';
import { solveNearCusp } from './cusps';
import { cuspGuess } from './first-guess';

// Module-local copies of the layout and model constants: V8 reads an imported binding through
// its module cell on every use, a local const it folds (measured: 10–30 % of a build).
const CELL_END = IMPORTED_CELL_END;
const CELL_GUESS = IMPORTED_CELL_GUESS;
const CELL_INVERSE_LENGTH = IMPORTED_CELL_INVERSE_LENGTH;
const CELL_KIND = IMPORTED_CELL_KIND;
const CELL_LENGTH = IMPORTED_CELL_LENGTH;
const CELL_MIDPOINT = IMPORTED_CELL_MIDPOINT;
const CELL_NEWTON_STEPS = IMPORTED_CELL_NEWTON_STEPS;
const CELL_NOISE = IMPORTED_CELL_NOISE;
const CELL_RADIUS = IMPORTED_CELL_RADIUS;
const CELL_S = IMPORTED_CELL_S;
const CELL_START = IMPORTED_CELL_START;
const CELL_START_LENGTH = IMPORTED_CELL_START_LENGTH;
const CELL_STRIDE = IMPORTED_CELL_STRIDE;
const CUSP_AT_END = IMPORTED_CUSP_AT_END;
const CUSP_AT_START = IMPORTED_CUSP_AT_START;
const ITERATE = IMPORTED_ITERATE;
const REGULAR = IMPORTED_REGULAR;

/** Buckets of the uniform index over [0, L] per cell. */
const BUCKETS_PER_CELL = 4;

/**
 * The built table and its queries (see the file comment). Immutable once constructed. One
 * array of doubles holds it all: the cells (CELL_STRIDE numbers each, layout in Builder), then
 * the cell start lengths s₀ … s_count (s_count = L), then the uniform index (the cell of
 * s = k·L/B for k = 0 … B).
 */
export class CellTable implements ArcLengthParametrization {
  readonly length: ArcLength;
  readonly cells: number;
  readonly cuspCells: number;
  private readonly table: readonly number[];
  /** Where the start lengths begin in `table`. */
  private readonly starts: number;
  /** Where the index begins in `table`. */
  private readonly index: number;
  private readonly bucketScale: number;

  /** Takes the build's cells (`table`) and appends the start lengths and the index to them. */
  constructor(
    readonly curve: Curve,
    readonly tolerance: number,
    table: number[],
    readonly evaluations: Evaluations,
  ) {
    const count = table.length / CELL_STRIDE;
    // Uniform index over [0, L]: bucket k holds the cell containing s = k·L/B, so a query walks
    // at most a step or two forward from it. B = 4 × cells keeps the walk short for any spacing.
    const buckets = Math.max(1, BUCKETS_PER_CELL * count);
    const starts = count * CELL_STRIDE;
    const index = starts + count + 1;
    let cuspCells = 0;
    let total = 0;
    for (let i = 0; i < count; i++) {
      const o = i * CELL_STRIDE;
      table[o + CELL_START_LENGTH] = total;
      table.push(total);
      total += table[o + CELL_LENGTH] as number;
      if (table[o + CELL_KIND] !== REGULAR && table[o + CELL_KIND] !== ITERATE) cuspCells++;
    }
    table.push(total);
    for (let k = 0, i = 0; k <= buckets; k++) {
      const s = (k * total) / buckets;
      while (i < count - 1 && s >= (table[starts + i + 1] as number)) i++;
      table.push(i);
    }
    this.cells = count;
    this.length = total as ArcLength;
    this.cuspCells = cuspCells;
    this.table = table;
    this.starts = starts;
    this.index = index;
    this.bucketScale = total > 0 ? buckets / total : 0;
    Object.freeze(this);
  }

  arcLengthAt(u: Parameter): ArcLength {
    requireFinite(u, 'u');
    const { table, starts, cells: count } = this;
    if (count === 0) return 0 as ArcLength;
    const v = u < 0 ? 0 : u > 1 ? 1 : u;
    let lo = 0;
    let hi = count - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if ((table[mid * CELL_STRIDE + CELL_START] as number) <= v) lo = mid;
      else hi = mid - 1;
    }
    const o = lo * CELL_STRIDE;
    if (v >= (table[o + CELL_END] as number)) return table[starts + lo + 1] as ArcLength;
    if (v <= (table[o] as number)) return table[starts + lo] as ArcLength;
    const radius = table[o + CELL_RADIUS] as number;
    const t = (v - (table[o + CELL_MIDPOINT] as number)) / radius;
    // Clamped to the cell's own range, so rounding in S cannot step outside its neighbours'.
    const start = table[starts + lo] as number;
    const value = start + radius * evaluateS(table, o + CELL_S, t);
    const end = table[starts + lo + 1] as number;
    return (value < start ? start : value > end ? end : value) as ArcLength;
  }

  parameterAtArcLength(s: ArcLength): Parameter {
    return this.parameterAt(requireFinite(s, 's')) as Parameter;
  }

  pointAtArcLength(s: ArcLength): Vec3 {
    return this.curve.point(this.parameterAt(requireFinite(s, 's')));
  }

  private parameterAt(s: number): number {
    const total = this.length;
    if (!(total > 0)) return 0;
    const { table, starts } = this;
    const last = this.cells - 1;
    // The ends exactly: s ≤ 0 is the curve's first u, s ≥ L its last.
    if (!(s < total)) return table[(this.cells - 1) * CELL_STRIDE + CELL_END] as number;
    const x = s < 0 ? 0 : s;
    let i = (table[this.index + ((x * this.bucketScale) | 0)] as number) | 0;
    while (i < last && x >= (table[starts + i + 1] as number)) i++;
    const o = i * CELL_STRIDE;
    const offset = x - (table[o + CELL_START_LENGTH] as number);
    const sigma = offset * (table[o + CELL_INVERSE_LENGTH] as number);
    const radius = table[o + CELL_RADIUS] as number;
    const target = offset / radius; // solve S(t) = target
    const kind = table[o + CELL_KIND] as number;
    const noise = table[o + CELL_NOISE] as number;
    let t: number;
    if (kind === REGULAR) {
      t = evaluateGuess(table, o + CELL_GUESS, sigma);
      for (let step = table[o + CELL_NEWTON_STEPS] as number; step > 0; step--) {
        t = newtonStep(table, o + CELL_S, t, target, noise);
      }
      t = t < -1 ? -1 : t > 1 ? 1 : t;
    } else if (
      (kind === CUSP_AT_START || kind === CUSP_AT_END) &&
      table[o + CELL_NEWTON_STEPS]! >= 0
    ) {
      // Fixed Newton steps from the √σ guess, counted at build time like a regular cell's.
      t = cuspGuess(table, o + CELL_GUESS, sigma, kind === CUSP_AT_START);
      for (let step = table[o + CELL_NEWTON_STEPS] as number; step > 0; step--) {
        t = newtonStep(table, o + CELL_S, t, target, noise);
      }
      t = t < -1 ? -1 : t > 1 ? 1 : t;
    } else {
      t = solveNearCusp(table, o, kind, sigma, target);
    }
    // A cell whose model underflows (a curve of length ~1e-23: its S′ and residuals are
    // subnormal, and a Newton step divides 0 by 0) has no usable step: the bracketed solve, and
    // failing that the cell's linear guess, answer instead of NaN.
    if (t !== t) t = solveNearCusp(table, o, kind, sigma, target);
    if (t !== t) t = 2 * sigma - 1;
    return (table[o + CELL_MIDPOINT] as number) + radius * t;
  }
}
