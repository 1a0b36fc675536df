/**
 * Adaptive forward differences (the seed's second table method): each interval [a, b] of the
 * table gets its midpoint m; with A = |P(m) − P(a)|, B = |P(b) − P(m)| and C = |P(b) − P(a)|, if
 * A + B − C exceeds the threshold the polyline is too far from the curve there and both halves
 * are refined in turn; otherwise m joins the table with G(m) = G(a) + A, G(b) = G(m) + B.
 *
 * Domain: any curve; the table starts from its breakpoints, each cut into equal parts so that at
 * least `initialIntervals` intervals are tested (a symmetric arc can put m on the chord ab and
 * fool the test on too coarse a start). Units: scene units.
 * Error: the chord defect of an interval falls like h³, and A + B − C ≈ ¾ of C's defect, so the
 * halves' defect is ≈ (A + B − C)/3; the sum of these over the kept intervals is the estimate
 * returned. Each interval is refined until its A + B − C ≤ tolerance · (initial polyline length).
 */
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import type { Vec3 } from '../vector';
import { type ArcLengthTable } from './forward-differences';
import { type MethodResult } from './method-result';

export interface AdaptiveForwardDifferenceOptions {
  /** Threshold on A + B − C relative to the initial polyline's length (default 1e-6). */
  readonly tolerance?: number;
  /** At least this many starting intervals (default 8). */
  readonly initialIntervals?: number;
  /** Deepest bisection of a starting interval (default 30). */
  readonly maxDepth?: number;
}

const chord = (p: Vec3, q: Vec3): number => {
  const dx = q[0] - p[0];
  const dy = q[1] - p[1];
  const dz = q[2] - p[2];
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
};

interface Tally {
  readonly parameters: number[];
  readonly lengths: number[];
  points: number;
  error: number;
}

function refine(
  curve: Curve,
  a: number,
  pa: Vec3,
  b: number,
  pb: Vec3,
  threshold: number,
  depth: number,
  tally: Tally,
): void {
  const m = 0.5 * (a + b);
  const pm = curve.point(m);
  tally.points += 1;
  const left = chord(pa, pm);
  const right = chord(pm, pb);
  const defect = left + right - chord(pa, pb);
  if (defect > threshold && depth > 0) {
    refine(curve, a, pa, m, pm, threshold, depth - 1, tally);
    refine(curve, m, pm, b, pb, threshold, depth - 1, tally);
    return;
  }
  tally.error += Math.max(defect, 0) / 3;
  const g = tally.lengths[tally.lengths.length - 1] as number;
  tally.parameters.push(m, b);
  tally.lengths.push(g + left, g + left + right);
}

/** The adaptive forward-difference table (see the file comment); point evaluations only. */
export function adaptiveForwardDifferenceTable(
  curve: Curve,
  options: AdaptiveForwardDifferenceOptions = {},
): MethodResult<ArcLengthTable> {
  const tolerance = requireFinite(options.tolerance ?? 1e-6, 'tolerance');
  const initialIntervals = Math.max(1, Math.floor(options.initialIntervals ?? 8));
  const maxDepth = Math.max(0, Math.floor(options.maxDepth ?? 30));
  const breakpoints = curve.breakpoints;
  const pieces = Math.max(1, breakpoints.length - 1);
  const perPiece = Math.ceil(initialIntervals / pieces);
  const starts: number[] = [];
  for (let i = 0; i + 1 < breakpoints.length; i++) {
    const a = breakpoints[i] as number;
    const b = breakpoints[i + 1] as number;
    if (!(b > a)) continue;
    for (let k = 0; k < perPiece; k++) starts.push(a + ((b - a) * k) / perPiece);
  }
  starts.push(1);
  const points = starts.map((u) => curve.point(u));
  let polyline = 0;
  for (let i = 0; i + 1 < points.length; i++) {
    polyline += chord(points[i] as Vec3, points[i + 1] as Vec3);
  }
  const tally: Tally = { parameters: [0], lengths: [0], points: points.length, error: 0 };
  const threshold = tolerance * polyline;
  for (let i = 0; i + 1 < starts.length; i++) {
    refine(
      curve,
      starts[i] as number,
      points[i] as Vec3,
      starts[i + 1] as number,
      points[i + 1] as Vec3,
      threshold,
      maxDepth,
      tally,
    );
  }
  return {
    value: { parameters: tally.parameters, lengths: tally.lengths },
    evaluations: { points: tally.points, firstDerivatives: 0, secondDerivatives: 0 },
    errorEstimate: tally.error,
  };
}
