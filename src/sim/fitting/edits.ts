/**
 * The fitting panel's edits and measurements, as pure functions of the scene value.
 *
 * Sample times in the scene's FitSpec are in frames of the timeline (so "add the object's
 * position at the current frame" needs no conversion); the lecture's example, given in seconds,
 * is converted with the scene's fps.
 */
import {
  fitBSpline,
  fittedPosition,
  type BSplineFit,
  type BSplineFitSuccess,
} from '../../core/fitting/bspline-fit';
import { LECTURE_FIT_DEFAULTS, LECTURE_FIT_SAMPLES } from '../../core/fitting/lecture-example';
import { distance, type Vec3 } from '../../core/vector';
import { memoPerValue } from '../memo';
import type { FitSpec, Scene } from '../scene';
import { SCENE_LIMITS } from '../schema';

export type FitSample = FitSpec['samples'][number];

/** The fit settings a scene starts from when the user adds the first sample. */
export const EMPTY_FIT: FitSpec = {
  samples: [],
  order: LECTURE_FIT_DEFAULTS.order,
  controlPoints: LECTURE_FIT_DEFAULTS.controlPoints,
  solver: 'qr',
};

export const withFit = (scene: Scene, fit: FitSpec | null): Scene => ({ ...scene, fit });

/** The lecture's example samples with their times in frames at `fps`, and its k and n. */
export function lectureFit(fps: number, solver: FitSpec['solver'] = 'qr'): FitSpec {
  return {
    samples: LECTURE_FIT_SAMPLES.map((s) => ({ t: round(s.t * fps), p: s.p })),
    order: LECTURE_FIT_DEFAULTS.order,
    controlPoints: LECTURE_FIT_DEFAULTS.controlPoints,
    solver,
  };
}

/**
 * Timed samples that make N ill-conditioned, to show why QR is offered next to the lecture's
 * normal equations: 53 samples of a smooth path over frames 0…180, fitted with k = 4 and n = 12
 * (uniform knot spans of 1/9 of the range), none in the spans from 2/9 to 6/9 but one just
 * inside the first of them (0.01 of a span in). The control points acting there are barely
 * seen: κ(N) ≈ 2e7, so κ(NᵀN) ≈ 5e14 and the Cholesky factorization of NᵀN breaks down, while
 * QR (error ≈ κ · ε) still fits.
 */
export function illConditionedFit(solver: FitSpec['solver'] = 'normal-equations'): FitSpec {
  const span = 1 / 9;
  const [low, high] = [2 * span, 6 * span];
  const fractions = Array.from({ length: 91 }, (_, j) => j / 90).filter(
    (u) => u <= low || u >= high,
  );
  fractions.push(low + 0.01 * span);
  fractions.sort((a, b) => a - b);
  return {
    samples: fractions.map((u) => ({
      t: round(u * 180),
      p: [round(6 * u - 3), round(Math.sin(3 * u)), round(2 * Math.cos(4 * u))] as const,
    })),
    order: 4,
    controlPoints: 12,
    solver,
  };
}

/** Round to 1e-9: keeps typed and computed numbers short in the link without visible change. */
const round = (x: number): number => Math.round(x * 1e9) / 1e9;

/** Insert a sample, keeping the samples sorted by time (a new one goes after equal times). */
export function addSample(fit: FitSpec, sample: FitSample): FitSpec {
  if (fit.samples.length >= SCENE_LIMITS.fitSamples) return fit;
  const clean: FitSample = { t: round(sample.t), p: sample.p.map(round) as unknown as Vec3 };
  const index = fit.samples.findIndex((s) => s.t > clean.t);
  const at = index < 0 ? fit.samples.length : index;
  return { ...fit, samples: [...fit.samples.slice(0, at), clean, ...fit.samples.slice(at)] };
}

export function removeSample(fit: FitSpec, index: number): FitSpec {
  return { ...fit, samples: fit.samples.filter((_, i) => i !== index) };
}

/** Change one coordinate ('t', 0, 1 or 2) of sample `index`; the order of rows is kept. */
export function editSample(
  fit: FitSpec,
  index: number,
  field: 't' | 0 | 1 | 2,
  value: number,
): FitSpec {
  if (!Number.isFinite(value)) return fit;
  const limit = field === 't' ? SCENE_LIMITS.framesMax : SCENE_LIMITS.coordinate;
  const clamped = round(Math.min(limit, Math.max(-limit, value)));
  return {
    ...fit,
    samples: fit.samples.map((s, i) => {
      if (i !== index) return s;
      if (field === 't') return { ...s, t: clamped };
      const p = [...s.p] as [number, number, number];
      p[field] = clamped;
      return { ...s, p };
    }),
  };
}

/** Order and control-point count clamped to the scene's limits (k ≤ n is the core's check). */
export function setShape(fit: FitSpec, order: number, controlPoints: number): FitSpec {
  const clampInt = (x: number, low: number, high: number) =>
    Math.min(high, Math.max(low, Math.round(x)));
  return {
    ...fit,
    order: clampInt(order, SCENE_LIMITS.orderMin, SCENE_LIMITS.orderMax),
    controlPoints: clampInt(controlPoints, SCENE_LIMITS.orderMin, SCENE_LIMITS.fitControlPoints),
  };
}

/**
 * The fit a FitSpec describes (core `fitBSpline`, cached per spec object: scenes are immutable),
 * shared by the fitting panel and the fit layer. A scene that passed the schema has finite
 * samples; anything else (the core's RangeError) is a failed fit that draws nothing.
 */
export const fitOf = memoPerValue((fit: FitSpec): BSplineFit => {
  try {
    return fitBSpline(fit.samples, {
      order: fit.order,
      controlPoints: fit.controlPoints,
      solver: fit.solver,
    });
  } catch {
    return { ok: false, reason: 'invalid-order', message: 'the samples cannot be fitted' };
  }
});

/**
 * How far the fitted path swings away from the straight segments between consecutive samples
 * (in time order): the largest distance from P(t) to the chord Pⱼ Pⱼ₊₁ over `perInterval`
 * evenly spaced times strictly inside each interval. The lecture's "the higher the order, the
 * higher the wiggling" made a number; a sampled maximum, so a lower bound of the true one (to
 * O(1/perInterval²) of the interval's curvature).
 */
export function deviationBetweenSamples(
  fit: BSplineFitSuccess,
  samples: readonly FitSample[],
  perInterval = 16,
): number {
  const sorted = [...samples].sort((a, b) => a.t - b.t);
  let worst = 0;
  for (let j = 0; j + 1 < sorted.length; j++) {
    const a = sorted[j]!;
    const b = sorted[j + 1]!;
    if (!(b.t > a.t)) continue;
    for (let i = 1; i < perInterval; i++) {
      const t = a.t + ((b.t - a.t) * i) / perInterval;
      worst = Math.max(worst, distanceToSegment(fittedPosition(fit, t), a.p, b.p));
    }
  }
  return worst;
}

function distanceToSegment(p: Vec3, a: Vec3, b: Vec3): number {
  const ab: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const lengthSquared = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  if (lengthSquared === 0) return distance(p, a);
  const along =
    ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1] + (p[2] - a[2]) * ab[2]) / lengthSquared;
  const clamped = Math.min(1, Math.max(0, along));
  return distance(p, [a[0] + ab[0] * clamped, a[1] + ab[1] * clamped, a[2] + ab[2] * clamped]);
}

/**
 * Two measures of how much a fitted path wanders, from `steps` + 1 points P(tᵢ) evenly spaced in
 * time over the fit's range (a polyline approximation, converging as O(1/steps)):
 * - `extraLength`: the length of P(t) over the length of the polyline through the samples (in
 *   time order), minus 1; 0 when the curve is that polyline, larger when it swings about;
 * - `turning`: the total curvature ∫|κ| ds in radians, as the sum of the angles between
 *   consecutive chords of the sampled curve.
 */
export function wanderOf(
  fit: BSplineFitSuccess,
  samples: readonly FitSample[],
  steps = 400,
): { readonly extraLength: number; readonly turning: number } {
  const sorted = [...samples].sort((a, b) => a.t - b.t);
  let polyline = 0;
  for (let j = 1; j < sorted.length; j++) polyline += distance(sorted[j - 1]!.p, sorted[j]!.p);
  const [start, end] = fit.timeRange;
  let length = 0;
  let turning = 0;
  let previous = fittedPosition(fit, start);
  let direction: Vec3 | null = null;
  for (let i = 1; i <= steps; i++) {
    const p = fittedPosition(fit, start + ((end - start) * i) / steps);
    const chord: Vec3 = [p[0] - previous[0], p[1] - previous[1], p[2] - previous[2]];
    const chordLength = distance(p, previous);
    length += chordLength;
    if (chordLength > 0) {
      const unit: Vec3 = [chord[0] / chordLength, chord[1] / chordLength, chord[2] / chordLength];
      if (direction) {
        const cosine = unit[0] * direction[0] + unit[1] * direction[1] + unit[2] * direction[2];
        turning += Math.acos(Math.min(1, Math.max(-1, cosine)));
      }
      direction = unit;
    }
    previous = p;
  }
  return { extraLength: polyline > 0 ? length / polyline - 1 : 0, turning };
}

export interface WiggleRow {
  readonly order: number;
  readonly controlPoints: number;
  readonly fit: BSplineFit;
  /** Max deviation from the sample chords (null when the fit failed). */
  readonly deviation: number | null;
  /** See `wanderOf` (null when the fit failed). */
  readonly extraLength: number | null;
  readonly turning: number | null;
}

/**
 * The "higher order, more wiggle" table: the fit for each order k = 2…6 with n = max(n, k)
 * control points and the same solver, its deviation from the sample chords, its extra length and
 * its total turning.
 */
export function wiggleTable(spec: FitSpec): readonly WiggleRow[] {
  const rows: WiggleRow[] = [];
  for (let order = 2; order <= 6; order++) {
    const controlPoints = Math.max(spec.controlPoints, order);
    const fit = fitBSpline(spec.samples, { order, controlPoints, solver: spec.solver });
    const wander = fit.ok ? wanderOf(fit, spec.samples) : null;
    rows.push({
      order,
      controlPoints,
      fit,
      deviation: fit.ok ? deviationBetweenSamples(fit, spec.samples) : null,
      extraLength: wander?.extraLength ?? null,
      turning: wander?.turning ?? null,
    });
  }
  return rows;
}

/** Largest |B_normal − B_qr| over the control points, or null if either solver fails. */
export function solverDifference(spec: FitSpec): number | null {
  const options = { order: spec.order, controlPoints: spec.controlPoints };
  const normal = fitBSpline(spec.samples, { ...options, solver: 'normal-equations' });
  const qr = fitBSpline(spec.samples, { ...options, solver: 'qr' });
  if (!normal.ok || !qr.ok) return null;
  let worst = 0;
  normal.controlPoints.forEach((b, i) => {
    worst = Math.max(worst, distance(b, qr.controlPoints[i]!));
  });
  return worst;
}
