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
function sampleAt(curve: Curve, s: number, u: number, speedZero: number): RawSample {
  const firstDerivative = curve.firstDerivative(u);
  const secondDerivative = curve.secondDerivative(u);
  const found = unitTangent(firstDerivative, secondDerivative, speedZero);
  return {
    s: arcLength(s),
    u: parameter(u),
    position: curve.point(u),
    firstDerivative,
    secondDerivative,
    tangent: found ? found.tangent : null,
    tangentSource: found ? found.source : 'default',
    curvatureVector: curvatureVector(firstDerivative, secondDerivative),
  };
}

type RawSample = Omit<PathSample, 'tangent'> & {
  tangent: Vec3 | null;
  tangentSource: TangentSource;
};

/** Arc lengths s_i = from + i·(to − from)/steps, the last exactly `to` (checked, clamped). */
function stepArcLengths(
  path: ArcLengthParametrization,
  steps: number,
  range: { readonly from?: number; readonly to?: number },
): number[] {
  if (!Number.isInteger(steps) || steps < 1) {
    throw new RangeError(`steps must be an integer ≥ 1, got ${steps}`);
  }
  const L = path.length as number;
  const clamp = (x: number): number => (x < 0 ? 0 : x > L ? L : x);
  const from = clamp(requireFinite(range.from ?? 0, 'from'));
  const to = clamp(requireFinite(range.to ?? L, 'to'));
  const out = new Array<number>(steps + 1);
  for (let i = 0; i < steps; i++) out[i] = from + ((to - from) * i) / steps;
  out[steps] = to;
  return out;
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
  const speedZero = speedZeroOf(path);
  const raw = stepArcLengths(path, steps, range).map((s) =>
    sampleAt(path.curve, s, parameterAt(path, s), speedZero),
  );
  const tangents = fillTangents(raw.map((r) => r.tangent));
  const anyFound = raw.some((r) => r.tangent !== null);
  for (let i = 0; i < raw.length; i++) {
    const r = raw[i] as RawSample;
    if (r.tangent === null) {
      r.tangent = tangents[i] as Vec3;
      r.tangentSource = anyFound ? 'neighbour' : 'default';
    }
  }
  return raw as PathSample[];
}

/** The sample at one arc length s (clamped to [0, L]), with the same fallbacks as `samplePath`. */
export function samplePathAt(path: ArcLengthParametrization, s: number): PathSample {
  const L = path.length as number;
  const clamped = requireFinite(s, 's') < 0 ? 0 : s > L ? L : s;
  const raw = sampleAt(path.curve, clamped, parameterAt(path, clamped), speedZeroOf(path));
  if (raw.tangent === null) raw.tangent = [1, 0, 0];
  return raw as PathSample;
}

/** Positions and unit tangents only, what a transported frame needs (no P″ unless P′ = 0). */
export interface PositionsAndTangents {
  readonly s: readonly number[];
  readonly positions: readonly Vec3[];
  readonly tangents: readonly Vec3[];
}

/**
 * P(u(s_i)) and the exact unit tangents at the steps of `samplePath` (same fallbacks), at about
 * half its cost: P″ is evaluated only where P′ vanishes. The input of `doubleReflectionFrames`
 * and `rotationMethodFrames` in a hot loop.
 */
export function samplePositionsAndTangents(
  path: ArcLengthParametrization,
  steps: number,
  range: { readonly from?: number; readonly to?: number } = {},
): PositionsAndTangents {
  const curve = path.curve;
  const speedZero = speedZeroOf(path);
  const s = stepArcLengths(path, steps, range);
  const positions = new Array<Vec3>(s.length);
  const found = new Array<Vec3 | null>(s.length);
  let missing = false;
  for (let i = 0; i < s.length; i++) {
    const u = parameterAt(path, s[i] as number);
    positions[i] = curve.point(u);
    const d = curve.firstDerivative(u);
    const m = Math.max(Math.abs(d[0]), Math.abs(d[1]), Math.abs(d[2]));
    if (m > speedZero && m < Infinity) {
      const x = d[0] / m;
      const y = d[1] / m;
      const z = d[2] / m;
      const l = Math.sqrt(x * x + y * y + z * z);
      found[i] = [x / l, y / l, z / l];
    } else {
      const t = unitTangent(d, curve.secondDerivative(u), speedZero);
      found[i] = t ? t.tangent : null;
      missing ||= t === null;
    }
  }
  return { s, positions, tangents: missing ? fillTangents(found) : (found as Vec3[]) };
}

/** Missing tangents from the nearest sample that has one; the x axis if none has. */
function fillTangents(found: readonly (Vec3 | null)[]): Vec3[] {
  return found.map((tangent, i) => {
    if (tangent) return tangent;
    for (let d = 1; d < found.length; d++) {
      const before = found[i - d];
      if (before) return before;
      const after = found[i + d];
      if (after) return after;
    }
    return [1, 0, 0];
  });
}
