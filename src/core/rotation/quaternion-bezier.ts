/**
 * The quaternion Bézier curve (K. Shoemake, "Animating rotation with quaternion curves",
 * SIGGRAPH 1985, §5): a cubic Bézier on S³ evaluated by de Casteljau's algorithm with slerp in
 * place of linear interpolation. Between keys qᵢ and qᵢ₊₁ the control points aᵢ (after qᵢ) and
 * bᵢ₊₁ (before qᵢ₊₁) are placed by Shoemake's "double / bisect" construction,
 *
 *   āᵢ = Bisect(Double(qᵢ₋₁, qᵢ), qᵢ₊₁),   aᵢ = slerp(qᵢ, āᵢ, 1/3),   bᵢ = Double(aᵢ, qᵢ),
 *
 * where Double(p, q) = 2(p·q)q − p reflects p through q and Bisect(p, q) = (p + q)/|p + q|: the
 * tangent at qᵢ is the average of the incoming direction (continued through qᵢ) and the outgoing
 * one, and bᵢ, qᵢ, aᵢ lie on one great circle with qᵢ in the middle, so the curve is C¹ in h.
 */
import { requireFinite } from '../errors';
import type { Vec3 } from '../vector';
import { expPureUnchecked, logUnitUnchecked } from './exp-log';
import {
  multiplyUnchecked,
  normalizeQuaternionOr,
  requireFiniteQuaternion,
  type Quaternion,
} from './quaternion';
import { AT_REST, slerpWithDerivative, type QuaternionWithDerivative } from './slerp-derivative';

/**
 * The cubic quaternion Bézier with control points p0, p1, p2, p3 at h, by de Casteljau with slerp
 * (no sign choice: neighbouring control points must have dot ≥ 0). Exact at h = 0 (p0) and
 * h = 1 (p3).
 */
export function quaternionBezier(
  p0: Quaternion,
  p1: Quaternion,
  p2: Quaternion,
  p3: Quaternion,
  h: number,
): Quaternion {
  requireFiniteQuaternion(p0, 'p0');
  requireFiniteQuaternion(p1, 'p1');
  requireFiniteQuaternion(p2, 'p2');
  requireFiniteQuaternion(p3, 'p3');
  requireFinite(h, 'h');
  return quaternionBezierWithDerivative(p0, p1, p2, p3, h).value;
}

/**
 * @internal de Casteljau with slerp, carrying exact derivatives through the three levels
 * (`slerpWithDerivative`): level one has fixed ends, the next levels slerp between moving points.
 */
export function quaternionBezierWithDerivative(
  p0: Quaternion,
  p1: Quaternion,
  p2: Quaternion,
  p3: Quaternion,
  h: number,
): QuaternionWithDerivative {
  const p01 = slerpWithDerivative(p0, AT_REST, p1, AT_REST, h, 1);
  const p12 = slerpWithDerivative(p1, AT_REST, p2, AT_REST, h, 1);
  const p23 = slerpWithDerivative(p2, AT_REST, p3, AT_REST, h, 1);
  const p012 = slerpWithDerivative(p01.value, p01.derivative, p12.value, p12.derivative, h, 1);
  const p123 = slerpWithDerivative(p12.value, p12.derivative, p23.value, p23.derivative, h, 1);
  return slerpWithDerivative(p012.value, p012.derivative, p123.value, p123.derivative, h, 1);
}

/** Control points beside each key: segment i is (keys[i], after[i], before[i+1], keys[i+1]). */
export interface BezierControls {
  readonly before: readonly Quaternion[];
  readonly after: readonly Quaternion[];
}

/**
 * @internal Shoemake's double/bisect control points, extended to keys at arbitrary times so that
 * the angular velocity in time is continuous at each key. The incoming motion is continued past qᵢ
 * for the next interval, D = qᵢ·exp(−Lᵢ₋·Δ₊/Δ₋) with Lᵢ₋ = log(qᵢ⁻¹qᵢ₋₁) (for equal intervals
 * D = Double(qᵢ₋₁, qᵢ)); āᵢ = Bisect(D, qᵢ₊₁); τ = log(qᵢ⁻¹āᵢ) is the tangent per unit h of the
 * outgoing segment. Then aᵢ = qᵢ·exp(τ/3) (= slerp(qᵢ, āᵢ, 1/3)) and bᵢ = qᵢ·exp(−τ·Δ₋/(3Δ₊))
 * (= Double(aᵢ, qᵢ) for equal intervals): a Bézier leaves p0 with tangent 3·log(p0⁻¹p1).
 * End keys get a reflected neighbour, so two keys give control points at 1/3 and 2/3 of the arc
 * and the curve is slerp. Degenerate input: D = −qᵢ₊₁ (no bisector) falls back to āᵢ = qᵢ₊₁.
 * Keys must be unit and sign-fixed, times strictly increasing.
 */
export function bezierControls(
  keys: readonly Quaternion[],
  times: readonly number[],
): BezierControls {
  const before: Quaternion[] = [];
  const after: Quaternion[] = [];
  const count = keys.length;
  for (let i = 0; i < count; i += 1) {
    const q = keys[i] as Quaternion;
    if (count === 1) {
      before.push(q);
      after.push(q);
      continue;
    }
    const inverse: Quaternion = [q[0], -q[1], -q[2], -q[3]];
    let tangent: Vec3;
    let ratio: number; // Δ₋/Δ₊
    if (i === count - 1) {
      // Reflected next key: the incoming motion continued, so D is itself the bisector.
      const toPrevious = logUnitUnchecked(multiplyUnchecked(inverse, keys[i - 1] as Quaternion));
      tangent = [-toPrevious[0], -toPrevious[1], -toPrevious[2]];
      ratio = 1;
    } else {
      const next = keys[i + 1] as Quaternion;
      const afterSpan = (times[i + 1] as number) - (times[i] as number);
      let continued: Quaternion;
      if (i === 0) {
        continued = next;
        ratio = 1;
      } else {
        const beforeSpan = (times[i] as number) - (times[i - 1] as number);
        const toPrevious = logUnitUnchecked(multiplyUnchecked(inverse, keys[i - 1] as Quaternion));
        const k = -afterSpan / beforeSpan;
        continued = multiplyUnchecked(
          q,
          expPureUnchecked([toPrevious[0] * k, toPrevious[1] * k, toPrevious[2] * k]),
        );
        ratio = beforeSpan / afterSpan;
      }
      const sum: Quaternion = [
        continued[0] + next[0],
        continued[1] + next[1],
        continued[2] + next[2],
        continued[3] + next[3],
      ];
      const bisector = normalizeQuaternionOr(sum, next);
      tangent = logUnitUnchecked(multiplyUnchecked(inverse, bisector));
    }
    after.push(
      multiplyUnchecked(q, expPureUnchecked([tangent[0] / 3, tangent[1] / 3, tangent[2] / 3])),
    );
    const k = -ratio / 3;
    before.push(
      multiplyUnchecked(q, expPureUnchecked([tangent[0] * k, tangent[1] * k, tangent[2] * k])),
    );
  }
  return { before, after };
}
