/**
 * The CSS cubic-bezier nearest to any distance–time function, for export to a course page.
 *
 * Least squares: minimize E(θ) = Σⱼ (Y(tⱼ; θ) − s(tⱼ))² over θ = (x1, y1, x2, y2) with x1, x2 ∈
 * [0, 1], at the midpoints tⱼ = (j + ½)/m of m equal steps (so E/m is the midpoint rule for
 * ∫₀¹ (Y − s)² dt, error O(1/m²)). Y(t; θ) is the CSS curve's progress, y(u) where x(u) = t.
 * Solver: Levenberg–Marquardt (Moré 1978 scaling, diag(JᵀJ)) with steps projected onto the
 * feasible set (x1, x2 ∈ [0, 1]; with `monotone`, also 0 ≤ y1 ≤ y2 ≤ 1),
 * from several starts — the cubic Hermite match of the end speeds (x1 = ⅓, y1 = v(0)/3, x2 = ⅔,
 * y2 = 1 − v(1)/3, exact when s is a cubic polynomial with s(0) = 0, s(1) = 1) and the five CSS
 * keywords — keeping the best. The Jacobian is exact, by implicit differentiation of x(u) = t:
 * ∂u/∂xₖ = −(∂x/∂xₖ)/x′(u), ∂Y/∂xₖ = y′(u) ∂u/∂xₖ, ∂Y/∂yₖ = the Bernstein weight of yₖ.
 *
 * A local method: it finds a least-squares point, not provably the global one (the starts make
 * a miss unlikely). A cubic-bezier always runs from 0 to 1, so a function ending elsewhere is fitted
 * as well as it can be; the errors say how well.
 */
import { CSS_BEZIER_EXACT_EPSILON } from '../tolerance';
import { cssCubicBezier, type CubicBezierPoints } from './css-cubic-bezier';
import { CSS_EASING_KEYWORDS, formatCssEasing, parseCssEasing } from './css-text';
import { isMonotone } from './analysis';
import type { DistanceTime } from './distance-time';

export interface CssFit {
  /** The fitted control points, unrounded. */
  readonly points: CubicBezierPoints;
  /** √(E/m): root-mean-square error in s over the sample times. */
  readonly rmsError: number;
  /** Largest |Y(tⱼ) − s(tⱼ)| over the sample times. */
  readonly maxError: number;
}

export interface CssFitOptions {
  /** Number m of sample times (default 100). */
  readonly samples?: number;
  /** Levenberg–Marquardt iterations per start (default 60). */
  readonly iterations?: number;
  /**
   * Keep 0 ≤ y1 ≤ y2 ≤ 1, so the Bernstein coefficients 3y1, 3(y2 − y1), 3(1 − y2) of y′ are
   * ≥ 0 and the exported ease never runs backwards (a sufficient condition). By default on when
   * the source itself never runs backwards (`isMonotone`).
   */
  readonly monotone?: boolean;
}

export function fitCssCubicBezier(source: DistanceTime, options: CssFitOptions = {}): CssFit {
  const m = Math.max(8, Math.floor(options.samples ?? 100));
  const iterations = options.iterations ?? 60;
  const monotone = options.monotone ?? isMonotone(source);
  const project = projection(monotone);
  const yBounds = monotone ? ([0, 1] as const) : ([-Infinity, Infinity] as const);
  const bounds = [[0, 1] as const, yBounds, [0, 1] as const, yBounds];
  const times = Array.from({ length: m }, (_, j) => (j + 0.5) / m);
  const targets = times.map((t) => source.position(t));

  const startSpeed = finiteOr(source.velocity(0), 1);
  const endSpeed = finiteOr(source.velocity(1), 1);
  const starts: number[][] = [
    [1 / 3, startSpeed / 3, 2 / 3, 1 - endSpeed / 3],
    ...Object.values(CSS_EASING_KEYWORDS).map((p) => [p.x1, p.y1, p.x2, p.y2]),
  ];

  let best: { theta: number[]; cost: number } | null = null;
  for (const start of starts) {
    const result = levenbergMarquardt(project(start), times, targets, iterations, project, bounds);
    if (best === null || result.cost < best.cost) best = result;
  }
  const theta = best!.theta;
  const curve = cssCubicBezier(theta[0]!, theta[1]!, theta[2]!, theta[3]!);
  let maxError = 0;
  times.forEach((t, j) => {
    maxError = Math.max(maxError, Math.abs(curve.position(t) - targets[j]!));
  });
  return {
    points: { x1: theta[0]!, y1: theta[1]!, x2: theta[2]!, y2: theta[3]! },
    rmsError: Math.sqrt(best!.cost / m),
    maxError,
  };
}

/** What a "copy as CSS" button needs: the text to paste and how far it is from the source. */
export interface CubicBezierEasing {
  /** `cubic-bezier(0.364, 0, 0.636, 1)` or a keyword, as `formatCssEasing` writes it. */
  readonly text: string;
  /** The control points as written in `text` (rounded to `decimals`). */
  readonly points: CubicBezierPoints;
  /**
   * The largest |progress(t) − s(t)| of the written curve, as a browser evaluates it
   * (`cssCubicBezier(…).progress`), over the 1,001 times t = 0, 0.001, …, 1.
   */
  readonly maxError: number;
  /** The root-mean-square of the same differences. */
  readonly rmsError: number;
}

/**
 * The nearest CSS `cubic-bezier()` to any distance–time function, written for pasting: the fit
 * of `fitCssCubicBezier` (same options), rounded to `decimals` places (default 3, as hand-written
 * CSS has), with its error measured on what was written. A cubic-bezier has one shape (an
 * S-curve at most): a function with several phases or that overshoots and returns is matched
 * only roughly, and `maxError` says how roughly; `linearEasingFor` meets any stated error.
 */
export function cubicBezierEasingFor(
  source: DistanceTime,
  options: CssFitOptions & { readonly decimals?: number } = {},
): CubicBezierEasing {
  const fit = fitCssCubicBezier(source, options);
  const text = formatCssEasing(fit.points, { decimals: options.decimals ?? 3 });
  const parsed = parseCssEasing(text);
  // The fit keeps x1, x2 in [0, 1] and rounding keeps them there, so the text always parses.
  const points = parsed.ok ? parsed.points : fit.points;
  const written = cssCubicBezier(points.x1, points.y1, points.x2, points.y2);
  let maxError = 0;
  let sumOfSquares = 0;
  const count = 1001;
  for (let i = 0; i < count; i++) {
    const t = i / (count - 1);
    const difference = Math.abs(written.progress(t) - source.position(t));
    maxError = Math.max(maxError, difference);
    sumOfSquares += difference * difference;
  }
  return { text, points, maxError, rmsError: Math.sqrt(sumOfSquares / count) };
}

const finiteOr = (value: number, fallback: number) => (Number.isFinite(value) ? value : fallback);

const clampUnit = (value: number) => Math.min(1, Math.max(0, value));

/**
 * The feasible set's projection: x1, x2 clamped to [0, 1]; with `monotone` also (y1, y2) onto
 * {0 ≤ y1 ≤ y2 ≤ 1} (a crossed pair goes to its mean first, then both are clamped).
 */
function projection(monotone: boolean): (theta: readonly number[]) => number[] {
  return (theta) => {
    let [x1, y1, x2, y2] = theta as [number, number, number, number];
    x1 = clampUnit(x1);
    x2 = clampUnit(x2);
    if (monotone) {
      if (y1 > y2) y1 = y2 = 0.5 * (y1 + y2);
      y1 = clampUnit(y1);
      y2 = clampUnit(y2);
    }
    return [x1, y1, x2, y2];
  };
}

/** Residuals and Jacobian rows at θ; the residual is Y(tⱼ; θ) − s(tⱼ). */
function residualsAndJacobian(
  theta: readonly number[],
  times: readonly number[],
  targets: readonly number[],
): { residuals: number[]; jacobian: number[][]; cost: number } {
  const [x1, y1, x2, y2] = theta as [number, number, number, number];
  const curve = cssCubicBezier(x1, y1, x2, y2);
  const residuals: number[] = [];
  const jacobian: number[][] = [];
  let cost = 0;
  times.forEach((t, j) => {
    const u = curve.solveParameter(t, CSS_BEZIER_EXACT_EPSILON);
    const w = 1 - u;
    const b1 = 3 * u * w * w;
    const b2 = 3 * u * u * w;
    const y = b1 * y1 + b2 * y2 + u * u * u;
    const dx = 3 * w * w * x1 + 6 * u * w * (x2 - x1) + 3 * u * u * (1 - x2);
    const dy = 3 * w * w * y1 + 6 * u * w * (y2 - y1) + 3 * u * u * (1 - y2);
    // x′ vanishes only at a vertical tangent; there the x-derivatives are dropped (set to 0).
    const slope = dx > 0 ? dy / dx : 0;
    const residual = y - targets[j]!;
    residuals.push(residual);
    jacobian.push([-slope * b1, b1, -slope * b2, b2]);
    cost += residual * residual;
  });
  return { residuals, jacobian, cost };
}

function levenbergMarquardt(
  start: number[],
  times: readonly number[],
  targets: readonly number[],
  iterations: number,
  project: (theta: readonly number[]) => number[],
  bounds: readonly (readonly [number, number])[],
): { theta: number[]; cost: number } {
  let theta = start;
  let current = residualsAndJacobian(theta, times, targets);
  let damping = 1e-3;
  for (let iteration = 0; iteration < iterations; iteration++) {
    const normal = [0, 1, 2, 3].map(() => [0, 0, 0, 0]);
    const gradient = [0, 0, 0, 0];
    current.jacobian.forEach((row, j) => {
      for (let a = 0; a < 4; a++) {
        gradient[a]! += row[a]! * current.residuals[j]!;
        for (let b = 0; b < 4; b++) normal[a]![b]! += row[a]! * row[b]!;
      }
    });
    // Active set: a parameter on a bound that the descent direction −g pushes outwards is held
    // fixed for this iteration, so the other parameters get full Gauss–Newton steps.
    const active = theta.map((value, k) => {
      const [low, high] = bounds[k]!;
      return (value <= low && gradient[k]! > 0) || (value >= high && gradient[k]! < 0);
    });
    let improved = false;
    for (let attempt = 0; attempt < 12 && !improved; attempt++) {
      const system = normal.map((row, a) =>
        row.map((value, b) =>
          active[a] || active[b]
            ? a === b
              ? 1
              : 0
            : a === b
              ? value + damping * Math.max(value, 1e-12)
              : value,
        ),
      );
      const step = solveSmall(
        system,
        gradient.map((g, k) => (active[k] ? 0 : -g)),
      );
      if (step === null) {
        damping *= 4;
        continue;
      }
      const candidate = project(theta.map((value, k) => value + step[k]!));
      // A step that the projection (or round-off) cancels: a constrained stationary point.
      const moved = Math.max(...candidate.map((value, k) => Math.abs(value - theta[k]!)));
      if (!(moved > 1e-13)) return { theta, cost: current.cost };
      const trial = residualsAndJacobian(candidate, times, targets);
      if (trial.cost < current.cost) {
        const gain = current.cost - trial.cost;
        theta = candidate;
        current = trial;
        damping = Math.max(damping / 3, 1e-12);
        improved = true;
        if (gain <= 1e-15 * (1 + current.cost)) return { theta, cost: current.cost };
      } else {
        damping *= 4;
      }
    }
    if (!improved) break;
  }
  return { theta, cost: current.cost };
}

/** Gaussian elimination with partial pivoting for the 4×4 damped system; null if singular. */
function solveSmall(matrix: number[][], rhs: number[]): number[] | null {
  const n = rhs.length;
  const a = matrix.map((row, i) => [...row, rhs[i]!]);
  for (let column = 0; column < n; column++) {
    let pivot = column;
    for (let row = column + 1; row < n; row++) {
      if (Math.abs(a[row]![column]!) > Math.abs(a[pivot]![column]!)) pivot = row;
    }
    if (!(Math.abs(a[pivot]![column]!) > 1e-300)) return null;
    [a[column], a[pivot]] = [a[pivot]!, a[column]!];
    for (let row = column + 1; row < n; row++) {
      const factor = a[row]![column]! / a[column]![column]!;
      for (let k = column; k <= n; k++) a[row]![k]! -= factor * a[column]![k]!;
    }
  }
  const solution = new Array<number>(n).fill(0);
  for (let row = n - 1; row >= 0; row--) {
    let sum = a[row]![n]!;
    for (let k = row + 1; k < n; k++) sum -= a[row]![k]! * solution[k]!;
    solution[row] = sum / a[row]![row]!;
  }
  return solution;
}
