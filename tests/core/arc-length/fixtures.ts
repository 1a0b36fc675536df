// Curves the arc-length tests share, with the closed forms they are checked against.
import { createCubicBezier, createQuadraticBezier } from '../../../src/core/curves/bezier';
import type { Curve } from '../../../src/core/curves/curve';
import type { Vec3 } from '../../../src/core/vector';

export const GENTLE_POINTS: readonly [Vec3, Vec3, Vec3, Vec3] = [
  [0, 0, 0],
  [1, 2, 0],
  [3, 2, 1],
  [4, 0, 0],
];
export const gentleCubic = (): Curve => createCubicBezier(...GENTLE_POINTS);

/**
 * The benchmark's Catmull-Rom control points: a hairpin at the fifth point, where a centripetal
 * curve's speed drops to ~0.6 % of its neighbours' (the first seven make the uniform variant the
 * tests also use).
 */
export const SHARP_TURN_POINTS: readonly Vec3[] = [
  [0, 0, 0],
  [1, 0.6, 0],
  [2, 0.2, 0.4],
  [3, 0.8, 0],
  [4, 0, 0],
  [3.1, 0.7, 0],
  [4.5, 1.6, 0.3],
  [5.5, 1.2, 0.6],
];

/** The cusp cubic: P′(½) = 0, length 2√2 − 1. */
export const CUSP_POINTS: readonly [Vec3, Vec3, Vec3, Vec3] = [
  [0, 0, 0],
  [1, 1, 0],
  [0, 1, 0],
  [1, 0, 0],
];
export const cuspCubic = (): Curve => createCubicBezier(...CUSP_POINTS);
export const CUSP_LENGTH = 2 * Math.SQRT2 - 1;

/** P′(⅓) = 0: 4(B₁ − B₀) + 4(B₂ − B₁) + (B₃ − B₂) = 0. */
export const CUSP_THIRD_POINTS: readonly [Vec3, Vec3, Vec3, Vec3] = [
  [0, 0, 0],
  [1, 1, 0],
  [0, 1, 0],
  [0, -3, 0],
];
export const cuspThirdCubic = (): Curve => createCubicBezier(...CUSP_THIRD_POINTS);

export const QUADRATIC_POINTS: readonly [Vec3, Vec3, Vec3] = [
  [0, 0, 0],
  [1, 2, 0.5],
  [3, 0, 0],
];
export const quadratic = (): Curve => createQuadraticBezier(...QUADRATIC_POINTS);

/**
 * A cubic polynomial curve a u³ + b u² + c u + d written out directly (no Bézier code), an
 * independent peer for the Bézier family.
 */
export function cubicPolynomial(a: Vec3, b: Vec3, c: Vec3, d: Vec3): Curve {
  return {
    kind: 'cubic polynomial',
    breakpoints: [0, 1],
    point: (u) =>
      [0, 1, 2].map((i) => ((a[i]! * u + b[i]!) * u + c[i]!) * u + d[i]!) as unknown as Vec3,
    firstDerivative: (u) =>
      [0, 1, 2].map((i) => (3 * a[i]! * u + 2 * b[i]!) * u + c[i]!) as unknown as Vec3,
    secondDerivative: (u) => [0, 1, 2].map((i) => 6 * a[i]! * u + 2 * b[i]!) as unknown as Vec3,
  };
}

/** The curve moved by x ↦ k·R x + t (R a rotation about `axis` by `angle`). */
export function transformed(curve: Curve, axis: Vec3, angle: number, k: number, t: Vec3): Curve {
  const n = Math.hypot(...axis);
  const [x, y, z] = n > 0 ? [axis[0] / n, axis[1] / n, axis[2] / n] : [0, 0, 1];
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const C = 1 - c;
  const R = [
    [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
    [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
    [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
  ];
  const apply = (p: Vec3, shift: boolean): Vec3 =>
    R.map(
      (row, i) => k * (row[0]! * p[0] + row[1]! * p[1] + row[2]! * p[2]) + (shift ? t[i]! : 0),
    ) as unknown as Vec3;
  return {
    kind: `moved ${curve.kind}`,
    breakpoints: curve.breakpoints,
    point: (u) => apply(curve.point(u), true),
    firstDerivative: (u) => apply(curve.firstDerivative(u), false),
    secondDerivative: (u) => apply(curve.secondDerivative(u), false),
  };
}
