/**
 * Reparametrization of an orientation curve to constant angular speed: the lecture's arc-length
 * reparametrization carried over to rotations. The "arc length" of a rotation path is the angle
 * turned, A(t) = ∫ |ω(τ)| dτ from the start (twice the arc length of the quaternion path on S³);
 * the reparametrized curve is q(A⁻¹(A_total·(t − t₀)/(t₁ − t₀))), which visits the same
 * orientations in the same order and turns by equal angles in equal times.
 */
import {
  ANGLE_TURNED_ABSOLUTE_TOLERANCE,
  ARC_LENGTH_RELATIVE_TOLERANCE,
  PARAMETER_TOLERANCE,
} from '../tolerance';
import type { Vec3 } from '../vector';
import type { OrientationCurve } from './orientation-curve';

// 5-point Gauss–Legendre on [−1, 1] (exact for polynomials of degree ≤ 9): nodes 0 and
// ±⅓√(5 ∓ 2√(10/7)), weights 128/225 and (322 ± 13√70)/900.
const INNER_NODE = Math.sqrt(5 - 2 * Math.sqrt(10 / 7)) / 3;
const OUTER_NODE = Math.sqrt(5 + 2 * Math.sqrt(10 / 7)) / 3;
const INNER_WEIGHT = (322 + 13 * Math.sqrt(70)) / 900;
const OUTER_WEIGHT = (322 - 13 * Math.sqrt(70)) / 900;
const NODES = [0, -INNER_NODE, INNER_NODE, -OUTER_NODE, OUTER_NODE] as const;
const WEIGHTS = [128 / 225, INNER_WEIGHT, INNER_WEIGHT, OUTER_WEIGHT, OUTER_WEIGHT] as const;

/** Deepest bisection of one interval in the adaptive quadrature (interval ≥ 2⁻³⁰ of a segment). */
const MAXIMUM_DEPTH = 30;
/**
 * Most leaves per piece between breakpoints: a safety net for speeds no tolerance can satisfy
 * (a non-integrable spike); smooth pieces need a few dozen.
 */
const MAXIMUM_LEAVES_PER_PIECE = 4096;
/** Newton steps in the inversion; each at least halves a bracket, so 60 reach any double. */
const MAXIMUM_INVERSION_STEPS = 60;

interface Leaf {
  readonly start: number;
  readonly end: number;
  /** A(start). */
  readonly angleBefore: number;
}

/** The angle turned, A(t), tabulated: what the inversion needs. */
export interface AngleTable {
  readonly leaves: readonly Leaf[];
  /** A(endTime), radians. */
  readonly totalAngle: number;
}

/**
 * |ω(t)|. The quadrature nodes are interior to each piece, so the one-sided choice at breakpoints
 * never matters here.
 */
const angularSpeedOf =
  (curve: OrientationCurve) =>
  (time: number): number => {
    const w = curve.angularVelocity(time);
    return Math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  };

const gaussLegendre = (speed: (time: number) => number, start: number, end: number): number => {
  const half = (end - start) / 2;
  const middle = (start + end) / 2;
  let sum = 0;
  for (let i = 0; i < 5; i += 1) {
    sum += (WEIGHTS[i] as number) * speed(middle + half * (NODES[i] as number));
  }
  return sum * half;
};

/**
 * A(t) by adaptive 5-point Gauss–Legendre on each piece between breakpoints (where |ω| may
 * jump): an interval is accepted when the rule on it and the sum over its halves agree within the
 * relative tolerance ARC_LENGTH_RELATIVE_TOLERANCE of the piece's angle, or the absolute
 * ANGLE_TURNED_ABSOLUTE_TOLERANCE (error O(h¹⁰) per interval for a smooth speed; kinks of |ω|
 * where ω passes through 0 are refined to MAXIMUM_DEPTH, at most MAXIMUM_LEAVES_PER_PIECE leaves).
 * Units: radians. The curve's speed must be finite.
 */
export function angleTable(curve: OrientationCurve): AngleTable {
  const speed = angularSpeedOf(curve);
  const leaves: Leaf[] = [];
  let total = 0;
  const points = curve.breakpoints;
  for (let piece = 0; piece + 1 < points.length; piece += 1) {
    const start = points[piece] as number;
    const end = points[piece + 1] as number;
    if (!(end > start)) continue;
    const whole = gaussLegendre(speed, start, end);
    const tolerance = Math.max(
      ARC_LENGTH_RELATIVE_TOLERANCE * Math.abs(whole),
      ANGLE_TURNED_ABSOLUTE_TOLERANCE,
    );
    const firstLeaf = leaves.length;
    const refine = (a: number, b: number, estimate: number, depth: number): void => {
      const c = (a + b) / 2;
      const left = gaussLegendre(speed, a, c);
      const right = gaussLegendre(speed, c, b);
      if (
        depth >= MAXIMUM_DEPTH ||
        leaves.length - firstLeaf >= MAXIMUM_LEAVES_PER_PIECE ||
        Math.abs(left + right - estimate) <= tolerance
      ) {
        leaves.push({ start: a, end: c, angleBefore: total });
        total += left;
        leaves.push({ start: c, end: b, angleBefore: total });
        total += right;
        return;
      }
      refine(a, c, left, depth + 1);
      refine(c, b, right, depth + 1);
    };
    refine(start, end, whole, 0);
  }
  return { leaves, totalAngle: total };
}

/**
 * The time at which the angle turned reaches `angle` (clamped to [0, totalAngle]): a binary
 * search for the leaf, then Newton's method on A(t) − angle with the exact derivative |ω(t)|,
 * safeguarded by bisection (a step leaving the bracket, or |ω| = 0, bisects instead), started
 * from the secant over the leaf. Converges quadratically until |A(t) − angle| is within the
 * table's own relative tolerance ARC_LENGTH_RELATIVE_TOLERANCE (or t within PARAMETER_TOLERANCE
 * × the leaf width). Where |ω| vanishes on an interval (equal
 * keys) A is flat and the earliest time is returned.
 */
export function timeAtAngle(curve: OrientationCurve, table: AngleTable, angle: number): number {
  const leaves = table.leaves;
  if (leaves.length === 0) return curve.startTime;
  const target = angle <= 0 ? 0 : angle >= table.totalAngle ? table.totalAngle : angle;
  let low = 0;
  let high = leaves.length - 1;
  while (low < high) {
    const mid = (low + high + 1) >> 1;
    if ((leaves[mid] as Leaf).angleBefore <= target) low = mid;
    else high = mid - 1;
  }
  // The first leaf whose start reaches the target is taken on a flat stretch (earliest time).
  while (low > 0 && (leaves[low - 1] as Leaf).angleBefore === target) low -= 1;
  const leaf = leaves[low] as Leaf;
  const speed = angularSpeedOf(curve);
  const residual = (time: number): number =>
    leaf.angleBefore + gaussLegendre(speed, leaf.start, time) - target;
  let a = leaf.start;
  let b = leaf.end;
  if (target <= leaf.angleBefore) return a;
  const tolerance = PARAMETER_TOLERANCE * (b - a);
  const angleTolerance = ARC_LENGTH_RELATIVE_TOLERANCE * table.totalAngle;
  // Start from the secant of A over the leaf: within a leaf A is nearly linear, so Newton needs
  // one or two steps from here.
  const following = leaves[low + 1];
  const leafAngle =
    (following === undefined ? table.totalAngle : following.angleBefore) - leaf.angleBefore;
  const fraction = leafAngle > 0 ? (target - leaf.angleBefore) / leafAngle : 0.5;
  let time = a + (b - a) * (fraction > 0 && fraction < 1 ? fraction : 0.5);
  for (let step = 0; step < MAXIMUM_INVERSION_STEPS; step += 1) {
    const f = residual(time);
    // The table itself is good to this relative tolerance; iterating further buys nothing.
    if (Math.abs(f) <= angleTolerance) return time;
    if (f > 0) b = time;
    else a = time;
    const derivative = speed(time);
    let next = derivative > 0 ? time - f / derivative : Number.NaN;
    if (!(next > a && next < b)) next = (a + b) / 2;
    if (Math.abs(next - time) <= tolerance || b - a <= tolerance) return next;
    time = next;
  }
  return time;
}

/**
 * The curve reparametrized to constant angular speed A_total/(t₁ − t₀) over the same time span:
 * at(t) = q(A⁻¹(A_total·(t − t₀)/(t₁ − t₀))), ω(t) = ω(τ)/|ω(τ)| · A_total/(t₁ − t₀) at
 * τ = A⁻¹(…) (exact: dτ/dt = (A_total/(t₁ − t₀))/|ω(τ)|). The keys are no longer reached at their
 * own times; the breakpoints of the result are just the two ends (the angular speed is constant;
 * where the original's axis turns abruptly, ω's direction may still jump).
 *
 * Degenerate input: a curve that does not turn at all (A_total = 0) is returned unchanged.
 */
export function withConstantAngularSpeed(curve: OrientationCurve): OrientationCurve {
  const table = angleTable(curve);
  const total = table.totalAngle;
  const duration = curve.endTime - curve.startTime;
  if (!(total > 0) || !(duration > 0)) return curve;
  const rate = total / duration;
  const originalTime = (time: number): number => {
    const clamped =
      time < curve.startTime ? curve.startTime : time > curve.endTime ? curve.endTime : time;
    if (clamped === curve.startTime) return curve.startTime;
    if (clamped === curve.endTime) return curve.endTime;
    return timeAtAngle(curve, table, rate * (clamped - curve.startTime));
  };
  return {
    startTime: curve.startTime,
    endTime: curve.endTime,
    breakpoints: [curve.startTime, curve.endTime],
    at: (time) => curve.at(originalTime(time)),
    angularVelocity: (time, side = 'after'): Vec3 => {
      const w = curve.angularVelocity(originalTime(time), side);
      const length = Math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      if (!(length > 0)) return [0, 0, 0];
      const k = rate / length;
      return [w[0] * k, w[1] * k, w[2] * k];
    },
  };
}
