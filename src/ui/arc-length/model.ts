/**
 * The arc-length panel's view model: which curve it measures, the cells of its two tables and
 * the data of its two plots (plain TypeScript, no DOM; tests/ui/arc-length/model.test.ts). The
 * measurements themselves are methods.ts.
 */
import type { ArcLengthParametrization } from '../../core/arc-length/parametrization';
import type { Curve } from '../../core/curves/curve';
import { arcLength, parameter } from '../../core/units';
import { EQUAL_S_COLOR, EQUAL_U_COLOR } from '../../sim/arc-length/palette';
import type { CurveSpec, Scene } from '../../sim/scene';
import type { PlotMarker, PlotPoint } from '../plot/plot';
import { formatValue } from '../plot/ticks';
import type { MethodRow, RootRow } from './methods';

/** Samples of the two plots (plus every breakpoint of the curve). */
const PLOT_SAMPLES = 300;
/** The forward-difference table drawn has at most this many steps. */
const PLOTTED_TABLE_STEPS = 512;
const DASH = '—';

/** The curve the panel measures: the selected one, else the first with at least two points. */
export function measuredCurve(scene: Scene, selectedCurveId: string | null): CurveSpec | null {
  return (
    scene.curves.find((c) => c.id === selectedCurveId && c.points.length >= 2) ??
    scene.curves.find((c) => c.points.length >= 2) ??
    null
  );
}

/** The line above the plots: name, family, point count and any fallback the curve took. */
export function curveHeading(spec: CurveSpec, curve: Curve): string {
  const fallback = (curve as { fallback?: string | null }).fallback;
  return (
    `${spec.name} (${curve.kind}), ${spec.points.length} points` +
    (fallback ? ` — ${fallback}` : '')
  );
}

/** The cells after the method's name: length, error, estimate, evaluations, time (µs). */
export function methodCells(row: MethodRow): string[] {
  return [
    row.value === null ? 'n/a' : row.value.toPrecision(10),
    row.error === null ? DASH : formatValue(row.error, 2),
    row.errorEstimate === null ? DASH : formatValue(row.errorEstimate, 2),
    row.evaluations === null ? DASH : String(row.evaluations),
    row.microseconds === null ? DASH : formatValue(row.microseconds, 3),
  ];
}

/** The cells after the method's name: u (or why it fails), error, iterations, evaluations, µs. */
export function rootCells(row: RootRow): string[] {
  return [
    row.u === null ? `fails: ${row.note}` : row.u.toPrecision(12),
    row.error === null ? DASH : formatValue(row.error, 2),
    row.iterations === null ? DASH : String(row.iterations),
    String(row.evaluations),
    formatValue(row.microseconds, 3),
  ];
}

/** "s = 1.234 (50 % of L)" for the u-given-s query at `fraction` of the length. */
export const queryText = (fraction: number, length: number): string =>
  `s = ${formatValue(fraction * length)} (${Math.round(fraction * 100)} % of L)`;

const speedAt = (curve: Curve, u: number): number => {
  const d = curve.firstDerivative(u);
  return Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
};

export interface ArcLengthPlots {
  /** s = G(u). */
  readonly length: PlotPoint[];
  /** |P′(u)|. */
  readonly speed: PlotPoint[];
  /** The forward-difference table's polyline (what the lookups interpolate), and its steps. */
  readonly table: PlotPoint[];
  readonly tableSteps: number;
  readonly lengthMarkers: PlotMarker[];
  readonly speedMarkers: PlotMarker[];
}

/** The plots' data, with the beads at equal Δu and equal Δs as markers on both. */
export function arcLengthPlots(
  curve: Curve,
  parametrization: ArcLengthParametrization,
  beads: Scene['view']['beads'],
  intervals: number,
): ArcLengthPlots {
  const us: number[] = [];
  for (let i = 0; i <= PLOT_SAMPLES; i++) us.push(i / PLOT_SAMPLES);
  us.push(...curve.breakpoints);
  us.sort((a, b) => a - b);
  const steps = Math.min(intervals, PLOTTED_TABLE_STEPS);
  const table: PlotPoint[] = [[0, 0]];
  let sum = 0;
  let previous = curve.point(0);
  for (let i = 1; i <= steps; i++) {
    const p = curve.point(i / steps);
    sum += Math.sqrt(
      (p[0] - previous[0]) ** 2 + (p[1] - previous[1]) ** 2 + (p[2] - previous[2]) ** 2,
    );
    table.push([i / steps, sum]);
    previous = p;
  }
  const beadCount = Math.max(beads.count, 2);
  const L = parametrization.length;
  const uBeads: number[] = [];
  const sBeads: number[] = [];
  for (let i = 0; i < beadCount; i++) {
    const fraction = i / (beadCount - 1);
    uBeads.push(fraction);
    sBeads.push(parametrization.parameterAtArcLength(arcLength(fraction * L)));
  }
  const markersOn = (value: (u: number) => number): PlotMarker[] => [
    ...(beads.equalU
      ? uBeads.map((u): PlotMarker => ({ x: u, y: value(u), color: EQUAL_U_COLOR, size: 3.5 }))
      : []),
    ...(beads.equalS
      ? sBeads.map((u): PlotMarker => ({
          x: u,
          y: value(u),
          color: EQUAL_S_COLOR,
          size: 3,
          shape: 'diamond',
        }))
      : []),
  ];
  const G = (u: number) => parametrization.arcLengthAt(parameter(u));
  return {
    length: us.map((u) => [u, G(u)]),
    speed: us.map((u) => [u, speedAt(curve, u)]),
    table,
    tableSteps: steps,
    lengthMarkers: markersOn(G),
    speedMarkers: markersOn((u) => speedAt(curve, u)),
  };
}
