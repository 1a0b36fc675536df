/**
 * Where a keyed distance–time curve runs backwards (v < 0): the lecture's warning that fitting
 * velocities to fixed constraints may give "reverse velocity to fit the time constraints".
 *
 * Algorithm: on each Hermite piece v(t) is a polynomial of degree 2 (cubic piece) or 4 (quintic).
 * Its real roots in the piece are isolated exactly through the roots of its derivative
 * (`rootsInUnitInterval`, bisection to the last bit), so no dip is missed, however narrow; each
 * stretch between roots where v < −REVERSE_SPEED_TOLERANCE is reported with its slowest point.
 * Stretches that meet at a key are merged. Cost O(pieces · degree²).
 */
import { REVERSE_SPEED_TOLERANCE } from '../tolerance';
import type { GeneralDistanceTime } from './general-distance-time';
import { derivativePolynomial, evaluatePolynomial, rootsInUnitInterval } from './polynomial';

export interface BackwardInterval {
  /** Times (same units as the keys) where the object starts and stops running backwards. */
  readonly start: number;
  readonly end: number;
  /** The most negative velocity in the interval and when it occurs. */
  readonly minimumVelocity: number;
  readonly timeOfMinimum: number;
  /**
   * 'keys': the positions themselves go back (sᵢ₊₁ < sᵢ), no choice of velocities can avoid it;
   * 'velocities': the keys go forward but the tangents overshoot; `monotoneKeys` removes it.
   */
  readonly cause: 'keys' | 'velocities';
  /** Indices of the pieces (piece i joins key i and key i + 1) the interval lies in. */
  readonly pieces: readonly number[];
}

export function findBackwardMotion(curve: GeneralDistanceTime): BackwardInterval[] {
  const found: BackwardInterval[] = [];
  curve.pieces.forEach((piece, index) => {
    const h = piece.end - piece.start;
    const velocity = derivativePolynomial(piece.coefficients);
    const acceleration = derivativePolynomial(velocity);
    // Work in u with v scaled by h, so the tolerance applies to the speed in time units.
    const tolerance = REVERSE_SPEED_TOLERANCE * h;
    const roots = [0, ...rootsInUnitInterval(velocity), 1];
    const critical = rootsInUnitInterval(acceleration);
    const keysGoBack = curve.keys[index + 1]!.s < curve.keys[index]!.s;
    for (let i = 0; i + 1 < roots.length; i++) {
      const low = roots[i]!;
      const high = roots[i + 1]!;
      const candidates = [
        low,
        high,
        0.5 * (low + high),
        ...critical.filter((u) => u > low && u < high),
      ];
      let minimumU = low;
      let minimum = Infinity;
      for (const u of candidates) {
        const value = evaluatePolynomial(velocity, u);
        if (value < minimum) {
          minimum = value;
          minimumU = u;
        }
      }
      if (!(minimum < -tolerance)) continue;
      const interval: BackwardInterval = {
        start: piece.start + low * h,
        end: piece.start + high * h,
        minimumVelocity: minimum / h,
        timeOfMinimum: piece.start + minimumU * h,
        cause: keysGoBack ? 'keys' : 'velocities',
        pieces: [index],
      };
      const previous = found[found.length - 1];
      if (previous !== undefined && previous.end === interval.start) {
        const lower = interval.minimumVelocity < previous.minimumVelocity ? interval : previous;
        found[found.length - 1] = {
          start: previous.start,
          end: interval.end,
          minimumVelocity: lower.minimumVelocity,
          timeOfMinimum: lower.timeOfMinimum,
          cause: previous.cause === 'keys' || interval.cause === 'keys' ? 'keys' : 'velocities',
          pieces: [...new Set([...previous.pieces, index])],
        };
      } else {
        found.push(interval);
      }
    }
  });
  return found;
}
