/**
 * CSS `cubic-bezier(x1, y1, x2, y2)` easing, evaluated as browsers do (CSS Easing Functions
 * Level 1 §2.2; WebKit's UnitBezier.h, Chromium's gfx::CubicBezier): the curve from (0, 0) to
 * (1, 1) with control points (x1, y1), (x2, y2), whose x is time and y progress. For a time t
 * solve x(u) = t for the curve parameter u, then progress = y(u).
 *
 * `progress(time)` is Chromium's solver, step for step (ui/gfx/geometry/cubic_bezier.{h,cc},
 * `CubicBezier::Solve`, which Blink's CubicBezierTimingFunction::Evaluate calls): a first guess by
 * linear interpolation in 11 samples of x(u) at u = 0.1·i, at most 4 Newton steps on x(u) − t
 * that stop when |x(u) − t| < ε = 1e-7 or |x′(u)| < 1e-7, then bisection in the sample bracket
 * starting from Newton's last iterate, until |x(u) − t| < ε; times outside [0, 1] extrapolate
 * linearly with Chromium's end gradients. The same arithmetic in the same order gives the same
 * doubles: the browser test (tests/browser/css-easing.test.ts) finds it equal to Chromium's
 * `getComputedTiming().progress` to 1e-6 on 24 curves × 51 times (observed ≤ 7e-13). Its own
 * error against the exact curve is that of an x off by up to 1e-7, |Δy| ≈ 1e-7·|dy/dx|: 1.2e-4
 * for cubic-bezier(0, 1, 0, 1) at t = 1e-5, beside its vertical tangent.
 *
 * The DistanceTime methods solve on the clamped time to the last bits of u (a guarded
 * Newton–bisection, `solveParameter` to |x(u) − t| < CSS_BEZIER_EXACT_EPSILON, then safeguarded
 * Newton to a relative step of 4 ulps), so s, v = y′/x′ and a = (y″x′ − y′x″)/x′³ agree to
 * round-off, also at tiny t beside a vertical tangent. x1, x2 ∈ [0, 1] make x(u) non-decreasing, so the root is unique.
 *
 * Vertical tangents: x′(u) = 0 only at u = 0 (x1 = 0), u = 1 (x2 = 1) or u = ½ (x1 = 1, x2 = 0).
 * There the velocity and acceleration are their limits along the curve (Taylor expansion at u,
 * exact): finite when y flattens as fast as x, otherwise ±Infinity; the plots must clip.
 */
import { requireFinite } from '../errors';
import { CSS_BEZIER_BROWSER_EPSILON, CSS_BEZIER_EXACT_EPSILON } from '../tolerance';
import { checkedTime, type DistanceTime } from './distance-time';

export interface CubicBezierPoints {
  readonly x1: number;
  readonly y1: number;
  readonly x2: number;
  readonly y2: number;
}

export interface CssCubicBezier extends DistanceTime, CubicBezierPoints {
  /** What a browser shows at `time` (any real time: outside [0, 1] it extrapolates). */
  progress(time: number): number;
  /** The curve parameter u with x(u) = time, time ∈ [0, 1], to |x(u) − time| < epsilon. */
  solveParameter(time: number, epsilon?: number): number;
}

const SPLINE_SAMPLES = 11;
const NEWTON_ITERATIONS = 4;

/** Raises RangeError unless all four numbers are finite and x1, x2 ∈ [0, 1] (CSS's rule). */
export function requireCubicBezierPoints(points: CubicBezierPoints): void {
  requireFinite(points.x1, 'x1');
  requireFinite(points.y1, 'y1');
  requireFinite(points.x2, 'x2');
  requireFinite(points.y2, 'y2');
  if (!(points.x1 >= 0 && points.x1 <= 1 && points.x2 >= 0 && points.x2 <= 1)) {
    throw new RangeError(
      `cubic-bezier x1 and x2 must lie in [0, 1], got x1 = ${points.x1}, x2 = ${points.x2}`,
    );
  }
}

export function cssCubicBezier(x1: number, y1: number, x2: number, y2: number): CssCubicBezier {
  requireCubicBezierPoints({ x1, y1, x2, y2 });
  // Power-basis coefficients: x(u) = ((ax u + bx) u + cx) u, likewise y.
  const cx = 3 * x1;
  const bx = 3 * (x2 - x1) - cx;
  const ax = 1 - cx - bx;
  const cy = 3 * y1;
  const by = 3 * (y2 - y1) - cy;
  const ay = 1 - cy - by;
  const sampleX = (u: number) => ((ax * u + bx) * u + cx) * u;
  const sampleY = (u: number) => ((ay * u + by) * u + cy) * u;
  const derivativeX = (u: number) => (3 * ax * u + 2 * bx) * u + cx;
  const derivativeY = (u: number) => (3 * ay * u + 2 * by) * u + cy;
  // Chromium's samples, at u = i·Δ with Δ = 0.1 (not i/10: the doubles differ in the last bit).
  const sampleStep = 1 / (SPLINE_SAMPLES - 1);
  const samples = Array.from({ length: SPLINE_SAMPLES }, (_, i) => sampleX(i * sampleStep));

  /** Chromium's CubicBezier::SolveCurveX with ε = kBezierEpsilon, statement for statement. */
  const browserParameter = (time: number): number => {
    const epsilon = CSS_BEZIER_BROWSER_EPSILON;
    // Chromium leaves the bracket unset when time lies above the last sample (round-off at
    // time = 1); Newton then returns at once, so [0, 1] here changes nothing.
    let low = 0;
    let high = 1;
    let u = time;
    for (let i = 1; i < SPLINE_SAMPLES; i++) {
      if (time <= samples[i]!) {
        high = sampleStep * i;
        low = high - sampleStep;
        u = low + ((high - low) * (time - samples[i - 1]!)) / (samples[i]! - samples[i - 1]!);
        break;
      }
    }
    let error = 0;
    for (let i = 0; i < NEWTON_ITERATIONS; i++) {
      error = sampleX(u) - time;
      if (Math.abs(error) < epsilon) return u;
      const slope = derivativeX(u);
      if (Math.abs(slope) < epsilon) break;
      u = u - error / slope;
    }
    if (Math.abs(error) < epsilon) return u;
    // Bisection from Newton's last iterate. Chromium loops while low < high; the cap (never
    // reached with ε = 1e-7, where ~30 halvings suffice) only guards against a stall.
    for (let i = 0; i < 1100 && low < high; i++) {
      const x = sampleX(u);
      if (Math.abs(x - time) < epsilon) return u;
      if (time > x) low = u;
      else high = u;
      u = (high + low) * 0.5;
    }
    return u;
  };

  const solveParameter = (time: number, epsilon = CSS_BEZIER_BROWSER_EPSILON): number => {
    let sample = 1;
    while (sample < SPLINE_SAMPLES - 1 && !(time <= samples[sample]!)) sample++;
    let low = (sample - 1) * sampleStep;
    let high = sample * sampleStep;
    const xLow = samples[sample - 1]!;
    const xHigh = samples[sample]!;
    let u =
      Math.abs(xHigh - xLow) > Number.EPSILON
        ? low + ((time - xLow) * (high - low)) / (xHigh - xLow)
        : low;
    for (let i = 0; i < NEWTON_ITERATIONS; i++) {
      const error = sampleX(u) - time;
      if (Math.abs(error) < epsilon) return u;
      const slope = derivativeX(u);
      if (Math.abs(slope) < Number.EPSILON) break;
      u -= error / slope;
    }
    // Bisection in the sample bracket; the bound on the loop guards against an ε below round-off.
    u = 0.5 * (low + high);
    for (let i = 0; i < 200 && low < high; i++) {
      const x = sampleX(u);
      if (Math.abs(x - time) < epsilon) return u;
      if (time > x) low = u;
      else high = u;
      const middle = 0.5 * (low + high);
      if (middle === u) break;
      u = middle;
    }
    return u;
  };

  // Chromium's end gradients for extrapolation outside [0, 1].
  const startGradient =
    x1 > 0 ? y1 / x1 : y1 === 0 && x2 > 0 ? y2 / x2 : y1 === 0 && y2 === 0 ? 1 : 0;
  const endGradient =
    x2 < 1
      ? (y2 - 1) / (x2 - 1)
      : y2 === 1 && x1 < 1
        ? (y1 - 1) / (x1 - 1)
        : y2 === 1 && y1 === 1
          ? 1
          : 0;

  const progress = (time: number): number => {
    requireFinite(time, 'time');
    if (time < 0) return startGradient * time;
    if (time > 1) return 1 + endGradient * (time - 1);
    return sampleY(browserParameter(time));
  };

  /**
   * u(t) to the last bits of u, for the DistanceTime methods: from `solveParameter`'s answer
   * (|x(u) − t| < CSS_BEZIER_EXACT_EPSILON, absolute), Newton steps safeguarded by the bracket
   * x(low) < t < x(high) (bisection where a step would leave it) until a step is below 4 ulps of
   * u. The absolute test alone is not enough beside a vertical tangent at a tiny t: with x = u³
   * it accepts any u < 7e-6 for t < 4e-16. Usually 0–2 extra steps; bisection from the bracket
   * [0, 1] reaches any double in ≤ 1100 halvings (the cap).
   */
  const parameterAt = (time: number): number => {
    const t = checkedTime(time);
    if (t === 0) return 0;
    if (t === 1) return 1;
    let u = solveParameter(t, CSS_BEZIER_EXACT_EPSILON);
    let low = 0;
    let high = 1;
    for (let i = 0; i < 1100; i++) {
      const error = sampleX(u) - t;
      if (error === 0) return u;
      if (error < 0) low = u;
      else high = u;
      let next = u - error / derivativeX(u);
      if (!(next > low && next < high)) next = 0.5 * (low + high);
      if (Math.abs(next - u) <= 4 * Number.EPSILON * u || next === low || next === high)
        return next;
      u = next;
    }
    return u;
  };

  const xTaylor = (u: number) => [sampleX(u), derivativeX(u), 3 * ax * u + bx, ax];
  const yTaylor = (u: number) => [sampleY(u), derivativeY(u), 3 * ay * u + by, ay];

  return {
    kind: 'CSS cubic-bezier',
    x1,
    y1,
    x2,
    y2,
    breakpoints: [0, 1],
    progress,
    solveParameter,
    position: (t) => sampleY(parameterAt(t)),
    velocity(t) {
      const u = parameterAt(t);
      const dx = derivativeX(u);
      if (dx !== 0) return derivativeY(u) / dx;
      return limitAtVerticalTangent(xTaylor(u), yTaylor(u), u === 1 ? -1 : 1, 1);
    },
    acceleration(t) {
      const u = parameterAt(t);
      const dx = derivativeX(u);
      if (dx !== 0) {
        const ddx = 6 * ax * u + 2 * bx;
        const ddy = 6 * ay * u + 2 * by;
        return (ddy * dx - derivativeY(u) * ddx) / (dx * dx * dx);
      }
      return limitAtVerticalTangent(xTaylor(u), yTaylor(u), u === 1 ? -1 : 1, 2);
    },
  };
}

/**
 * dy/dx (order 1) or d²y/dx² (order 2) in the limit δ → 0 along the curve, at a u where
 * x′(u) = 0. With X(δ) = Σ xₖ δᵏ and Y(δ) = Σ yₖ δᵏ the Taylor expansions there (exact: cubics),
 * the ratio y′/x′ or (y″x′ − y′x″)/x′³ is a ratio of polynomials in δ, and its limit is decided
 * by the lowest-order nonzero terms. `direction` is the side approached from (+1 right, −1 left).
 */
function limitAtVerticalTangent(
  xCoefficients: readonly number[],
  yCoefficients: readonly number[],
  direction: 1 | -1,
  order: 1 | 2,
): number {
  const derivative = (c: readonly number[]) => c.slice(1).map((value, k) => (k + 1) * value);
  const multiply = (a: readonly number[], b: readonly number[]) => {
    const product = new Array<number>(a.length + b.length - 1).fill(0);
    a.forEach((ai, i) => b.forEach((bj, j) => (product[i + j]! += ai * bj)));
    return product;
  };
  const subtract = (a: readonly number[], b: readonly number[]) =>
    Array.from({ length: Math.max(a.length, b.length) }, (_, k) => (a[k] ?? 0) - (b[k] ?? 0));
  const xPrime = derivative(xCoefficients);
  const yPrime = derivative(yCoefficients);
  let numerator: number[];
  let denominator: number[];
  if (order === 1) {
    numerator = yPrime;
    denominator = xPrime;
  } else {
    numerator = subtract(
      multiply(derivative(yPrime), xPrime),
      multiply(yPrime, derivative(xPrime)),
    );
    denominator = multiply(multiply(xPrime, xPrime), xPrime);
  }
  const lowest = (c: readonly number[]) => c.findIndex((value) => value !== 0);
  const n = lowest(numerator);
  const d = lowest(denominator);
  if (n < 0) return 0;
  // x(u) is never constant (x(0) = 0, x(1) = 1), so the denominator has a nonzero term.
  const ratio = numerator[n]! / denominator[d]!;
  if (n > d) return 0;
  if (n === d) return ratio;
  const sign = Math.sign(ratio) * (direction === -1 && (d - n) % 2 === 1 ? -1 : 1);
  return sign * Infinity;
}
