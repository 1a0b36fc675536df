/**
 * @internal What the three root finders for u given s share (the seed's "Finding u given s":
 * solve s − LEN(u₁, u) = 0): options, the checked inputs, and LEN between iterates by adaptive
 * Gaussian quadrature, accumulated from the last iterate so each step integrates only the short
 * stretch it moved.
 */
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import { ARC_LENGTH_RELATIVE_TOLERANCE, PARAMETER_TOLERANCE } from '../tolerance';
import { adaptiveSpeedIntegral, type QuadratureTally } from './adaptive-gauss';
import { locateSpeedMinima } from './cusps';
import { gaussLegendreRule, speedIntegral, type GaussLegendreRule } from './gauss-legendre';
import type { Evaluations } from './method-result';

export interface RootFinderOptions {
  /** u₁, where the arc length s is measured from (default 0). */
  readonly start?: number;
  /** The first iterate (default: the chord-proportional u₁ + (1 − u₁) s / LEN(u₁, 1)). */
  readonly initialGuess?: number;
  /** Stop when a step or the bracket is below this in u (default PARAMETER_TOLERANCE). */
  readonly tolerance?: number;
  /** Default 100. */
  readonly maxIterations?: number;
}

/** LEN(u₁, ·) with its evaluation count. */
export class ArcLengthFunction {
  firstDerivatives = 0;
  private readonly rule: GaussLegendreRule = gaussLegendreRule(5);
  private readonly tally: QuadratureTally = { value: 0, error: 0, firstDerivatives: 0 };
  /** LEN(u₁, 1), the most s can be. */
  readonly total: number;

  secondDerivatives = 0;
  /** Speed minima in (u₁, 1): every LEN is split there (see cusps.ts). */
  private readonly minima: readonly number[];

  constructor(
    readonly curve: Curve,
    readonly start: number,
  ) {
    const minima = locateSpeedMinima(curve, start, 1);
    this.minima = minima.parameters;
    this.firstDerivatives += minima.firstDerivatives;
    this.secondDerivatives += minima.secondDerivatives;
    this.total = this.between(start, 1);
    this.absoluteTolerance = ARC_LENGTH_RELATIVE_TOLERANCE * this.total;
  }

  /**
   * Once the total is known every LEN is asked to 1e-13 of it, absolutely: a short stretch next
   * to a cusp has a tiny, rounding-dominated speed that no relative tolerance of its own reaches.
   */
  private absoluteTolerance = 0;

  /** LEN(a, b), signed, to ARC_LENGTH_RELATIVE_TOLERANCE of LEN(u₁, 1). */
  between(a: number, b: number): number {
    const lo = Math.min(a, b);
    const hi = Math.max(a, b);
    if (!(hi > lo)) return 0;
    let sum = 0;
    let from = lo;
    for (const cusp of this.minima) {
      if (cusp > from && cusp < hi) {
        sum += this.smoothBetween(from, cusp);
        from = cusp;
      }
    }
    sum += this.smoothBetween(from, hi);
    return b < a ? -sum : sum;
  }

  private smoothBetween(lo: number, hi: number): number {
    const scale = speedIntegral(this.curve, lo, hi, this.rule);
    const tally = this.tally;
    tally.value = 0;
    tally.firstDerivatives = this.rule.points;
    adaptiveSpeedIntegral(
      this.curve,
      lo,
      hi,
      this.rule,
      Math.max(ARC_LENGTH_RELATIVE_TOLERANCE * scale, this.absoluteTolerance),
      50,
      tally,
    );
    this.firstDerivatives += tally.firstDerivatives;
    return tally.value;
  }

  speed(u: number): number {
    this.firstDerivatives += 1;
    const d = this.curve.firstDerivative(u);
    return Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  }

  get evaluations(): Evaluations {
    return {
      points: 0,
      firstDerivatives: this.firstDerivatives,
      secondDerivatives: this.secondDerivatives,
    };
  }
}

export interface CheckedRootInputs {
  readonly start: number;
  readonly tolerance: number;
  readonly maxIterations: number;
}

export function checkRootInputs(s: number, options: RootFinderOptions): CheckedRootInputs {
  requireFinite(s, 's');
  const start = requireFinite(options.start ?? 0, 'start');
  if (options.initialGuess !== undefined) requireFinite(options.initialGuess, 'initialGuess');
  return {
    start: Math.min(Math.max(start, 0), 1),
    tolerance: requireFinite(options.tolerance ?? PARAMETER_TOLERANCE, 'tolerance'),
    maxIterations: Math.max(1, Math.floor(options.maxIterations ?? 100)),
  };
}

/** The chord-proportional first iterate for s ∈ [0, total]. */
export const proportionalGuess = (start: number, s: number, total: number): number =>
  total > 0 ? start + (1 - start) * Math.min(Math.max(s / total, 0), 1) : start;
