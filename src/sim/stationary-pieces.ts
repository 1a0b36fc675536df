/**
 * The arc-length parametrization of a curve that may stand still on whole pieces: a polyline
 * through a repeated point, a Bézier piece of four equal points, every point at one place (a
 * curve of one point, or none). Such pieces occur in the editor all the time (a double click,
 * a point dragged onto its neighbour), and the core's table builder would subdivide a piece of
 * zero speed without end (its error estimate divides by the speed), so they are taken out here
 * before it runs.
 *
 * Method: each breakpoint piece [bᵢ, bᵢ₊₁] of the curve whose speed |P′| is at most
 * RELATIVE_SPEED_ZERO × (the curve's Gauss length) at seven inner points (the five
 * Gauss–Legendre nodes and the quarter points; not the ends, where a piecewise curve answers
 * with the neighbouring piece's derivative) is stationary. For the curves of the editor — polynomial pieces — a
 * stationary piece has P′ exactly 0 there, and a moving one cannot vanish at seven points of a
 * piece unless its degree is above 7 and the points are its roots. The moving pieces are joined
 * into one curve C on [0, 1] by a piecewise linear change of parameter u = φ(v) (slope W, the
 * total width of the moving pieces, so C′ = W P′ and C″ = W² P″ exactly), the core builds the
 * parametrization of C, and the answers are mapped back: u(s) = φ(v(s)), s(u) = s_C(φ⁻¹(u)).
 * Error bounds are the core's (the map is exact up to one rounding). A curve with no moving
 * piece has length 0 and u(s) = 0, as the core documents for that case.
 */
import {
  createArcLengthParametrization,
  type ArcLengthParametrization,
} from '../core/arc-length/parametrization';
import type { Curve } from '../core/curves/curve';
import { RELATIVE_SPEED_ZERO } from '../core/tolerance';
import { arcLength, parameter, type ArcLength, type Parameter } from '../core/units';
import type { Vec3 } from '../core/vector';

/** Gauss–Legendre nodes of order 5 on [−1, 1] and their weights (Abramowitz & Stegun 25.4.30). */
const NODES = [-0.906179845938664, -0.5384693101056831, 0, 0.5384693101056831, 0.906179845938664];
const WEIGHTS = [
  0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
  0.2369268850561891,
];

const speed = (curve: Curve, u: number): number => {
  const d = curve.firstDerivative(u);
  return Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
};

interface Piece {
  readonly start: number;
  readonly end: number;
  /** Largest sampled speed on the piece. */
  readonly peak: number;
  /** Gauss estimate of its length. */
  readonly length: number;
}

function piecesOf(curve: Curve): Piece[] {
  const breakpoints = curve.breakpoints;
  const pieces: Piece[] = [];
  for (let i = 0; i + 1 < breakpoints.length; i++) {
    const start = breakpoints[i]!;
    const end = breakpoints[i + 1]!;
    if (!(end > start)) continue;
    const middle = 0.5 * (start + end);
    const radius = 0.5 * (end - start);
    // Inside only: at a breakpoint a piecewise curve answers with the next piece's derivative.
    let peak = Math.max(speed(curve, middle - 0.5 * radius), speed(curve, middle + 0.5 * radius));
    let sum = 0;
    for (let k = 0; k < NODES.length; k++) {
      const v = speed(curve, middle + radius * NODES[k]!);
      peak = Math.max(peak, v);
      sum += WEIGHTS[k]! * v;
    }
    pieces.push({ start, end, peak, length: radius * sum });
  }
  return pieces;
}

/** The moving pieces joined on [0, 1]: v ↦ u = φ(v), linear with slope `width` on each piece. */
class JoinedCurve implements Curve {
  readonly kind: string;
  readonly breakpoints: readonly number[];
  /** Start of each moving piece in v. */
  readonly starts: readonly number[];

  constructor(
    private readonly curve: Curve,
    readonly pieces: readonly Piece[],
    readonly width: number,
  ) {
    this.kind = curve.kind;
    const starts: number[] = [];
    let v = 0;
    for (const piece of pieces) {
      starts.push(v / width);
      v += piece.end - piece.start;
    }
    this.starts = starts;
    this.breakpoints = [...starts, 1];
  }

  /** φ(v): the original parameter of joined parameter v ∈ [0, 1] (clamped). */
  originalParameter(v: number): number {
    const x = v < 0 ? 0 : v > 1 ? 1 : v;
    let j = this.pieces.length - 1;
    while (j > 0 && x < this.starts[j]!) j--;
    const piece = this.pieces[j]!;
    const u = piece.start + (x - this.starts[j]!) * this.width;
    return u > piece.end ? piece.end : u;
  }

  /** φ⁻¹(u); a u on a stationary piece maps to where the next moving piece starts. */
  joinedParameter(u: number): number {
    for (let j = 0; j < this.pieces.length; j++) {
      const piece = this.pieces[j]!;
      if (u < piece.start) return this.starts[j]!;
      if (u <= piece.end) return Math.min(1, this.starts[j]! + (u - piece.start) / this.width);
    }
    return 1;
  }

  point(v: number): Vec3 {
    return this.curve.point(this.originalParameter(v));
  }

  firstDerivative(v: number): Vec3 {
    const d = this.curve.firstDerivative(this.originalParameter(v));
    const w = this.width;
    return [d[0] * w, d[1] * w, d[2] * w];
  }

  secondDerivative(v: number): Vec3 {
    const d = this.curve.secondDerivative(this.originalParameter(v));
    const w2 = this.width * this.width;
    return [d[0] * w2, d[1] * w2, d[2] * w2];
  }
}

function constantParametrization(curve: Curve): ArcLengthParametrization {
  const start = curve.point(0);
  return {
    curve,
    length: arcLength(0),
    tolerance: 0,
    cells: 0,
    cuspCells: 0,
    evaluations: { points: 1, firstDerivatives: 0, secondDerivatives: 0 },
    arcLengthAt: () => arcLength(0),
    parameterAtArcLength: () => parameter(0),
    pointAtArcLength: () => start,
  };
}

/**
 * The arc-length parametrization of `curve`, safe on stationary pieces (see the file comment).
 * A curve without them gets the core's parametrization itself.
 */
export function createSafeParametrization(curve: Curve): ArcLengthParametrization {
  const pieces = piecesOf(curve);
  const total = pieces.reduce((sum, piece) => sum + piece.length, 0);
  const zero = RELATIVE_SPEED_ZERO * total;
  const moving = pieces.filter((piece) => piece.peak > zero);
  if (moving.length === 0 || !(total > 0)) return constantParametrization(curve);
  if (moving.length === pieces.length) return createArcLengthParametrization(curve);
  const width = moving.reduce((sum, piece) => sum + (piece.end - piece.start), 0);
  const joined = new JoinedCurve(curve, moving, width);
  const inner = createArcLengthParametrization(joined);
  const parameterAtArcLength = (s: ArcLength): Parameter =>
    parameter(joined.originalParameter(inner.parameterAtArcLength(s)));
  return {
    curve,
    length: inner.length,
    tolerance: inner.tolerance,
    cells: inner.cells,
    cuspCells: inner.cuspCells,
    evaluations: inner.evaluations,
    arcLengthAt: (u: Parameter) => inner.arcLengthAt(parameter(joined.joinedParameter(u))),
    parameterAtArcLength,
    pointAtArcLength: (s: ArcLength) => curve.point(parameterAtArcLength(s)),
  };
}
