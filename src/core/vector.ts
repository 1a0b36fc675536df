/**
 * Vectors of R³ as readonly tuples. Pure functions: every operation returns a new tuple, so values
 * can be shared freely (scene state, undo history, tables). Hot loops that show up in a benchmark
 * get an `…Into(out, …)` form next to the pure one, never instead of it.
 */

export type Vec3 = readonly [number, number, number];
/** A mutable vector, only for the `out` argument of the allocation-free forms. */
export type MutableVec3 = [number, number, number];

export const ZERO: Vec3 = [0, 0, 0];
export const X_AXIS: Vec3 = [1, 0, 0];
export const Y_AXIS: Vec3 = [0, 1, 0];
export const Z_AXIS: Vec3 = [0, 0, 1];

export const vec3 = (x: number, y: number, z: number): Vec3 => [x, y, z];
export const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: Vec3, k: number): Vec3 => [a[0] * k, a[1] * k, a[2] * k];
/** a + k·b */
export const addScaled = (a: Vec3, b: Vec3, k: number): Vec3 => [
  a[0] + b[0] * k,
  a[1] + b[1] * k,
  a[2] + b[2] * k,
];
export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const lengthSquared = (a: Vec3): number => a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
/** Euclidean norm; Math.hypot is avoided on purpose: it is several times slower in V8. */
export const length = (a: Vec3): number => Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
export const distance = (a: Vec3, b: Vec3): number => {
  const dx = a[0] - b[0];
  const dy = a[1] - b[1];
  const dz = a[2] - b[2];
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
};
export const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => [
  a[0] + (b[0] - a[0]) * t,
  a[1] + (b[1] - a[1]) * t,
  a[2] + (b[2] - a[2]) * t,
];

/**
 * Unit vector in the direction of `a`, or `null` for a vector too short to have a direction
 * (|a| ≤ `tiny`). Callers decide the fallback: there is no right answer in general.
 */
export const normalize = (a: Vec3, tiny = 0): Vec3 | null => {
  const l = length(a);
  if (!(l > tiny)) return null;
  return [a[0] / l, a[1] / l, a[2] / l];
};

export const isFiniteVec3 = (a: Vec3): boolean =>
  Number.isFinite(a[0]) && Number.isFinite(a[1]) && Number.isFinite(a[2]);

/** Largest absolute component of a − b (the ∞-norm), the measure used in tests against peers. */
export const maxAbsDifference = (a: Vec3, b: Vec3): number =>
  Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2]));
