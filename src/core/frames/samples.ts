/**
 * Samples of a path at equal arc-length steps with the exact differential quantities every frame
 * method needs: P, P′, P″ at u(s), the unit tangent and the curvature vector. One pass over the
 * curve; every method then works on the same samples (as the app's frame lab compares them).
 */
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import type { Curve } from '../curves/curve';
import { requireFinite } from '../errors';
import { FRAME_RELATIVE_SPEED_ZERO } from '../tolerance';
import { arcLength, parameter, type ArcLength, type Parameter } from '../units';
import { cross, dot, isFiniteVec3, type Vec3 } from '../vector';
import { unitVector } from './frame';

/** Where a sample's tangent came from (the degenerate cases in `unitTangent`). */
export type TangentSource = 'first-derivative' | 'second-derivative' | 'neighbour' | 'default';

export interface PathSample {
  readonly s: ArcLength;
  readonly u: Parameter;
  readonly position: Vec3;
  /** P′(u) and P″(u), exact (with respect to u). */
  readonly firstDerivative: Vec3;
  readonly secondDerivative: Vec3;
  /** Unit tangent (see `tangentSource`). */
  readonly tangent: Vec3;
  readonly tangentSource: TangentSource;
  /**
   * K = d²P/ds² = (P′ × P″) × P′ / |P′|⁴: points to the centre of curvature, |K| = κ (1/scene
   * units). [0, 0, 0] where the speed is 0.
   */
  readonly curvatureVector: Vec3;
}

/**
 * The exact unit tangent P′/|P′| at u (by `unitVector`, safe for tiny P′), or where the largest
 * component of P′ is below `speedZero` (a cusp, a
 * stationary point) the direction of P″, which is the tangent's limit as u → u₀ from the right
 * (P′ ≈ P″·(u − u₀)). `null` where both vanish (a constant curve). Exact to round-off.
 */
export function unitTangent(
  firstDerivative: Vec3,
  secondDerivative: Vec3,
  speedZero: number,
): { readonly tangent: Vec3; readonly source: TangentSource } | null {
  const tangent = largest(firstDerivative) > speedZero ? unitVector(firstDerivative) : null;
  if (tangent) return { tangent, source: 'first-derivative' };
  const bend = largest(secondDerivative) > speedZero ? unitVector(secondDerivative) : null;
  if (bend) return { tangent: bend, source: 'second-derivative' };
  return null;
}

/** The ∞-norm (largest |component|): |v| within a factor √3, and it never under- or overflows. */
const largest = (v: Vec3): number => Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));

/**
 * The curvature vector K = (P′ × P″) × P′ / |P′|⁴ = d²P/ds² from exact derivatives with respect
 * to any parameter (Frenet–Serret; do Carmo §1-5), computed on P′/m and P″/m (m = the largest
 * component of P′) so that tiny or huge derivatives neither under- nor overflow. Exact to
 * round-off; [0, 0, 0] for P′ = 0 (or a result that is not finite, for |P′| near the smallest
 * doubles).
 */
export function curvatureVector(firstDerivative: Vec3, secondDerivative: Vec3): Vec3 {
  const m = largest(firstDerivative);
  if (!(m > 0 && m < Infinity)) return [0, 0, 0];
  const a: Vec3 = [firstDerivative[0] / m, firstDerivative[1] / m, firstDerivative[2] / m];
  const b: Vec3 = [secondDerivative[0] / m, secondDerivative[1] / m, secondDerivative[2] / m];
  const speedSquared = dot(a, a);
  const k = cross(cross(a, b), a);
  const inverse = 1 / (speedSquared * speedSquared * m);
  const result: Vec3 = [k[0] * inverse, k[1] * inverse, k[2] * inverse];
  return isFiniteVec3(result) ? result : [0, 0, 0];
}

/**
 * u(s) from the parametrization, clamped to [0, 1], with one guard: for some curves of length
 * near 1e-23 the parametrization returns NaN (found by the frame properties; reported, its file is
 * not this folder's), and then u = s/L is taken, exact for a curve of constant speed and harmless
 * at that scale.
 */
export function parameterAt(path: ArcLengthParametrization, s: number): number {
  const u = path.parameterAtArcLength(arcLength(s)) as number;
  if (u === u) return u;
  const L = path.length as number;
  return L > 0 ? Math.min(1, Math.max(0, s / L)) : 0;
}

/** P(u(s)) through `parameterAt` (see its guard). */
export const pointAt = (path: ArcLengthParametrization, s: number): Vec3 =>
  path.curve.point(parameterAt(path, s));

/** The speed below which a curve counts as stationary: `FRAME_RELATIVE_SPEED_ZERO`·L. */
export const speedZeroOf = (path: ArcLengthParametrization): number =>
  FRAME_RELATIVE_SPEED_ZERO * path.length;

/** One sample at the curve parameter u (s given by the caller); tangent null if none exists. */
function sampleAt(
  curve: Curve,
  s: number,
  u: number,
  speedZero: number,
): Omit<PathSample, 'tangent' | 'tangentSource'> & {
  readonly found: ReturnType<typeof unitTangent>;
} {
  const firstDerivative = curve.firstDerivative(u);
  const secondDerivative = curve.secondDerivative(u);
  return {
    s: arcLength(s),
    u: parameter(u),
    position: curve.point(u),
    firstDerivative,
    secondDerivative,
    found: unitTangent(firstDerivative, secondDerivative, speedZero),
    curvatureVector: curvatureVector(firstDerivative, secondDerivative),
  };
}

/**
 * The path at `steps` + 1 equal arc-length steps s_i = from + i·(to − from)/steps (default the
 * whole path), each with exact P, P′, P″ at u(s_i) (the parametrization's u error ≲ 1e-11).
 *
 * Degenerate input: where a sample has no tangent at all (P′ = P″ = 0: a constant curve, a
 * stationary stretch), it takes the nearest sample's tangent (`'neighbour'`), and if the whole
 * path has none, the x axis (`'default'`). steps must be an integer ≥ 1 and from, to finite
 * (RangeError otherwise); they are clamped to [0, L].
 */
export function samplePath(
  path: ArcLengthParametrization,
  steps: number,
  range: { readonly from?: number; readonly to?: number } = {},
): PathSample[] {
  if (!Number.isInteger(steps) || steps < 1) {
    throw new RangeError(`steps must be an integer ≥ 1, got ${steps}`);
  }
  const L = path.length as number;
  const clamp = (x: number): number => (x < 0 ? 0 : x > L ? L : x);
  const from = clamp(requireFinite(range.from ?? 0, 'from'));
  const to = clamp(requireFinite(range.to ?? L, 'to'));
  const speedZero = speedZeroOf(path);
  const raw = Array.from({ length: steps + 1 }, (_, i) => {
    const s = i === steps ? to : from + ((to - from) * i) / steps;
    return sampleAt(path.curve, s, parameterAt(path, s), speedZero);
  });
  return fillTangents(raw);
}

/** The sample at one arc length s (clamped to [0, L]), with the same fallbacks as `samplePath`. */
export function samplePathAt(path: ArcLengthParametrization, s: number): PathSample {
  const L = path.length as number;
  const clamped = requireFinite(s, 's') < 0 ? 0 : s > L ? L : s;
  const raw = sampleAt(path.curve, clamped, parameterAt(path, clamped), speedZeroOf(path));
  return fillTangents([raw])[0] as PathSample;
}

function fillTangents(raw: readonly ReturnType<typeof sampleAt>[]): PathSample[] {
  const nearest = (i: number): Vec3 | null => {
    for (let d = 1; d < raw.length; d++) {
      const before = raw[i - d]?.found;
      if (before) return before.tangent;
      const after = raw[i + d]?.found;
      if (after) return after.tangent;
    }
    return null;
  };
  return raw.map((sample, i) => {
    const { found, ...rest } = sample;
    if (found) return { ...rest, tangent: found.tangent, tangentSource: found.source };
    const neighbour = nearest(i);
    return neighbour
      ? { ...rest, tangent: neighbour, tangentSource: 'neighbour' as const }
      : { ...rest, tangent: [1, 0, 0] as Vec3, tangentSource: 'default' as const };
  });
}
