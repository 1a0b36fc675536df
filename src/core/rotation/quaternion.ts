/**
 * Quaternions as readonly tuples [w, x, y, z]: the lecture's q = [s, v] with the scalar part s = w
 * first, the same layout as `Quaternion` in the scene model (three.js stores [x, y, z, w]; only the
 * scene adapter converts). Unit quaternions are the points of the unit sphere S³ in R⁴; q and −q
 * are the same rotation (the double cover).
 *
 * The algebra here is exact up to round-off (each result component is a sum of at most four
 * products, so it is within a few ulps of the true value). Every exported routine is a public
 * boundary: a NaN or ±Infinity component raises a RangeError naming the argument.
 */
import { requireFinite } from '../errors';

export type Quaternion = readonly [number, number, number, number];

/** The identity rotation [1, 0, 0, 0]. */
export const IDENTITY: Quaternion = [1, 0, 0, 0];

export const quaternion = (w: number, x: number, y: number, z: number): Quaternion => [w, x, y, z];

export const isFiniteQuaternion = (q: Quaternion): boolean =>
  Number.isFinite(q[0]) && Number.isFinite(q[1]) && Number.isFinite(q[2]) && Number.isFinite(q[3]);

/** The public-boundary check for quaternions: four finite numbers, or a RangeError naming `name`. */
export function requireFiniteQuaternion(q: Quaternion, name: string): Quaternion {
  if (q.length !== 4 || !isFiniteQuaternion(q)) {
    throw new RangeError(`${name} must be four finite numbers [w, x, y, z], got [${q.join(', ')}]`);
  }
  return q;
}

/**
 * The Hamilton product a·b: the rotation b followed by the rotation a (as for matrices, the right
 * factor acts first): [w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂].
 */
export function multiply(a: Quaternion, b: Quaternion): Quaternion {
  requireFiniteQuaternion(a, 'a');
  requireFiniteQuaternion(b, 'b');
  return multiplyUnchecked(a, b);
}

/** @internal The product without the boundary check, for loops whose inputs are already checked. */
export const multiplyUnchecked = (a: Quaternion, b: Quaternion): Quaternion => [
  a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
  a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
  a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
  a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
];

/** q* = [w, −v]: for a unit quaternion, the inverse rotation. */
export function conjugate(q: Quaternion): Quaternion {
  requireFiniteQuaternion(q, 'q');
  return [q[0], -q[1], -q[2], -q[3]];
}

/** −q: the other quaternion of the same rotation. */
export function negate(q: Quaternion): Quaternion {
  requireFiniteQuaternion(q, 'q');
  return [-q[0], -q[1], -q[2], -q[3]];
}

/** The Euclidean inner product of R⁴, q₁·q₂ = s₁s₂ + v₁·v₂ (the lecture's cos θ for unit q). */
export function dot(a: Quaternion, b: Quaternion): number {
  requireFiniteQuaternion(a, 'a');
  requireFiniteQuaternion(b, 'b');
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/** |q|² = q·q. */
export function normSquared(q: Quaternion): number {
  requireFiniteQuaternion(q, 'q');
  return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
}

/** |q|, the Euclidean norm in R⁴ (1 on the unit sphere S³). */
export const norm = (q: Quaternion): number => Math.sqrt(normSquared(q));

export function add(a: Quaternion, b: Quaternion): Quaternion {
  requireFiniteQuaternion(a, 'a');
  requireFiniteQuaternion(b, 'b');
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]];
}

export function subtract(a: Quaternion, b: Quaternion): Quaternion {
  requireFiniteQuaternion(a, 'a');
  requireFiniteQuaternion(b, 'b');
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]];
}

export function scale(q: Quaternion, k: number): Quaternion {
  requireFiniteQuaternion(q, 'q');
  requireFinite(k, 'k');
  return [q[0] * k, q[1] * k, q[2] * k, q[3] * k];
}

/**
 * q/|q| on S³, or `null` for a quaternion too short to have a direction (|q| ≤ `tiny`, default 0:
 * only the zero quaternion). As for vectors, the caller picks the fallback.
 */
export function normalize(q: Quaternion, tiny = 0): Quaternion | null {
  const length = norm(q);
  if (!(length > tiny)) return null;
  return [q[0] / length, q[1] / length, q[2] / length, q[3] / length];
}

/**
 * The smallest normal double, 2⁻¹⁰²²: a |q|² below it is a subnormal that has lost bits, so q is
 * rescaled before normalizing. Not a tolerance: a limit of the number format.
 */
const SMALLEST_NORMAL = 2 ** -1022;

/**
 * q/|q| on S³, or `fallback` (returned as given) when q has no direction: the zero quaternion, or
 * a component that is NaN or ±Infinity. The one fallback of the app for a quaternion that cannot
 * be normalized; it never throws and never returns NaN. A finite q whose |q|² overflows or
 * underflows is rescaled by its largest component first, so it still normalizes. Unit to 1 ulp.
 *
 * Which fallback: the caller passes the rotation the neighbouring values stand for.
 * - An interpolation passes the segment's first key q₁ (nlerp, so slerp's small-angle branch and
 *   lerp's chord as `rotationOfKeys` shows it). The chord (1 − u)q₁ + u·q₂′ passes through 0 only
 *   when q₂′ = −q₁ (the long way round between equal rotations); every other point of that chord
 *   is ±q₁, so q₁ keeps the rotation continuous, and it is what u = 0 shows. The Bézier bisector
 *   of D and qᵢ₊₁ passes qᵢ₊₁ for the same reason (D = −qᵢ₊₁).
 * - A lone value with no neighbour (a zero key, a degenerate matrix) passes `IDENTITY`.
 */
export function normalizeQuaternionOr(q: Quaternion, fallback: Quaternion): Quaternion {
  const lengthSquared = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (lengthSquared >= SMALLEST_NORMAL && lengthSquared < Infinity) {
    const length = Math.sqrt(lengthSquared);
    return [q[0] / length, q[1] / length, q[2] / length, q[3] / length];
  }
  // Zero, non-finite, or a finite q whose square left the normal range.
  const largest = Math.max(Math.abs(q[0]), Math.abs(q[1]), Math.abs(q[2]), Math.abs(q[3]));
  if (!(largest > 0 && largest < Infinity)) return fallback;
  const scaled: Quaternion = [q[0] / largest, q[1] / largest, q[2] / largest, q[3] / largest];
  const length = Math.sqrt(
    scaled[0] * scaled[0] + scaled[1] * scaled[1] + scaled[2] * scaled[2] + scaled[3] * scaled[3],
  );
  return [scaled[0] / length, scaled[1] / length, scaled[2] / length, scaled[3] / length];
}

/**
 * q⁻¹ = q* / |q|², so that q·q⁻¹ = 1; `null` for the zero quaternion, which has no inverse.
 * For a unit quaternion this is the conjugate.
 */
export function inverse(q: Quaternion): Quaternion | null {
  const lengthSquared = normSquared(q);
  if (!(lengthSquared > 0)) return null;
  return [
    q[0] / lengthSquared,
    -q[1] / lengthSquared,
    -q[2] / lengthSquared,
    -q[3] / lengthSquared,
  ];
}

/** Largest absolute component of a − b (the ∞-norm), the measure used in tests against peers. */
export function maxAbsDifference(a: Quaternion, b: Quaternion): number {
  return Math.max(
    Math.abs(a[0] - b[0]),
    Math.abs(a[1] - b[1]),
    Math.abs(a[2] - b[2]),
    Math.abs(a[3] - b[3]),
  );
}

/**
 * The ∞-norm distance between a and the nearer of ±b: 0 exactly when a and b are the same
 * rotation (the sign-aware comparison that the double cover calls for).
 */
export const rotationDifference = (a: Quaternion, b: Quaternion): number =>
  Math.min(maxAbsDifference(a, b), maxAbsDifference(a, [-b[0], -b[1], -b[2], -b[3]]));
