/**
 * Every arc-length method of the core, run on one curve for the method panel: its value, its
 * error against a high-accuracy reference, its own error estimate, its cost in curve evaluations
 * and its time. Also the "finding u given s" methods at one arc length. The explanations are the
 * lecture's words.
 *
 * Reference: adaptive Gauss–Legendre with 10 points per interval to a relative tolerance of 1e-15
 * (so its own error is at the level of rounding in a sum of positive terms, ~1e-15 · L). For u
 * given s the reference is bisection on that same LEN to 1e-15 in u: slow, but it cannot fail.
 */
import { adaptiveForwardDifferenceTable } from '../../core/arc-length/adaptive-forward-differences';
import { adaptiveGaussArcLength } from '../../core/arc-length/adaptive-gauss';
import { lineSegmentArcLength, quadraticBezierArcLength } from '../../core/arc-length/analytic';
import { bisectionParameter } from '../../core/arc-length/bisection';
import {
  forwardDifferenceTable,
  parameterFromTable,
  type ArcLengthTable,
} from '../../core/arc-length/forward-differences';
import { gaussLegendreArcLength } from '../../core/arc-length/gauss-legendre';
import {
  totalEvaluations,
  type Evaluations,
  type MethodResult,
} from '../../core/arc-length/method-result';
import { newtonRaphsonParameter } from '../../core/arc-length/newton-raphson';
import {
  createArcLengthParametrization,
  type ArcLengthParametrization,
} from '../../core/arc-length/parametrization';
import { safeguardedNewtonParameter } from '../../core/arc-length/safeguarded-newton';
import type { Curve } from '../../core/curves/curve';
import { arcLength, parameter, type ArcLength, type Parameter } from '../../core/units';
import type { CurveSpec } from '../../sim/scene';

export interface MethodRow {
  readonly id: string;
  readonly name: string;
  /** One line in the lecture's words. */
  readonly explanation: string;
  /** The length in scene units, or null when the method does not apply to this curve. */
  readonly value: number | null;
  /** |value − reference|. */
  readonly error: number | null;
  readonly errorEstimate: number | null;
  readonly evaluations: number | null;
  /** Mean run time in microseconds. */
  readonly microseconds: number | null;
  /** Why a method does not apply, or a remark. */
  readonly note: string;
}

export interface RootRow {
  readonly id: string;
  readonly name: string;
  readonly explanation: string;
  /** The u found, or null with the reason in `note`. */
  readonly u: number | null;
  readonly error: number | null;
  readonly iterations: number | null;
  readonly evaluations: number;
  readonly microseconds: number;
  readonly note: string;
}

export interface MethodOptions {
  /** Intervals of the plain forward-difference table. */
  readonly intervals: number;
  /** Gauss–Legendre points per segment. */
  readonly gaussPoints: number;
}

export const DEFAULT_METHOD_OPTIONS: MethodOptions = { intervals: 32, gaussPoints: 5 };

/** Time budget per method for the repeated runs that give a stable microsecond figure. */
const TIMING_BUDGET_MS = 0.25;
const TIMING_MAX_RUNS = 200;

/** Run `f` once, then again until the budget is spent; the mean time in µs and the last result. */
export function timed<T>(f: () => T): { result: T; microseconds: number } {
  let start = performance.now();
  let result = f();
  let elapsed = performance.now() - start;
  let runs = 1;
  if (elapsed < TIMING_BUDGET_MS) {
    start = performance.now();
    let repeats = 0;
    while (repeats < TIMING_MAX_RUNS && performance.now() - start < TIMING_BUDGET_MS) {
      result = f();
      repeats++;
    }
    elapsed = performance.now() - start;
    runs = repeats;
  }
  return { result, microseconds: (elapsed / Math.max(1, runs)) * 1000 };
}

/** The reference length LEN(0, 1), see the file comment. */
export function referenceLength(curve: Curve): number {
  return adaptiveGaussArcLength(curve, parameter(0), parameter(1), {
    tolerance: 1e-15,
    points: 10,
  }).value;
}

const sumEvaluations = (results: readonly MethodResult<unknown>[]): Evaluations =>
  results.reduce(
    (sum, r) => ({
      points: sum.points + r.evaluations.points,
      firstDerivatives: sum.firstDerivatives + r.evaluations.firstDerivatives,
      secondDerivatives: sum.secondDerivatives + r.evaluations.secondDerivatives,
    }),
    { points: 0, firstDerivatives: 0, secondDerivatives: 0 },
  );

/**
 * The closed form where the lecture's analytic approach exists for this curve: polylines (and
 * order-2 B-splines, the same thing) are sums of segments; a single Bézier of 2 or 3 points is a
 * segment or a quadratic. Otherwise null with the reason.
 */
function analyticLength(spec: CurveSpec): { result: MethodResult<ArcLength> | null; note: string } {
  const points = spec.points;
  const closedPolygon = spec.closed && points.length > 2 ? [...points, points[0]!] : points;
  const polylineLength = (list: typeof points): MethodResult<ArcLength> => {
    const pieces = list.slice(1).map((p, i) => lineSegmentArcLength(list[i]!, p));
    return {
      value: arcLength(pieces.reduce((sum, r) => sum + r.value, 0)),
      evaluations: sumEvaluations(pieces),
      errorEstimate: null,
    };
  };
  if (spec.type === 'polyline' || (spec.type === 'bspline' && spec.bspline.order === 2)) {
    return { result: polylineLength(closedPolygon), note: 'sum of segment lengths' };
  }
  if (spec.type === 'bezier' && spec.bezier.mode === 'single' && !spec.closed) {
    if (points.length === 2) return { result: polylineLength(points), note: 'a segment' };
    if (points.length === 3) {
      return {
        result: quadraticBezierArcLength(points[0]!, points[1]!, points[2]!),
        note: 'quadratic: ∫√(quadratic) in closed form',
      };
    }
  }
  return {
    result: null,
    note: 'cubic pieces: |P′| = √(quartic), an elliptic integral with no elementary closed form',
  };
}

/** The length table, see `MethodRow`. */
export function arcLengthMethods(
  curve: Curve,
  spec: CurveSpec,
  parametrization: ArcLengthParametrization,
  options: MethodOptions = DEFAULT_METHOD_OPTIONS,
): { rows: readonly MethodRow[]; reference: number } {
  const reference = referenceLength(curve);
  const row = (
    id: string,
    name: string,
    explanation: string,
    run: (() => MethodResult<number>) | null,
    note = '',
  ): MethodRow => {
    if (run === null) {
      return {
        id,
        name,
        explanation,
        value: null,
        error: null,
        errorEstimate: null,
        evaluations: null,
        microseconds: null,
        note,
      };
    }
    const { result, microseconds } = timed(run);
    return {
      id,
      name,
      explanation,
      value: result.value,
      error: Math.abs(result.value - reference),
      errorEstimate: result.errorEstimate,
      evaluations: totalEvaluations(result.evaluations),
      microseconds,
      note,
    };
  };
  const lastLength = (table: MethodResult<ArcLengthTable>): MethodResult<number> => ({
    value: table.value.lengths[table.value.lengths.length - 1] ?? 0,
    evaluations: table.evaluations,
    errorEstimate: table.errorEstimate,
  });
  const breakpoints = curve.breakpoints;
  const gaussPerSegment = (): MethodResult<number> => {
    const pieces: MethodResult<ArcLength>[] = [];
    for (let i = 0; i + 1 < breakpoints.length; i++) {
      pieces.push(
        gaussLegendreArcLength(
          curve,
          parameter(breakpoints[i]!),
          parameter(breakpoints[i + 1]!),
          options.gaussPoints,
        ),
      );
    }
    return {
      value: pieces.reduce((sum, r) => sum + r.value, 0),
      evaluations: sumEvaluations(pieces),
      errorEstimate: null,
    };
  };
  const analytic = analyticLength(spec);
  const rows: MethodRow[] = [
    row(
      'forward-differences',
      `Forward differences (${options.intervals} steps)`,
      'Supersample the curve at equal Δu and sum the chord lengths |P((i+1)Δu) − P(iΔu)|.',
      () => lastLength(forwardDifferenceTable(curve, options.intervals)),
    ),
    row(
      'adaptive-forward-differences',
      'Adaptive forward differences',
      'Add the midpoint of an interval where the sides A + B of the triangle differ too much from C.',
      () => lastLength(adaptiveForwardDifferenceTable(curve, { tolerance: 1e-6 })),
    ),
    row(
      'gauss-legendre',
      `Gauss–Legendre (${options.gaussPoints} points per segment)`,
      's ≈ Σ wᵢ |P′(uᵢ)|: unevenly spaced nodes give the greatest accuracy for the evaluations.',
      gaussPerSegment,
    ),
    row(
      'adaptive-gauss',
      'Adaptive Gauss–Legendre',
      'Split an interval in half and compare the halves with the whole; refine where they differ.',
      () => adaptiveGaussArcLength(curve, parameter(0), parameter(1), { tolerance: 1e-10 }),
    ),
    row(
      'analytic',
      'Analytic',
      's = ∫|dP/du| du in closed form: not always possible.',
      analytic.result ? () => analytic.result! : null,
      analytic.note,
    ),
    row(
      'parametrization',
      'Arc-length table of the app',
      'G(u) and G⁻¹(s) built once per curve; the motion and the beads use it.',
      // Timed as a fresh build: the queries after it cost no curve evaluation.
      () => {
        const built = createArcLengthParametrization(curve);
        return { value: built.length, evaluations: built.evaluations, errorEstimate: null };
      },
      `${parametrization.cells} cells${parametrization.cuspCells > 0 ? `, ${parametrization.cuspCells} at a cusp` : ''}; the time is the build, done once per curve`,
    ),
  ];
  return { rows, reference };
}

/** The u-given-s table at arc length `s` (scene units), see `RootRow`. */
export function parameterMethods(
  curve: Curve,
  parametrization: ArcLengthParametrization,
  s: number,
  options: MethodOptions = DEFAULT_METHOD_OPTIONS,
): { rows: readonly RootRow[]; reference: number } {
  const target = arcLength(s);
  const reference = bisectionParameter(curve, target, { tolerance: 1e-15 });
  const referenceU = reference.ok ? reference.value : parametrization.parameterAtArcLength(target);
  const reasons = {
    'left-domain': 'an iterate left [0, 1]: it is not on the curve',
    'zero-derivative': 'P′ ≈ 0 at an iterate: the step divides by zero',
    'no-convergence': 'no convergence within the iteration limit',
  } as const;
  const root = (
    id: string,
    name: string,
    explanation: string,
    run: () =>
      | ReturnType<typeof newtonRaphsonParameter>
      | { ok: true; value: Parameter; evaluations: Evaluations; iterations: number | null },
    note = '',
  ): RootRow => {
    const { result, microseconds } = timed(run);
    if (!result.ok) {
      return {
        id,
        name,
        explanation,
        u: null,
        error: null,
        iterations: result.iterations,
        evaluations: totalEvaluations(result.evaluations),
        microseconds,
        note: reasons[result.reason],
      };
    }
    return {
      id,
      name,
      explanation,
      u: result.value,
      error: Math.abs(result.value - referenceU),
      iterations: result.iterations,
      evaluations: totalEvaluations(result.evaluations),
      microseconds,
      note,
    };
  };
  const table = forwardDifferenceTable(curve, options.intervals).value;
  const rows = [
    root(
      'newton-raphson',
      'Newton–Raphson',
      'pₙ = pₙ₋₁ − f(pₙ₋₁)/f′(pₙ₋₁) with f = s − LEN(0, p), f′ = |P′(p)|: fast, but can leave the curve or divide by zero.',
      () => newtonRaphsonParameter(curve, target),
    ),
    root(
      'bisection',
      'Bisection',
      'Halve the bracket [0, 1] where s − LEN changes sign: it cannot fail, one bit per step.',
      () => bisectionParameter(curve, target),
    ),
    root(
      'safeguarded-newton',
      'Newton with subdivision',
      'Newton steps kept inside a bisection bracket: the lecture’s “use subdivision instead”.',
      () => safeguardedNewtonParameter(curve, target),
    ),
    root(
      'table-lookup',
      `Forward-difference table (${options.intervals} steps)`,
      'Look s up in the right-hand column and interpolate linearly for u.',
      () => ({
        ok: true as const,
        value: parameterFromTable(table, target).value,
        evaluations: { points: 0, firstDerivatives: 0, secondDerivatives: 0 },
        iterations: null,
      }),
      `after a table of ${options.intervals + 1} points`,
    ),
    root(
      'parametrization',
      'Arc-length table of the app',
      'An interpolant gives a first u, then Newton on the table’s own polynomial: no curve evaluation.',
      () => ({
        ok: true as const,
        value: parametrization.parameterAtArcLength(target),
        evaluations: { points: 0, firstDerivatives: 0, secondDerivatives: 0 },
        iterations: null,
      }),
      'after the table is built',
    ),
  ];
  return { rows, reference: referenceU };
}
