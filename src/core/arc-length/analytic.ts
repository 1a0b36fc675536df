/**
 * Arc length analytically (the seed's third method, "not always possible"): s = ∫ |dP/du| du in
 * closed form where one exists.
 *
 * - A line segment: |P₁ − P₀| (per unit u).
 * - A quadratic Bézier: P′(u) = 2(B + A u) with B = P₁ − P₀, A = P₂ − 2P₁ + P₀, so |P′| = 2√q(u),
 *   q(u) = a u² + b u + c (a = A·A, b = 2A·B, c = B·B), and ∫√q has the elementary antiderivative
 *     F(u) = (2au + b)√q / (4a) + Δ/(8a^{3/2}) · ln(2√a √q + 2au + b),  Δ = 4ac − b² = 4|A × B|²
 *   (Gradshteyn & Ryzhik 2.262.1). Δ ≥ 0 always; Δ is taken from the cross product, and where
 *   2au + b < 0 the logarithm's argument is rewritten as Δ / (2√a√q − (2au + b)) so that nothing
 *   cancels. Δ = 0 (collinear control points) gives |P′| = 2√a |u − u*|, integrated piecewise.
 * - A cubic: P(u) = a u³ + b u² + c u + d gives dx/du = 3aₓu² + 2bₓu + cₓ, and under the root
 *   |P′|² = A u⁴ + B u³ + C u² + D u + E with (the seed's "with a bit of computation")
 *     A = 9 a·a,  B = 12 a·b,  C = 4 b·b + 6 a·c,  D = 4 b·c,  E = c·c.
 *   ∫√(quartic) is an elliptic integral: the curve w² = quartic(u) has genus 1 when the quartic
 *   has distinct roots, and its integral is not an elementary function of u (Liouville's theorem;
 *   see Byrd & Friedman, "Handbook of Elliptic Integrals", 1971). Only special cubics (a quartic
 *   that is a perfect square, e.g. a straight line, or one with repeated roots) integrate in
 *   elementary terms. So cubic arc length is numerical: `cubicSpeedQuartic` gives the integrand,
 *   Gauss quadrature (`gauss-legendre.ts`, `adaptive-gauss.ts`) integrates it.
 *
 * Inputs are finite points (else RangeError); u₁, u₂ any finite numbers (the polynomial, not the
 * clamped curve, is integrated). Error: a few ulps of the length, except as noted per function.
 */
import { requireFinite, requireFinitePoints } from '../errors';
import type { ArcLength, Parameter } from '../units';
import type { Vec3 } from '../vector';
import { gaussLegendreRule, integrateWithRule } from './gauss-legendre';
import { NO_EVALUATIONS, type MethodResult } from './method-result';

const exact = (value: number): MethodResult<ArcLength> => ({
  value: value as ArcLength,
  evaluations: NO_EVALUATIONS,
  errorEstimate: null,
});

/** Length of the segment P₀P₁, the line P(u) = P₀ + u(P₁ − P₀) over u ∈ [0, 1]. */
export function lineSegmentArcLength(p0: Vec3, p1: Vec3): MethodResult<ArcLength> {
  requireFinitePoints([p0, p1], 'points');
  const dx = p1[0] - p0[0];
  const dy = p1[1] - p0[1];
  const dz = p1[2] - p0[2];
  return exact(Math.sqrt(dx * dx + dy * dy + dz * dz));
}

/**
 * LEN(u₁, u₂) of the quadratic Bézier P₀P₁P₂ in closed form (see the file comment). A nearly
 * uniform-speed curve (a ≤ 1e-8 (|b| + c), where Δ/a^{3/2} would cancel catastrophically) is
 * integrated instead by the 24-point Gauss rule, exact to rounding for so smooth a √q.
 * u₂ < u₁ gives the negated length.
 */
export function quadraticBezierArcLength(
  p0: Vec3,
  p1: Vec3,
  p2: Vec3,
  u1: Parameter = 0 as Parameter,
  u2: Parameter = 1 as Parameter,
): MethodResult<ArcLength> {
  requireFinitePoints([p0, p1, p2], 'points');
  requireFinite(u1, 'u1');
  requireFinite(u2, 'u2');
  // Length scales linearly: work at unit scale so that squares and a^{3/2} neither under- nor
  // overflow, and scale back at the end.
  const Braw: Vec3 = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
  const Araw: Vec3 = [
    p2[0] - 2 * p1[0] + p0[0],
    p2[1] - 2 * p1[1] + p0[1],
    p2[2] - 2 * p1[2] + p0[2],
  ];
  const size = Math.max(...Braw.map(Math.abs), ...Araw.map(Math.abs));
  if (!(size > 0)) return exact(0);
  const B: Vec3 = [Braw[0] / size, Braw[1] / size, Braw[2] / size];
  const A: Vec3 = [Araw[0] / size, Araw[1] / size, Araw[2] / size];
  const unit = quadraticUnitLength(A, B, u1, u2);
  return exact(size * unit);
}

/** LEN(u₁, u₂) for P′ = 2(B + A u) with max |component| of A, B equal to 1. */
function quadraticUnitLength(A: Vec3, B: Vec3, u1: number, u2: number): number {
  const a = A[0] * A[0] + A[1] * A[1] + A[2] * A[2];
  const b = 2 * (A[0] * B[0] + A[1] * B[1] + A[2] * B[2]);
  const c = B[0] * B[0] + B[1] * B[1] + B[2] * B[2];
  const q = (u: number): number => Math.max(0, (a * u + b) * u + c);
  if (a === 0) return 2 * Math.sqrt(c) * (u2 - u1);
  if (a <= 1e-8 * (Math.abs(b) + c)) {
    const rule = gaussLegendreRule(24);
    return 2 * integrateWithRule((u) => Math.sqrt(q(u)), u1, u2, rule);
  }
  const cx = A[1] * B[2] - A[2] * B[1];
  const cy = A[2] * B[0] - A[0] * B[2];
  const cz = A[0] * B[1] - A[1] * B[0];
  const delta = 4 * (cx * cx + cy * cy + cz * cz);
  const rootA = Math.sqrt(a);
  if (delta === 0) {
    // Collinear: √q = √a |u − u*|, and ∫|x| dx = x|x|/2.
    const vertex = -b / (2 * a);
    const x1 = u1 - vertex;
    const x2 = u2 - vertex;
    return rootA * (x2 * Math.abs(x2) - x1 * Math.abs(x1));
  }
  const antiderivative = (u: number): number => {
    const w = 2 * a * u + b;
    const r = 2 * rootA * Math.sqrt(q(u));
    const logarithm = w >= 0 ? Math.log(r + w) : Math.log(delta) - Math.log(r - w);
    return (w * Math.sqrt(q(u))) / (4 * a) + (delta / (8 * a * rootA)) * logarithm;
  };
  return 2 * (antiderivative(u2) - antiderivative(u1));
}

/** Coefficients of |P′(u)|² = A u⁴ + B u³ + C u² + D u + E (see the file comment). */
export interface SpeedQuartic {
  readonly A: number;
  readonly B: number;
  readonly C: number;
  readonly D: number;
  readonly E: number;
}

/**
 * The power basis P(u) = a u³ + b u² + c u + d of the cubic Bézier P₀P₁P₂P₃ (the seed's
 * P(u) = Uᵀ M B with the Bézier basis matrix M).
 */
export function cubicBezierPowerBasis(
  p0: Vec3,
  p1: Vec3,
  p2: Vec3,
  p3: Vec3,
): readonly [Vec3, Vec3, Vec3, Vec3] {
  requireFinitePoints([p0, p1, p2, p3], 'points');
  const combine = (k0: number, k1: number, k2: number, k3: number): Vec3 => [
    k0 * p0[0] + k1 * p1[0] + k2 * p2[0] + k3 * p3[0],
    k0 * p0[1] + k1 * p1[1] + k2 * p2[1] + k3 * p3[1],
    k0 * p0[2] + k1 * p1[2] + k2 * p2[2] + k3 * p3[2],
  ];
  return [combine(-1, 3, -3, 1), combine(3, -6, 3, 0), combine(-3, 3, 0, 0), p0];
}

/**
 * The quartic under the square root of the cubic P(u) = a u³ + b u² + c u + d (d does not enter):
 * exact polynomial coefficients, so √(quartic(u)) = |P′(u)| to rounding.
 */
export function cubicSpeedQuartic(a: Vec3, b: Vec3, c: Vec3): SpeedQuartic {
  requireFinitePoints([a, b, c], 'coefficients');
  const dot = (x: Vec3, y: Vec3): number => x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  return {
    A: 9 * dot(a, a),
    B: 12 * dot(a, b),
    C: 4 * dot(b, b) + 6 * dot(a, c),
    D: 4 * dot(b, c),
    E: dot(c, c),
  };
}

/** The quartic's value at u by Horner's rule (the squared speed; never negative up to rounding). */
export const evaluateSpeedQuartic = (q: SpeedQuartic, u: number): number =>
  (((q.A * u + q.B) * u + q.C) * u + q.D) * u + q.E;
