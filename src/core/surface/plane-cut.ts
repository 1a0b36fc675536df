/**
 * The lecture's first way to a path on a surface ("Path along a surface"): cut the surface with
 * a plane through A and B "perpendicular" to it — the plane containing the chord AB and the mean
 * normal n̄ = (n_A + n_B)/|n_A + n_B| — and follow the intersection curve from A to B.
 *
 * Which plane. Its normal is m = (B − A) × n̄. It is vertical (contains the Y axis) only when the
 * horizontal part of n̄ is parallel to the chord's horizontal direction — e.g. on a paraboloid
 * with A and B symmetric about the axis, where n̄ is vertical. In general it is tilted, so the
 * cut's ground projection is not the straight segment between A and B.
 *
 * Tracing. The plane is spanned by d = B − A and w = the part of n̄ orthogonal to d, normalized
 * (w is as close to the surface normal as the plane allows). Each point is X(λ, μ) = A + λd + μw:
 * for λ ∈ [0, 1] the line through A + λd along w is intersected with the surface, i.e. the root
 * μ(λ) of g(λ, μ) = X_y − f(X_x, X_z) (μ(0) = μ(1) = 0). With N = (−f_x, 1, −f_z):
 *   g_μ = w·N, g_λ = d·N, so μ′ = −g_λ/g_μ (implicit function theorem), and with the Hessian H of
 *   f on the horizontal parts d_h, w_h: g_λλ = −d_hᵀHd_h, g_λμ = −d_hᵀHw_h, g_μμ = −w_hᵀHw_h,
 *   μ″ = −(g_λλ + 2g_λμ μ′ + g_μμ μ′²)/g_μ.
 * So the curve P(λ) = A + λd + μ(λ)w has the exact derivatives P′ = d + μ′w, P″ = μ″w and is a
 * core `Curve`; its length is the core's adaptive Gauss–Legendre arc length (Guenter & Parent
 * 1990, relative tolerance 1e-10 here). The trace steps λ at `samples` points with a predictor
 * μ + μ′Δλ and Newton's method on g (quadratic convergence; |g| ≤ PLANE_CUT_NEWTON_TOLERANCE ·
 * (1 + |f|) in ≤ 20 steps). Point queries Newton-solve from the traced table.
 *
 * No solution (typed): 'same-point' (A and B have the same ground position), 'fold' (g_μ ≤ 0:
 * the line along w touches or leaves the surface, the cut folds over itself or the surface is too
 * steep for this parametrization), 'no-intersection' (Newton failed), 'outside' (the cut leaves
 * the surface's bounds). NaN or ±Infinity in A, B raise RangeError.
 */
import { adaptiveGaussArcLength } from '../arc-length/adaptive-gauss';
import type { Curve } from '../curves/curve';
import { clampUnit } from '../curves/curve';
import { PLANE_CUT_NEWTON_TOLERANCE, PLANE_CUT_MIN_SLOPE } from '../tolerance';
import { parameter } from '../units';
import { cross, dot, normalize, scale, sub, type Vec3 } from '../vector';
import { insideBounds, surfaceNormal, type HeightField } from './height-field';
import { heightAt } from './surface-spec';

export interface PlaneCutOptions {
  /** Points of the traced polyline (default 257). */
  readonly samples?: number;
}

export type PlaneCut =
  | {
      readonly ok: true;
      /** The traced points from A to B. */
      readonly points: readonly Vec3[];
      /** The exact cut curve P(λ), λ ∈ [0, 1]. */
      readonly curve: Curve;
      /** Arc length of the curve (adaptive Gauss). */
      readonly length: number;
      readonly lengthErrorEstimate: number;
      /** n̄, the mean of the end normals, and the plane's unit normal m. */
      readonly meanNormal: Vec3;
      readonly planeNormal: Vec3;
    }
  | {
      readonly ok: false;
      readonly reason: 'same-point' | 'fold' | 'no-intersection' | 'outside';
      /** λ where the trace stopped. */
      readonly at: number;
      readonly message: string;
    };

const MAX_NEWTON_STEPS = 20;

export function planeCut(
  surface: HeightField,
  a: readonly [number, number],
  b: readonly [number, number],
  options: PlaneCutOptions = {},
): PlaneCut {
  const pa: Vec3 = [a[0], heightAt(surface, a[0], a[1], 'A'), a[1]];
  const pb: Vec3 = [b[0], heightAt(surface, b[0], b[1], 'B'), b[1]];
  const samples = Math.max(2, Math.floor(options.samples ?? 257));
  if (a[0] === b[0] && a[1] === b[1]) {
    return { ok: false, reason: 'same-point', at: 0, message: 'A and B are the same point' };
  }
  const meanNormal = normalize(
    [...surfaceNormal(surface, a[0], a[1])].map(
      (v, i) => v + surfaceNormal(surface, b[0], b[1])[i]!,
    ) as unknown as Vec3,
  )!;
  const d = sub(pb, pa);
  const dUnit = normalize(d)!;
  // w: n̄ without its component along d; n̄ ∥ d (a chord along the normal) falls back to the
  // vertical, which the chord of two points with different ground positions is never parallel to.
  const w =
    normalize(sub(meanNormal, scale(dUnit, dot(meanNormal, dUnit))), 1e-12) ??
    normalize(sub([0, 1, 0], scale(dUnit, dUnit[1])))!;
  const planeNormal = normalize(cross(d, w))!;

  const pointAt = (lambda: number, mu: number): Vec3 => [
    pa[0] + lambda * d[0] + mu * w[0],
    pa[1] + lambda * d[1] + mu * w[1],
    pa[2] + lambda * d[2] + mu * w[2],
  ];
  /** g, g_μ and g_λ at (λ, μ). */
  const residual = (lambda: number, mu: number) => {
    const p = pointAt(lambda, mu);
    const [fx, fz] = surface.gradient(p[0], p[2]);
    const f = surface.height(p[0], p[2]);
    return {
      p,
      f,
      g: p[1] - f,
      gMu: w[1] - fx * w[0] - fz * w[2],
      gLambda: d[1] - fx * d[0] - fz * d[2],
    };
  };
  type Solved = { mu: number; slope: number } | { failure: 'fold' | 'no-intersection' | 'outside' };
  const solve = (lambda: number, guess: number): Solved => {
    let mu = guess;
    for (let step = 0; step < MAX_NEWTON_STEPS; step++) {
      const r = residual(lambda, mu);
      if (!insideBounds(surface.bounds, r.p[0], r.p[2])) return { failure: 'outside' };
      if (!(r.gMu > PLANE_CUT_MIN_SLOPE)) return { failure: 'fold' };
      if (Math.abs(r.g) <= PLANE_CUT_NEWTON_TOLERANCE * (1 + Math.abs(r.f))) {
        return { mu, slope: -r.gLambda / r.gMu };
      }
      mu -= r.g / r.gMu;
      if (!Number.isFinite(mu)) return { failure: 'no-intersection' };
    }
    return { failure: 'no-intersection' };
  };

  const lambdas = Array.from({ length: samples }, (_, i) => i / (samples - 1));
  const mus = new Float64Array(samples);
  let mu = 0;
  let slope = 0;
  for (let i = 0; i < samples; i++) {
    const lambda = lambdas[i]!;
    const guess = i === 0 ? 0 : mu + slope * (lambda - lambdas[i - 1]!);
    const solved = solve(lambda, guess);
    if ('failure' in solved) {
      const message = {
        fold: 'the cut folds over (the plane meets the surface at a grazing angle): try points closer together',
        'no-intersection': 'the plane line does not meet the surface here',
        outside: 'the cut leaves the surface',
      }[solved.failure];
      return {
        ok: false,
        reason: solved.failure,
        at: lambda,
        message: `${message} (at λ = ${lambda.toFixed(3)})`,
      };
    }
    mu = solved.mu;
    slope = solved.slope;
    mus[i] = mu;
  }

  const muAt = (u: number): { mu: number; slope: number; r: ReturnType<typeof residual> } => {
    const position = clampUnit(u) * (samples - 1);
    const k = Math.min(samples - 2, Math.floor(position));
    const guess = mus[k]! + (position - k) * (mus[k + 1]! - mus[k]!);
    const solved = solve(clampUnit(u), guess);
    const value = 'failure' in solved ? guess : solved.mu;
    const r = residual(clampUnit(u), value);
    return { mu: value, slope: -r.gLambda / r.gMu, r };
  };
  const dh: readonly [number, number] = [d[0], d[2]];
  const wh: readonly [number, number] = [w[0], w[2]];
  const quadratic = (
    h: readonly [number, number, number],
    p: readonly [number, number],
    q: readonly [number, number],
  ) => h[0] * p[0] * q[0] + h[1] * (p[0] * q[1] + p[1] * q[0]) + h[2] * p[1] * q[1];
  const curve: Curve = {
    kind: 'plane cut',
    breakpoints: [0, 1],
    point: (u) => {
      const { mu: m } = muAt(u);
      return pointAt(clampUnit(u), m);
    },
    firstDerivative: (u) => {
      const { slope: s } = muAt(u);
      return [d[0] + s * w[0], d[1] + s * w[1], d[2] + s * w[2]];
    },
    secondDerivative: (u) => {
      const { slope: s, r } = muAt(u);
      const h = surface.hessian(r.p[0], r.p[2]);
      const gLL = -quadratic(h, dh, dh);
      const gLM = -quadratic(h, dh, wh);
      const gMM = -quadratic(h, wh, wh);
      const curvature = -(gLL + 2 * gLM * s + gMM * s * s) / r.gMu;
      return scale(w, curvature);
    },
  };
  const length = adaptiveGaussArcLength(curve, parameter(0), parameter(1), { tolerance: 1e-10 });
  const points = lambdas.map((lambda, i) => {
    const p = pointAt(lambda, mus[i]!);
    // Exactly on the surface (the root is only within tolerance).
    return [p[0], surface.height(p[0], p[2]), p[2]] as Vec3;
  });
  points[0] = pa;
  points[samples - 1] = pb;
  return {
    ok: true,
    points,
    curve,
    length: length.value,
    lengthErrorEstimate: length.errorEstimate ?? 0,
    meanNormal,
    planeNormal,
  };
}
