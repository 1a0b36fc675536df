/**
 * The lecture's general distance–time function: a curve through constraints ⟨tᵢ, sᵢ, vᵢ, aᵢ⟩
 * ("motion is specified as a series of constraints at specific times"), piecewise Hermite.
 *
 * - Between two keys the piece is the cubic Hermite interpolant of (sᵢ, vᵢ) and (sᵢ₊₁, vᵢ₊₁);
 *   where either key gives an acceleration it is the quintic Hermite interpolant of (s, v, a) at
 *   both ends (the standard quintic Hermite basis; its position-only part is 10u³ − 15u⁴ + 6u⁵).
 *   A quintic piece whose other key has no acceleration takes there the second derivative the
 *   cubic piece would have, so giving one aᵢ changes only the two pieces beside key i.
 * - A key without velocity (v = null) takes one from the data, with no finite differences of a
 *   function: the Catmull-Rom chord slope (sᵢ₊₁ − sᵢ₋₁)/(tᵢ₊₁ − tᵢ₋₁) inside, and the secant of
 *   the end interval at the first and last key. Both point the way the neighbouring keys go, but
 *   the cubic can still overshoot: `findBackwardMotion` reports where, `monotoneKeys` fixes it.
 * - Position and velocity are continuous at every key (C¹); acceleration is continuous at a key
 *   that gives aᵢ and whose both pieces are quintic.
 *
 * Domain: keys sorted by strictly increasing tᵢ (at least two), all numbers finite. Times are
 * normally in [0, 1]; outside [t₀, tₙ] the object waits at its first or last key (s held,
 * v = a = 0); t = NaN raises RangeError. Evaluation is exact to round-off (a few ulps of the polynomial's coefficients).
 */
import type { DistanceTime } from './distance-time';
import { derivativePolynomial, evaluatePolynomial, type Polynomial } from './polynomial';

/** One constraint ⟨t, s, v, a⟩; v or a null (or absent) lets the curve choose. */
export interface DistanceTimeKey {
  readonly t: number;
  readonly s: number;
  readonly v?: number | null;
  readonly a?: number | null;
}

/** A key as the curve uses it: the velocity resolved, the acceleration as given. */
export interface ResolvedKey {
  readonly t: number;
  readonly s: number;
  readonly v: number;
  readonly a: number | null;
}

/** One piece between keys i and i + 1: s(t) = Σ c_k u^k with u = (t − start)/(end − start). */
export interface HermitePiece {
  readonly start: number;
  readonly end: number;
  readonly degree: 3 | 5;
  readonly coefficients: Polynomial;
}

export interface GeneralDistanceTime extends DistanceTime {
  readonly keys: readonly ResolvedKey[];
  readonly pieces: readonly HermitePiece[];
}

export type KeyCheck =
  | { readonly ok: true }
  | {
      readonly ok: false;
      readonly reason: 'too-few-keys' | 'not-increasing' | 'not-finite';
      /** The offending key (the second of a pair for 'not-increasing'); −1 for 'too-few-keys'. */
      readonly index: number;
      readonly message: string;
    };

/** Check keys without throwing, for a UI that wants to say what is wrong. */
export function checkKeys(keys: readonly DistanceTimeKey[]): KeyCheck {
  if (keys.length < 2) {
    return { ok: false, reason: 'too-few-keys', index: -1, message: 'at least two keys needed' };
  }
  for (let i = 0; i < keys.length; i++) {
    const key = keys[i]!;
    const finite =
      Number.isFinite(key.t) &&
      Number.isFinite(key.s) &&
      (key.v == null || Number.isFinite(key.v)) &&
      (key.a == null || Number.isFinite(key.a));
    if (!finite) {
      return {
        ok: false,
        reason: 'not-finite',
        index: i,
        message: `key ${i} has a non-finite value`,
      };
    }
    if (i > 0 && !(key.t > keys[i - 1]!.t)) {
      return {
        ok: false,
        reason: 'not-increasing',
        index: i,
        message: `key ${i} (t = ${key.t}) is not later than key ${i - 1} (t = ${keys[i - 1]!.t})`,
      };
    }
  }
  return { ok: true };
}

/**
 * Velocities for keys that give none: Catmull-Rom chord slope inside, end-interval secant at the
 * ends (see the file comment). Given velocities are kept. Keys must pass `checkKeys`.
 */
export function resolveVelocities(keys: readonly DistanceTimeKey[]): number[] {
  const last = keys.length - 1;
  return keys.map((key, i) => {
    if (key.v != null) return key.v;
    const before = keys[Math.max(0, i - 1)]!;
    const after = keys[Math.min(last, i + 1)]!;
    return (after.s - before.s) / (after.t - before.t);
  });
}

/** Build the curve. Raises RangeError for keys that fail `checkKeys`. */
export function generalDistanceTime(keys: readonly DistanceTimeKey[]): GeneralDistanceTime {
  const check = checkKeys(keys);
  if (!check.ok) throw new RangeError(`distance–time keys: ${check.message}`);
  const velocities = resolveVelocities(keys);
  const resolved: ResolvedKey[] = keys.map((key, i) => ({
    t: key.t,
    s: key.s,
    v: velocities[i]!,
    a: key.a ?? null,
  }));
  const pieces: HermitePiece[] = [];
  for (let i = 0; i + 1 < resolved.length; i++) {
    pieces.push(hermitePiece(resolved[i]!, resolved[i + 1]!));
  }
  return createFromPieces(resolved, pieces);
}

/**
 * The Hermite piece between two keys (times in any unit, h = t₁ − t₀ > 0). In the local
 * parameter u the data are p(0) = s₀, p′(0) = h v₀, p″(0) = h² a₀ and the same at u = 1.
 */
export function hermitePiece(from: ResolvedKey, to: ResolvedKey): HermitePiece {
  const h = to.t - from.t;
  const p0 = from.s;
  const p1 = to.s;
  const d0 = h * from.v;
  const d1 = h * to.v;
  const c2Cubic = 3 * (p1 - p0) - 2 * d0 - d1;
  const c3Cubic = 2 * (p0 - p1) + d0 + d1;
  if (from.a == null && to.a == null) {
    return { start: from.t, end: to.t, degree: 3, coefficients: [p0, d0, c2Cubic, c3Cubic] };
  }
  // Second derivatives in u; a missing one is the cubic piece's, p″(0) = 2c₂, p″(1) = 2c₂ + 6c₃.
  const e0 = from.a != null ? h * h * from.a : 2 * c2Cubic;
  const e1 = to.a != null ? h * h * to.a : 2 * c2Cubic + 6 * c3Cubic;
  const jump = p1 - p0;
  return {
    start: from.t,
    end: to.t,
    degree: 5,
    coefficients: [
      p0,
      d0,
      e0 / 2,
      10 * jump - 6 * d0 - 4 * d1 - (3 * e0 - e1) / 2,
      -15 * jump + 8 * d0 + 7 * d1 + (3 * e0 - 2 * e1) / 2,
      6 * jump - 3 * d0 - 3 * d1 - (e0 - e1) / 2,
    ],
  };
}

function createFromPieces(
  keys: readonly ResolvedKey[],
  pieces: readonly HermitePiece[],
): GeneralDistanceTime {
  const velocityCoefficients = pieces.map((p) => derivativePolynomial(p.coefficients));
  const accelerationCoefficients = velocityCoefficients.map((c) => derivativePolynomial(c));
  const first = keys[0]!;
  const last = keys[keys.length - 1]!;
  /** Index of the piece holding t (right-hand piece at a key), or −1 / pieces.length outside. */
  const locate = (t: number): number => {
    if (t < first.t) return -1;
    if (t > last.t) return pieces.length;
    let low = 0;
    let high = pieces.length - 1;
    while (low < high) {
      const middle = (low + high + 1) >> 1;
      if (pieces[middle]!.start <= t) low = middle;
      else high = middle - 1;
    }
    return low;
  };
  const evaluate = (t: number, order: 0 | 1 | 2): number => {
    if (t !== t) throw new RangeError('time t must be a number, got NaN');
    const index = locate(t);
    if (index < 0) return order === 0 ? first.s : 0;
    if (index >= pieces.length) return order === 0 ? last.s : 0;
    const piece = pieces[index]!;
    const h = piece.end - piece.start;
    const u = (t - piece.start) / h;
    // At a key its own s and v are returned, so the curve meets its constraints exactly.
    const key = u === 0 ? keys[index] : u === 1 ? keys[index + 1] : undefined;
    if (order === 0) return key?.s ?? evaluatePolynomial(piece.coefficients, u);
    if (order === 1) return key?.v ?? evaluatePolynomial(velocityCoefficients[index]!, u) / h;
    return evaluatePolynomial(accelerationCoefficients[index]!, u) / (h * h);
  };
  const breakpoints = [...new Set([0, ...keys.map((k) => k.t).filter((t) => t > 0 && t < 1), 1])];
  return {
    kind: 'distance–time keys',
    keys,
    pieces,
    breakpoints,
    position: (t) => evaluate(t, 0),
    velocity: (t) => evaluate(t, 1),
    acceleration: (t) => evaluate(t, 2),
  };
}
