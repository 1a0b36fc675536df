/**
 * The adaptive build of the arc-length table (method in ../parametrization.ts): cells cut at the
 * breakpoints and refined where the speed model's error estimate exceeds the tolerance, split at
 * cusps, stationary pieces skipped; each accepted cell written into one array of doubles in the
 * layout of cell-model.ts.
 */
import type { BezierCurve } from '../../curves/bezier';
import type { Curve } from '../../curves/curve';
import { RELATIVE_SPEED_ZERO } from '../../tolerance';
import {
  CELL_END as IMPORTED_CELL_END,
  CELL_INVERSE_LENGTH as IMPORTED_CELL_INVERSE_LENGTH,
  CELL_KIND as IMPORTED_CELL_KIND,
  CELL_LENGTH as IMPORTED_CELL_LENGTH,
  CELL_MIDPOINT as IMPORTED_CELL_MIDPOINT,
  CELL_NEWTON_STEPS as IMPORTED_CELL_NEWTON_STEPS,
  CELL_NOISE as IMPORTED_CELL_NOISE,
  CELL_RADIUS as IMPORTED_CELL_RADIUS,
  CELL_S as IMPORTED_CELL_S,
  CELL_START as IMPORTED_CELL_START,
  CUSP_AT_BOTH as IMPORTED_CUSP_AT_BOTH,
  CUSP_AT_END as IMPORTED_CUSP_AT_END,
  CUSP_AT_START as IMPORTED_CUSP_AT_START,
  DATA as IMPORTED_DATA,
  DEGREE as IMPORTED_DEGREE,
  GAUSS as IMPORTED_GAUSS,
  GAUSS_WEIGHTS as IMPORTED_GAUSS_WEIGHTS,
  ITERATE as IMPORTED_ITERATE,
  NODE_COUNT as IMPORTED_NODE_COUNT,
  NODES as IMPORTED_NODES,
  REGULAR as IMPORTED_REGULAR,
  zeros,
} from './cell-model';
import { cuspPlausible, locateCellCusp } from './cusps';
import { appendFirstGuess } from './first-guess';
import { hodographOf, type Hodograph } from './hodograph';
import {
  END_PIN as IMPORTED_END_PIN,
  ESTIMATE_ROWS as IMPORTED_ESTIMATE_ROWS,
  EVEN_SIZE as IMPORTED_EVEN_SIZE,
  MODEL_FROM as IMPORTED_MODEL_FROM,
  MODEL_SPLIT as IMPORTED_MODEL_SPLIT,
  MODEL_TO as IMPORTED_MODEL_TO,
  ODD_SIZE as IMPORTED_ODD_SIZE,
  PAIRS as IMPORTED_PAIRS,
} from './speed-model';

/**
 * A failing cell whose end speeds differ by more than this factor is cut unequally: speed falling
 * towards one end (a sharp turn, a near-cusp) puts the difficulty there, and equal parts would
 * refine the smooth side too.
 */
const LEAN_RATIO = 4;

// Module-local copies of the layout and model constants: V8 reads an imported binding through
// its module cell on every use, a local const it folds (measured: 10–30 % of a build).
const CELL_END = IMPORTED_CELL_END;
const CELL_INVERSE_LENGTH = IMPORTED_CELL_INVERSE_LENGTH;
const CELL_KIND = IMPORTED_CELL_KIND;
const CELL_LENGTH = IMPORTED_CELL_LENGTH;
const CELL_MIDPOINT = IMPORTED_CELL_MIDPOINT;
const CELL_NEWTON_STEPS = IMPORTED_CELL_NEWTON_STEPS;
const CELL_NOISE = IMPORTED_CELL_NOISE;
const CELL_RADIUS = IMPORTED_CELL_RADIUS;
const CELL_S = IMPORTED_CELL_S;
const CELL_START = IMPORTED_CELL_START;
const CUSP_AT_BOTH = IMPORTED_CUSP_AT_BOTH;
const CUSP_AT_END = IMPORTED_CUSP_AT_END;
const CUSP_AT_START = IMPORTED_CUSP_AT_START;
const DATA = IMPORTED_DATA;
const DEGREE = IMPORTED_DEGREE;
const GAUSS = IMPORTED_GAUSS;
const GAUSS_WEIGHTS = IMPORTED_GAUSS_WEIGHTS;
const ITERATE = IMPORTED_ITERATE;
const NODE_COUNT = IMPORTED_NODE_COUNT;
const NODES = IMPORTED_NODES;
const REGULAR = IMPORTED_REGULAR;
const END_PIN = IMPORTED_END_PIN;
const ESTIMATE_ROWS = IMPORTED_ESTIMATE_ROWS;
const EVEN_SIZE = IMPORTED_EVEN_SIZE;
const MODEL_FROM = IMPORTED_MODEL_FROM;
const MODEL_SPLIT = IMPORTED_MODEL_SPLIT;
const MODEL_TO = IMPORTED_MODEL_TO;
const ODD_SIZE = IMPORTED_ODD_SIZE;
const PAIRS = IMPORTED_PAIRS;
/** Where such a cell is cut: this fraction of its width from its slow end. */
const LEAN_SPLIT = 1 / 3;
/** Cells per piece between breakpoints to start from (a smooth cubic needs about 4). */
const INITIAL_CELLS = 4;
/**
 * The same for a quadratic Bézier: its speed √(c₀ + c₁u + c₂u²) turns in one place, where the
 * degree-10 model needs cells of about ⅙ (4 equal cells fail there and are split, at the price of
 * the failed fits: measured 63 evaluations and 8 fits against 49 and 6).
 */
const QUADRATIC_INITIAL_CELLS = 6;
/** A cell is accepted when the estimate is at most this many times the tolerance. */
const ACCEPT_FACTOR = 3;
/**
 * A hard budget for one build, so that no curve can make the refinement run away (it has only
 * been reached by curves whose speed vanishes to rounding without a clean cusp); past it cells
 * are kept as they are and the error bound is not guaranteed there.
 */
const MAX_BUILD_EVALUATIONS = 20_000;
/** Most equal parts a failing cell is split into (more wastes tests near a local feature). */
const MAX_PARTS = 4;
/** Order in h of the estimate (the values-only model's error), used to predict the split. */
const ESTIMATE_ORDER = NODE_COUNT + 2;
/**
 * A failing cell is split into n parts when its estimate over the threshold is at most
 * PART_LIMITS[n − 2] (n = 2, 3; beyond: MAX_PARTS): parts of width h/n bring it down by
 * n^ESTIMATE_ORDER, with a 1.25 margin on n.
 */
const PART_LIMITS = [2, 3].map((n) => (n / 1.25) ** ESTIMATE_ORDER);

// Build scratch, shared: a build runs to completion without re-entering itself. Plain arrays of
// doubles throughout, so the polynomial helpers see one element kind (typed arrays and arrays
// mixed would make them polymorphic).
let PIECE_SCRATCH = zeros(16 * NODE_COUNT);
/** Node speeds per subdivision depth: a cell's samples live until its refine returns. */
const SPEEDS_AT_DEPTH: number[][] = [];
/** The data of the cell being fitted, split by parity (see EVEN_SIZE). */
const V_SCRATCH = zeros(DATA);
/** S and its first three derivatives (in t) at t = −1, then at t = 1. */
const END_SCRATCH = zeros(8);

export interface Node {
  readonly u: number;
  readonly speed: number;
  /** P′ · P″ = |P′| d|P′|/du. */
  readonly rate: number;
  /** |P″|, the one-sided speed slope at a cusp. */
  readonly bend: number;
}

/** The one-sided node at u: at a breakpoint a cell's end takes the derivative from the left. */
function nodeAt(curve: Curve, u: number, fromLeft: boolean, width: number): Node {
  // Piecewise curves return the derivative of the segment that starts at a breakpoint. For the
  // left limit evaluate a hair inside (δ = 2⁻³⁶ of the cell) and step back with P″: error O(δ²).
  const delta = fromLeft ? width * 1.4551915228366852e-11 : 0;
  const d1 = curve.firstDerivative(u - delta);
  const d2 = curve.secondDerivative(u - delta);
  const x = d1[0] + delta * d2[0];
  const y = d1[1] + delta * d2[1];
  const z = d1[2] + delta * d2[2];
  return {
    u,
    speed: Math.sqrt(x * x + y * y + z * z),
    rate: x * d2[0] + y * d2[1] + z * d2[2],
    bend: Math.sqrt(d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2]),
  };
}

/** The accepted cells of `curve` (layout: cell-model.ts) and the evaluations spent. */
export function buildCells(
  curve: Curve,
  tolerance: number,
  maxDepth: number,
): {
  readonly cells: number[];
  readonly firstDerivatives: number;
  readonly secondDerivatives: number;
} {
  const builder = new Builder(curve, tolerance, maxDepth);
  builder.run();
  return builder;
}

/**
 * The adaptive build. A class rather than closures: its methods exist once, so a build allocates
 * only its data (this matters: three.js builds its table in a few microseconds).
 */
class Builder {
  firstDerivatives = 0;
  secondDerivatives = 0;
  zeroSpeed = 0;
  // Accepted cells in order of u, CELL_STRIDE numbers each (layout: cell-model.ts).
  /**
   * The accepted cells, then (appended by CellTable) the start lengths and the index. A plain
   * array of doubles: V8 allocates it on the JS heap, where a Float64Array of this size would
   * need an off-heap backing store (measured: a fifth of a build).
   */
  readonly cells: number[] = [];

  constructor(
    private readonly curve: Curve,
    private readonly tolerance: number,
    private readonly maxDepth: number,
  ) {
    this.threshold = ACCEPT_FACTOR * tolerance;
    this.hodograph = hodographOf(curve);
  }

  /** P′ from the curve's own coefficients where it has the form (hodograph.ts), else null. */
  private readonly hodograph: Hodograph | null;

  /** The Gauss sum Σ wᵢ f(xᵢ) of the cell `fit` last saw (its length over r). */
  private gaussSum = 0;

  /** The largest accepted estimate (see the file comment). */
  private readonly threshold: number;

  run(): void {
    // First pass: every piece between breakpoints cut into INITIAL_CELLS equal cells (half as
    // many for piecewise curves), their boundary nodes taken and the cells sampled: the Gauss
    // lengths set the speed scale. A cell whose end nodes point to a cusp inside is not sampled
    // whole (it is cut at the cusp first; its trapezoid length stands in for the scale).
    const breakpoints = this.curve.breakpoints;
    const pieceCount = breakpoints.length - 1;
    const perPiece =
      pieceCount > 1
        ? INITIAL_CELLS / 2
        : (this.curve as Partial<BezierCurve>).degree === 2
          ? QUADRATIC_INITIAL_CELLS
          : INITIAL_CELLS;
    const count = Math.max(pieceCount, 0) * perPiece;
    if (PIECE_SCRATCH.length < NODE_COUNT * count) {
      PIECE_SCRATCH = zeros(2 * NODE_COUNT * count);
    }
    const nodes: Node[] = [];
    let estimate = 0;
    for (let i = 0; i < pieceCount; i++) {
      const a = breakpoints[i] as number;
      const b = breakpoints[i + 1] as number;
      if (!(b > a)) continue;
      let start = this.node(a, false, 0);
      nodes.push(start);
      for (let k = 0; k < perPiece; k++) {
        const end =
          k + 1 === perPiece
            ? this.node(b, true, (b - a) / perPiece)
            : this.node(a + ((b - a) * (k + 1)) / perPiece, false, 0);
        nodes.push(end);
        const from = NODE_COUNT * (i * perPiece + k);
        if (cuspPlausible(start, end)) {
          estimate += 0.5 * (end.u - start.u) * (start.speed + end.speed);
          // Not sampled: marked as moving for `stationary`.
          for (let j = 0; j < NODE_COUNT; j++) PIECE_SCRATCH[from + j] = Infinity;
        } else {
          estimate += this.sample(start.u, end.u, PIECE_SCRATCH, from);
        }
        start = end;
      }
    }
    this.zeroSpeed = RELATIVE_SPEED_ZERO * estimate;
    let n = 0;
    for (let i = 0; i < pieceCount; i++) {
      const a = breakpoints[i] as number;
      const b = breakpoints[i + 1] as number;
      if (!(b > a)) continue;
      if (this.stationary(nodes, n, i * perPiece, perPiece)) {
        // No length to map: no cell, so s(u) stands still across it and u(s) steps over it.
        n += perPiece + 1;
        continue;
      }
      for (let k = 0; k < perPiece; k++) {
        const start = nodes[n] as Node;
        const end = nodes[n + 1] as Node;
        n++;
        const speeds = this.speeds(0);
        if (cuspPlausible(start, end)) {
          const cusp = this.locateSpeedMinimum(start, end);
          if (cusp !== null) {
            this.splitAt(start, end, cusp, 0);
          } else {
            this.sample(start.u, end.u, speeds);
            this.refine(start, end, 0, true);
          }
          continue;
        }
        const from = NODE_COUNT * (i * perPiece + k);
        for (let j = 0; j < NODE_COUNT; j++) speeds[j] = PIECE_SCRATCH[from + j] as number;
        this.refine(start, end, 0, false);
      }
      n++;
    }
  }

  /**
   * Whether the piece whose first-pass cells start at nodes[n] and PIECE_SCRATCH cell `cell` stands
   * still: |P′| ≤ zeroSpeed at every boundary node and every sampled Gauss node of its cells
   * (4 · 7 + 5 or 2 · 7 + 3 points; a stationary piece has P′ · P″ = 0, never looks like a cusp
   * and is sampled whole). |P′|² of a polynomial piece of degree ≤ 8 vanishing at that many
   * points is ≡ 0. A moving piece taken for stationary (speed ≲ 1e-12 · L at every sample, or a
   * curve not polynomial) loses its own length, of order zeroSpeed · (its width).
   */
  private stationary(nodes: readonly Node[], n: number, cell: number, cells: number): boolean {
    const zero = this.zeroSpeed;
    for (let k = 0; k <= cells; k++) if ((nodes[n + k] as Node).speed > zero) return false;
    for (let j = NODE_COUNT * cell, end = NODE_COUNT * (cell + cells); j < end; j++) {
      if ((PIECE_SCRATCH[j] as number) > zero) return false;
    }
    return true;
  }

  /** Cut [a, b] at the cusp u = c and refine both sides (at `depth` + 1). */
  private splitAt(a: Node, b: Node, c: number, depth: number): void {
    const middle = this.node(c, false, 0);
    this.sample(a.u, middle.u, this.speeds(depth + 1));
    this.refine(a, middle, depth + 1, true);
    this.sample(middle.u, b.u, this.speeds(depth + 1));
    this.refine(middle, b, depth + 1, true);
  }

  private speeds(depth: number): number[] {
    let buffer = SPEEDS_AT_DEPTH[depth];
    if (buffer === undefined) {
      buffer = zeros(NODE_COUNT);
      SPEEDS_AT_DEPTH[depth] = buffer;
    }
    return buffer;
  }

  private node(u: number, fromLeft: boolean, width: number): Node {
    this.firstDerivatives += 1;
    this.secondDerivatives += 1;
    const hodograph = this.hodograph;
    return hodograph !== null
      ? hodograph.node(u, fromLeft)
      : nodeAt(this.curve, u, fromLeft, width);
  }

  /** The Gauss node speeds of [a, b] into `out`; returns the Gauss length. */
  private sample(a: number, b: number, out: number[], offset = 0): number {
    const middle = 0.5 * (a + b);
    const radius = 0.5 * (b - a);
    const weights = GAUSS.weights;
    let sum = 0;
    const hodograph = this.hodograph;
    if (hodograph !== null) {
      for (let i = 0; i < NODE_COUNT; i++) {
        const v = hodograph.speed(middle + radius * (NODES[i] as number));
        out[offset + i] = v;
        sum += (weights[i] as number) * v;
      }
    } else {
      for (let i = 0; i < NODE_COUNT; i++) {
        const d = this.curve.firstDerivative(middle + radius * (NODES[i] as number));
        const v = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        out[offset + i] = v;
        sum += (weights[i] as number) * v;
      }
    }
    this.firstDerivatives += NODE_COUNT;
    return radius * sum;
  }

  /** Fills v (the data of [a, b] split by parity) into V_SCRATCH; returns the u-error estimate. */
  private fit(a: Node, b: Node, speeds: number[]): number {
    const v = V_SCRATCH;
    const zeroSpeed = this.zeroSpeed;
    const radius = 0.5 * (b.u - a.u);
    const startSlope = radius * (a.speed > zeroSpeed ? a.rate / a.speed : a.bend);
    const endSlope = radius * (b.speed > zeroSpeed ? b.rate / b.speed : -b.bend);
    v[0] = a.speed + b.speed;
    v[1] = startSlope - endSlope;
    v[EVEN_SIZE] = b.speed - a.speed;
    v[EVEN_SIZE + 1] = endSlope + startSlope;
    for (let i = 0; i < PAIRS; i++) {
      const low = speeds[i] as number;
      const high = speeds[NODE_COUNT - 1 - i] as number;
      v[2 + i] = low + high;
      v[EVEN_SIZE + 2 + i] = high - low;
    }
    v[EVEN_SIZE - 1] = speeds[PAIRS] as number;
    const end = END_SCRATCH;
    end[1] = a.speed;
    end[2] = startSlope;
    end[5] = b.speed;
    end[6] = endSlope;
    // The gap·r (a length) at t = −½, 0, ½, over the model's speed there (so in u).
    const rows = ESTIMATE_ROWS;
    let gapEven = 0;
    let stepEven = 0;
    let speedZero = 0;
    let speedEven = 0;
    for (let j = 0; j < EVEN_SIZE; j++) {
      const x = v[j] as number;
      gapEven += (rows[j] as number) * x;
      stepEven += (rows[EVEN_SIZE + j] as number) * x;
      speedZero += (rows[2 * EVEN_SIZE + j] as number) * x;
      speedEven += (rows[3 * EVEN_SIZE + j] as number) * x;
    }
    let gapOdd = 0;
    let stepOdd = 0;
    let speedOdd = 0;
    for (let j = 0, o = 4 * EVEN_SIZE; j < ODD_SIZE; j++) {
      const x = v[EVEN_SIZE + j] as number;
      gapOdd += (rows[o + j] as number) * x;
      stepOdd += (rows[o + ODD_SIZE + j] as number) * x;
      speedOdd += (rows[o + 2 * ODD_SIZE + j] as number) * x;
    }
    const gapZero = gapEven + gapOdd;
    const gapPlus = gapZero + stepEven + stepOdd;
    const gapMinus = gapZero - stepEven + stepOdd;
    const speedPlus = speedEven + speedOdd;
    const speedMinus = speedEven - speedOdd;
    let gauss = (GAUSS_WEIGHTS[PAIRS] as number) * (v[EVEN_SIZE - 1] as number);
    for (let i = 0; i < PAIRS; i++) gauss += (GAUSS_WEIGHTS[i] as number) * (v[2 + i] as number);
    this.gaussSum = gauss;
    const r = Math.abs(radius);
    let error = speedZero > zeroSpeed ? Math.abs(gapZero * r) / speedZero : Infinity;
    const plus = speedPlus > zeroSpeed ? Math.abs(gapPlus * r) / speedPlus : Infinity;
    const minus = speedMinus > zeroSpeed ? Math.abs(gapMinus * r) / speedMinus : Infinity;
    if (!(plus <= error)) error = plus;
    if (!(minus <= error)) error = minus;
    return error;
  }

  /**
   * Store [a, b] as a cell, unless (without `force`) its first guess is too rough for a few
   * Newton steps: then false, and the caller splits it (smaller cells have better guesses).
   */
  private accept(a: Node, b: Node, force: boolean): boolean {
    const zeroSpeed = this.zeroSpeed;
    const radius = 0.5 * (b.u - a.u);
    const v = V_SCRATCH;
    // ∫₋₁¹ S′ = S(1): the model is of degree < 2·NODE_COUNT and interpolates the node speeds, so
    // its integral is exactly the Gauss sum, which (positive weights) rounds better than ΣSₖ.
    const total = this.gaussSum;
    const length = radius * total;
    if (!(length > 0)) return true; // a stationary piece has no arc length to map
    // The cell is written in place (header, S, guess; kind and steps filled in below) and cut
    // off again if it is refused.
    const cells = this.cells;
    const o = cells.length;
    cells.push(0, 0, 0, 0, 0, 0, 0, 0, 0, 0); // the CELL_HEADER numbers, each set by name below
    cells[o + CELL_START] = a.u;
    cells[o + CELL_END] = b.u;
    cells[o + CELL_LENGTH] = length;
    cells[o + CELL_INVERSE_LENGTH] = 1 / length;
    cells[o + CELL_MIDPOINT] = 0.5 * (a.u + b.u);
    cells[o + CELL_RADIUS] = radius;
    let magnitude = 0;
    for (let k = 0; k <= DEGREE; k++) {
      let c = 0;
      const row = k * DATA;
      for (let j = MODEL_FROM[k] as number, to = MODEL_TO[k] as number; j < to; j++) {
        c += (MODEL_SPLIT[row + j] as number) * (v[j] as number);
      }
      cells.push(c);
    }
    // Pin the ends exactly: S(−1) = 0 and S(1) = the Gauss sum (the matrix product leaves both off
    // by its rounding, ~1e-14 relative, which at a cusp, where S′ → 0 too, would send a Newton
    // step anywhere). ((1 + t)/2)¹¹ carries the second fix: 0 with ten derivatives at −1, 1 at 1.
    let atStart = 0;
    let atEnd = 0;
    for (let k = 0; k <= DEGREE; k++) {
      const c = cells[o + CELL_S + k] as number;
      atStart += k % 2 === 0 ? c : -c;
      atEnd += c;
    }
    const gap = total - (atEnd - atStart);
    cells[o + CELL_S] = (cells[o + CELL_S] as number) - atStart;
    for (let k = 0; k <= DEGREE; k++) {
      const c = (cells[o + CELL_S + k] as number) + gap * (END_PIN[k] as number);
      cells[o + CELL_S + k] = c;
      magnitude += Math.abs(c);
    }
    cells[o + CELL_NOISE] = 16 * Number.EPSILON * magnitude;
    const startCusp = !(a.speed > zeroSpeed);
    const endCusp = !(b.speed > zeroSpeed);
    let kind = startCusp
      ? endCusp
        ? CUSP_AT_BOTH
        : CUSP_AT_START
      : endCusp
        ? CUSP_AT_END
        : REGULAR;
    const steps = appendFirstGuess(cells, o, kind, v, END_SCRATCH, total, this.tolerance);
    if (kind === REGULAR && steps < 0) kind = ITERATE;
    if (
      !force &&
      (kind === ITERATE || ((kind === CUSP_AT_START || kind === CUSP_AT_END) && steps < 0))
    ) {
      cells.length = o;
      return false;
    }
    cells[o + CELL_KIND] = kind;
    cells[o + CELL_NEWTON_STEPS] = steps;
    return true;
  }

  /** Fit [a, b] from the samples in `speeds(depth)`; accept it or split it and recurse. */
  private refine(a: Node, b: Node, depth: number, searched: boolean): void {
    const error = this.fit(a, b, this.speeds(depth));
    if (
      error <= this.threshold ||
      depth >= this.maxDepth ||
      this.firstDerivatives >= MAX_BUILD_EVALUATIONS
    ) {
      const force = depth >= this.maxDepth || this.firstDerivatives >= MAX_BUILD_EVALUATIONS;
      if (this.accept(a, b, force)) return;
    }
    if (!searched && cuspPlausible(a, b)) {
      const cusp = this.locateSpeedMinimum(a, b);
      if (cusp !== null) {
        this.splitAt(a, b, cusp, depth);
        return;
      }
    }
    // Speed falling steeply to one end: cut a third off that end (graded towards it, like a
    // geometric mesh), where equal parts would also refine the smooth side.
    const slowStart = a.speed * LEAN_RATIO < b.speed;
    if (slowStart || b.speed * LEAN_RATIO < a.speed) {
      const split = slowStart ? a.u + LEAN_SPLIT * (b.u - a.u) : b.u - LEAN_SPLIT * (b.u - a.u);
      const c = this.node(split, false, 0);
      this.sample(a.u, c.u, this.speeds(depth + 1));
      this.refine(a, c, depth + 1, searched);
      this.sample(c.u, b.u, this.speeds(depth + 1));
      this.refine(c, b, depth + 1, searched);
      return;
    }
    // The estimate shrinks like h^ESTIMATE_ORDER: split into as many parts as that predicts.
    const excess = error / this.threshold;
    const parts =
      excess <= (PART_LIMITS[0] as number)
        ? 2
        : excess <= (PART_LIMITS[1] as number)
          ? 3
          : excess < Infinity
            ? MAX_PARTS
            : 2;
    let start = a;
    for (let k = 1; k <= parts; k++) {
      const end = k === parts ? b : this.node(a.u + ((b.u - a.u) * k) / parts, false, 0);
      this.sample(start.u, end.u, this.speeds(depth + 1));
      this.refine(start, end, depth + 1, searched);
      start = end;
    }
  }

  /** Where |P′| reaches ~0 inside (a, b), or null (cusps.ts), counting its evaluations. */
  private locateSpeedMinimum(a: Node, b: Node): number | null {
    return locateCellCusp(this.curve, a, b, this.zeroSpeed, this);
  }
}
