/**
 * The public boundary of the core: numbers from outside (an input box, a link, a file) are
 * checked here, and NaN or ±Infinity raises a RangeError that names the argument.
 * Internal code calls the routines behind these checks directly.
 */
import type { Vec3 } from './vector';

export function requireFinite(value: number, name: string): number {
  if (!Number.isFinite(value)) {
    throw new RangeError(`${name} must be a finite number, got ${String(value)}`);
  }
  return value;
}

export function requireFiniteVec3(value: Vec3, name: string): Vec3 {
  if (
    value.length !== 3 ||
    !Number.isFinite(value[0]) ||
    !Number.isFinite(value[1]) ||
    !Number.isFinite(value[2])
  ) {
    throw new RangeError(`${name} must be three finite numbers, got [${value.join(', ')}]`);
  }
  return value;
}

export function requireFinitePoints(points: readonly Vec3[], name: string): readonly Vec3[] {
  points.forEach((p, i) => requireFiniteVec3(p, `${name}[${i}]`));
  return points;
}
