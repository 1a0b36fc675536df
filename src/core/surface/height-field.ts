/**
 * A height-field surface y = f(x, z) over a rectangle of the ground plane (three.js is Y-up):
 * the point above (x, z) is (x, f(x, z), z). Each surface gives f with its exact gradient
 * (f_x, f_z) and Hessian (f_xx, f_xz, f_zz) — closed forms for the presets, differentiation of
 * the parsed expression for a user's formula — so normals, descent directions and the plane
 * cut's curvature need no finite differences.
 *
 * Normal: the surface is the zero set of F = f(x, z) − y, so ∇F = (f_x, −1, f_z) is normal;
 * the upward unit normal is n = (−f_x, 1, −f_z)/√(1 + f_x² + f_z²) (never degenerate: its y
 * component is positive for every finite gradient).
 */
import type { Vec3 } from '../vector';

export interface SurfaceBounds {
  readonly minX: number;
  readonly maxX: number;
  readonly minZ: number;
  readonly maxZ: number;
}

export interface HeightField {
  /** A short name for tables ("paraboloid", "x^2 - z^2"). */
  readonly name: string;
  readonly bounds: SurfaceBounds;
  height(x: number, z: number): number;
  /** (∂f/∂x, ∂f/∂z). */
  gradient(x: number, z: number): readonly [number, number];
  /** (∂²f/∂x², ∂²f/∂x∂z, ∂²f/∂z²). */
  hessian(x: number, z: number): readonly [number, number, number];
}

export const DEFAULT_BOUNDS: SurfaceBounds = { minX: -3, maxX: 3, minZ: -3, maxZ: 3 };

/** The point (x, f(x, z), z) on the surface. */
export const surfacePoint = (surface: HeightField, x: number, z: number): Vec3 => [
  x,
  surface.height(x, z),
  z,
];

/** The upward unit normal (−f_x, 1, −f_z)/√(1 + f_x² + f_z²). */
export function surfaceNormal(surface: HeightField, x: number, z: number): Vec3 {
  const [fx, fz] = surface.gradient(x, z);
  const k = 1 / Math.sqrt(1 + fx * fx + fz * fz);
  return [-fx * k, k, -fz * k];
}

/** Whether (x, z) lies in the bounds (closed). */
export const insideBounds = (bounds: SurfaceBounds, x: number, z: number): boolean =>
  x >= bounds.minX && x <= bounds.maxX && z >= bounds.minZ && z <= bounds.maxZ;
