/**
 * The fitting panel's view model, plain TypeScript (tested in Node, tests/ui/fitting): which fit
 * to show (computed here, or the worker's state through `context.fits`), the message and the
 * statistics line, the residual column, the plot series and markers, the wiggle rows, and the
 * Scene edit each input makes (from sim/fitting/edits.ts). The DOM part is panel.ts.
 */
import { fittedPosition, type BSplineFit } from '../../core/fitting/bspline-fit';
import type { Vec3 } from '../../core/vector';
import type { FitSpec, Scene } from '../../sim/scene';
import type { FitTracker } from '../../sim/fitting/fit-tracker';
import { formatValue } from '../plot/ticks';
import type { PlotMarker, PlotPoint, PlotSeries } from '../plot/plot';
import {
  addSample,
  EMPTY_FIT,
  fitOf,
  lectureFit,
  solverDifference,
  wiggleTable,
  withFit,
  type WiggleRow,
} from '../../sim/fitting/edits';

export const AXIS_COLORS = ['#d6336c', '#2f9e44', '#1c7ed6'] as const;
export const AXIS_NAMES = ['x', 'y', 'z'] as const;
const CURVE_SAMPLES = 200;
/**
 * m · n² above which the comparison fits (the other solver, k = 2…6) are skipped: a dense QR costs
 * ~2mn² flops, and 5e7 keeps the extra fits near 0.1 s on a slow machine.
 */
const COMPARISON_WORK_LIMIT = 5e7;
export const tooLargeToCompare = (spec: FitSpec): boolean =>
  spec.samples.length * Math.max(spec.controlPoints, 6) ** 2 > COMPARISON_WORK_LIMIT;

/** What the panel shows for a fit spec: the fit (or null), and the texts of its two lines. */
export interface FitView {
  readonly fit: BSplineFit | null;
  /** The alert line ('' when all is well). */
  readonly message: string;
  /** The statistics line; null keeps the one shown (while computing, or after an error). */
  readonly stats: string | null;
}

const FAILURE_LEAD: Record<Extract<BSplineFit, { ok: false }>['reason'], string> = {
  'invalid-order': 'Order and control points do not fit together',
  'too-few-samples': 'Too few points',
  'too-few-distinct-times': 'Too few different times',
  'schoenberg-whitney': 'Rank deficient',
  'numerically-singular': 'Rank deficient (numerically)',
};

/**
 * The fit and its lines. With a tracker, a fit still computing in the worker shows
 * 'Computing the fit… N %' and no fit; a ready one is shown; otherwise it is computed here.
 * While computing or after a thrown error the statistics line is left as it was (null).
 */
export function fitView(spec: FitSpec | null, fits?: Pick<FitTracker, 'stateOf'>): FitView {
  if (!spec || spec.samples.length === 0) {
    return {
      fit: null,
      message: '',
      stats: 'No samples yet: load the lecture’s example or add points.',
    };
  }
  let fit: BSplineFit | null = null;
  try {
    const state = fits?.stateOf(spec);
    if (state?.kind === 'computing') {
      return {
        fit: null,
        message: `Computing the fit… ${Math.round(state.progress * 100)} %`,
        stats: null,
      };
    }
    fit = state?.kind === 'ready' ? state.fit : fitOf(spec);
  } catch (error) {
    return { fit: null, message: `The samples cannot be fitted: ${String(error)}`, stats: null };
  }
  if (!fit.ok) {
    const normalEquations =
      fit.reason === 'numerically-singular' && /normal equations/.test(fit.message);
    const lead = normalEquations ? 'The normal equations fail' : FAILURE_LEAD[fit.reason];
    return { fit, message: `${lead}: ${fit.message}.`, stats: '' };
  }
  return { fit, message: '', stats: statsLine(spec, fit) };
}

function statsLine(spec: FitSpec, fit: Extract<BSplineFit, { ok: true }>): string {
  const kappa = fit.conditionNumber;
  const difference = tooLargeToCompare(spec) ? null : solverDifference(spec);
  const parts = [
    `κ(N) = ${formatValue(kappa)}; the normal equations solve with κ(NᵀN) = κ² = ${formatValue(kappa * kappa)}.`,
    `rms residual ${formatValue(fit.rmsResidual)}, largest ${formatValue(fit.maxResidual)} scene units.`,
  ];
  if (difference !== null) {
    parts.push(
      `Normal equations and QR differ by ${formatValue(difference)} in the control points.`,
    );
  }
  if (fit.duplicateTimes.length > 0) {
    const groups = fit.duplicateTimes.map((g) => g.map((j) => j + 1).join(' and ')).join('; ');
    parts.push(`Samples ${groups} share a time: their positions are averaged.`);
  }
  return parts.join(' ');
}

/** The residual cell of sample i: its |residual| when the fit succeeded, '—' otherwise. */
export const residualText = (fit: BSplineFit | null, index: number): string =>
  fit?.ok ? formatValue(fit.residualLengths[index]!) : '—';

/** The accessible name of a sample's field: 'sample 2 time (frame)', 'sample 2 y'. */
export const sampleFieldName = (index: number, field: 't' | 0 | 1 | 2): string =>
  `sample ${index + 1} ${field === 't' ? 'time (frame)' : AXIS_NAMES[field]}`;

/** The samples as dots on the coordinate plot, one per coordinate. */
export function sampleMarkers(samples: FitSpec['samples']): PlotMarker[] {
  const markers: PlotMarker[] = [];
  for (const s of samples) {
    for (let c = 0; c < 3; c++) markers.push({ x: s.t, y: s.p[c]!, color: AXIS_COLORS[c]! });
  }
  return markers;
}

/** x(t), y(t), z(t) of the fit over its time range (201 points each); none without a fit. */
export function componentSeries(fit: BSplineFit | null): PlotSeries[] {
  if (!fit?.ok) return [];
  const [start, end] = fit.timeRange;
  const curve: PlotPoint[][] = [[], [], []];
  for (let i = 0; i <= CURVE_SAMPLES; i++) {
    const t = start + ((end - start) * i) / CURVE_SAMPLES;
    const p = fittedPosition(fit, t);
    for (let c = 0; c < 3; c++) curve[c]!.push([t, p[c]!]);
  }
  return curve.map((points, c) => ({
    id: AXIS_NAMES[c]!,
    label: `${AXIS_NAMES[c]}(t)`,
    color: AXIS_COLORS[c]!,
    points,
  }));
}

/** |Pⱼ − P(tⱼ)| at each sample time, as points; none without a fit. */
export function residualSeries(samples: FitSpec['samples'], fit: BSplineFit | null): PlotSeries[] {
  if (!fit?.ok) return [];
  return [
    {
      id: 'residuals',
      label: '|Pⱼ − P(tⱼ)|',
      color: '#c92a2a',
      style: 'points',
      width: 3.5,
      points: samples.map((s, j): PlotPoint => [s.t, fit.residualLengths[j]!]),
    },
  ];
}

/** One row of the "higher order, more wiggle" table, as texts. */
export interface WiggleView {
  readonly order: number;
  readonly controlPoints: number;
  readonly current: boolean;
  readonly rms: string;
  readonly deviation: string;
}

/** The wiggle rows (none without a fit or when too large) and whether its note is hidden. */
export function wiggleView(
  spec: FitSpec | null,
  fit: BSplineFit | null,
): { readonly rows: readonly WiggleView[]; readonly noteHidden: boolean } {
  if (!spec || !fit || tooLargeToCompare(spec)) {
    return { rows: [], noteHidden: spec !== null && tooLargeToCompare(spec) };
  }
  return {
    rows: wiggleTable(spec).map((row: WiggleRow) => ({
      order: row.order,
      controlPoints: row.controlPoints,
      current: row.order === spec.order,
      rms: row.fit.ok ? formatValue(row.fit.rmsResidual) : '—',
      deviation: row.deviation !== null ? formatValue(row.deviation) : row.fit.ok ? '—' : 'no fit',
    })),
    noteHidden: false,
  };
}

// ---- what the inputs do ------------------------------------------------------------------

/** The scene with its fit (or the empty fit) changed by `edit`. */
export const changeFit =
  (edit: (fit: FitSpec) => FitSpec) =>
  (scene: Scene): Scene =>
    withFit(scene, edit(scene.fit ?? EMPTY_FIT));

/** 'Load lecture example': the lecture's seven pairs, keeping the chosen solver (default QR). */
export const loadLectureEdit = (scene: Scene): Scene =>
  withFit(scene, lectureFit(scene.timeline.fps, scene.fit?.solver ?? 'qr'));

/** 'Add row': ten frames after the last sample at its position, or (0, origin) on an empty fit. */
export function addRowEdit(fit: FitSpec): FitSpec {
  const last = fit.samples[fit.samples.length - 1];
  const t = last ? last.t + 10 : 0;
  return addSample(fit, { t, p: last ? last.p : ([0, 0, 0] as Vec3) });
}
