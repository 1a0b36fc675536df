/**
 * Adaptive forward differences (the seed's second table method): each interval [a, b] of the
 * table gets its midpoint m; with A = |P(m) − P(a)|, B = |P(b) − P(m)| and C = |P(b) − P(a)|, if
 * A + B − C exceeds the threshold the polyline is too far from the curve there and both halves
 * are refined in turn; otherwise m joins the table with G(m) = G(a) + A, G(b) = G(m) + B.
 *
 * Domain: any curve; the table starts from its breakpoints, each cut into equal parts so that at
 * least `initialIntervals` intervals are tested (a symmetric arc can put m on the chord ab and
 * fool the test on too coarse a start), and from its speed minima (cusps.ts, 64 samples per
 * piece): an interval running out to a cusp and back inside it has its three points almost
 * collinear and would pass the test. Intervals touching a speed minimum are held to 1/16 of the
 * threshold. Units: scene units.
 * Error: on an arc of constant curvature split at the fraction f = A/(A + B), the halves' error is
 * (A + B − C)(f³ + (1 − f)³)/(3f(1 − f)) (⅓ of the defect at f = ½; next to a cusp, where |P′|
 * grows like |u − c| and f ≈ ¼, ⁷⁄₉ of it against the ½ the semicubical parabola gives). The
 * estimate returned is twice the sum of these over the kept intervals. A property test checks
 * that it is never below the true error on random cusp cubics for tolerances 1e-10 … 1e-5. Not
 * covered: features narrower than every interval, which no point evaluation sees — two speed
 * minima closer than the cusp search's step, or hooks and hairpins of a nearly flat control
 * polygon (seen ~1e-12 of L unaccounted); and tolerances of 1e-3 and coarser, where a sharp
 * near-cusp turn can hide inside a first-level interval (seen 2× short at 1e-2). Each interval
 * is refined until its A + B − C ≤ tolerance · (initial polyline length).
 */
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import type { Vec3 } from '../vector';
import { locateSpeedMinima } from './cusps';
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

/**
 * Samples per piece of the cusp search (cusps.ts). Denser than adaptive Gauss's 8: a speed maximum
 * between a piece's start and a cusp close to it hides the cusp from coarser sampling, and the
 * chord test, unlike quadrature, cannot see a back-and-forth interval at all. 2 derivative
 * evaluations per sample.
 */
const CUSP_SAMPLES = 64;

/** The error estimate is this many times the constant-curvature prediction (see the file comment). */
const ESTIMATE_SAFETY = 2;

/**
 * Next to a speed minimum the threshold is divided by this: a sharp turn there sets a length
 * scale below which the chord defect only starts to fall like h³, and a coarse interval touching
 * it can pass with an error above its defect.
 */
const MINIMUM_TIGHTENING = 16;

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
  minimumAtStart: boolean,
  minimumAtEnd: boolean,
): void {
  const m = 0.5 * (a + b);
  const pm = curve.point(m);
  tally.points += 1;
  const left = chord(pa, pm);
  const right = chord(pm, pb);
  const defect = left + right - chord(pa, pb);
  const limit = minimumAtStart || minimumAtEnd ? threshold / MINIMUM_TIGHTENING : threshold;
  if (defect > limit && depth > 0) {
    refine(curve, a, pa, m, pm, threshold, depth - 1, tally, minimumAtStart, false);
    refine(curve, m, pm, b, pb, threshold, depth - 1, tally, false, minimumAtEnd);
    return;
  }
  if (defect > 0) {
    // The halves' error predicted on an arc of constant curvature split at f = A/(A + B).
    const f = left / (left + right);
    const share = (f * f * f + (1 - f) * (1 - f) * (1 - f)) / (3 * f * (1 - f));
    tally.error += ESTIMATE_SAFETY * defect * share;
  }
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
  // Cusps first (cusps.ts): an interval running out to a cusp and back can have its three points
  // almost collinear, and the chord test would trust it.
  const minima = locateSpeedMinima(curve, 0, 1, CUSP_SAMPLES);
  const cuts: number[] = [];
  for (let i = 0; i + 1 < breakpoints.length; i++) {
    const a = breakpoints[i] as number;
    const b = breakpoints[i + 1] as number;
    if (!(b > a)) continue;
    for (let k = 0; k < perPiece; k++) cuts.push(a + ((b - a) * k) / perPiece);
  }
  cuts.push(...minima.parameters, 1);
  cuts.sort((x, y) => x - y);
  const starts = cuts.filter((x, i) => i === 0 || x > (cuts[i - 1] as number));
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
      minima.parameters.includes(starts[i] as number),
      minima.parameters.includes(starts[i + 1] as number),
    );
  }
  return {
    value: { parameters: tally.parameters, lengths: tally.lengths },
    evaluations: {
      points: tally.points,
      firstDerivatives: minima.firstDerivatives,
      secondDerivatives: minima.secondDerivatives,
    },
    errorEstimate: tally.error,
  };
}
