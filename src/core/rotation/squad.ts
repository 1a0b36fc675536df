/**
 * Shoemake's squad, spherical quadrangle interpolation (K. Shoemake, "Quaternion calculus and fast
 * animation", SIGGRAPH 1987 course notes; E. B. Dam, M. Koch, M. Lillholm, "Quaternions,
 * interpolation and animation", DIKU TR-98/5, §6.2): between keys qᵢ and qᵢ₊₁ with intermediate
 * control quaternions sᵢ, sᵢ₊₁,
 *
 *   squad(qᵢ, qᵢ₊₁, sᵢ, sᵢ₊₁, h) = slerp(slerp(qᵢ, qᵢ₊₁, h), slerp(sᵢ, sᵢ₊₁, h), 2h(1 − h)),
 *
 * the spherical analogue of a cubic built by nested linear interpolations. With the standard
 *
 *   sᵢ = qᵢ·exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4)
 *
 * consecutive segments have the same tangent at the shared key, so the curve is C¹ in h (the
 * lecture's smooth alternative to a chain of slerps, whose angular velocity jumps at every key).
 */
import { requireFinite } from '../errors';
import type { Vec3 } from '../vector';
import { expPureUnchecked, logUnitUnchecked } from './exp-log';
import { multiplyUnchecked, requireFiniteQuaternion, type Quaternion } from './quaternion';
import { AT_REST, slerpWithDerivative, type QuaternionWithDerivative } from './slerp-derivative';

/**
 * The squad segment at h (unit quaternions, no sign choice: fix key signs first). Exact at the
 * ends: h = 0 gives qᵢ, h = 1 gives qᵢ₊₁. h outside [0, 1] extrapolates.
 */
export function squad(
  qi: Quaternion,
  qNext: Quaternion,
  si: Quaternion,
  sNext: Quaternion,
  h: number,
): Quaternion {
  requireFiniteQuaternion(qi, 'qi');
  requireFiniteQuaternion(qNext, 'qNext');
  requireFiniteQuaternion(si, 'si');
  requireFiniteQuaternion(sNext, 'sNext');
  requireFinite(h, 'h');
  return squadWithDerivative(qi, qNext, si, sNext, h).value;
}

/**
 * @internal The squad segment and its exact derivative d/dh, by differentiating the three composed
 * slerps (see `slerpWithDerivative`): the inner ones move their results at rates a′, b′, the outer
 * parameter 2h(1 − h) moves at 2 − 4h.
 */
export function squadWithDerivative(
  qi: Quaternion,
  qNext: Quaternion,
  si: Quaternion,
  sNext: Quaternion,
  h: number,
): QuaternionWithDerivative {
  const keys = slerpWithDerivative(qi, AT_REST, qNext, AT_REST, h, 1);
  const controls = slerpWithDerivative(si, AT_REST, sNext, AT_REST, h, 1);
  return slerpWithDerivative(
    keys.value,
    keys.derivative,
    controls.value,
    controls.derivative,
    2 * h * (1 - h),
    2 - 4 * h,
  );
}

/**
 * Shoemake's intermediate control quaternion for uniformly spaced keys,
 * sᵢ = qᵢ·exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4), for unit, sign-fixed keys.
 */
export function squadIntermediate(
  previous: Quaternion,
  current: Quaternion,
  next: Quaternion,
): Quaternion {
  requireFiniteQuaternion(previous, 'previous');
  requireFiniteQuaternion(current, 'current');
  requireFiniteQuaternion(next, 'next');
  const inverse: Quaternion = [current[0], -current[1], -current[2], -current[3]];
  const toNext = logUnitUnchecked(multiplyUnchecked(inverse, next));
  const toPrevious = logUnitUnchecked(multiplyUnchecked(inverse, previous));
  return multiplyUnchecked(
    current,
    expPureUnchecked([
      -(toNext[0] + toPrevious[0]) / 4,
      -(toNext[1] + toPrevious[1]) / 4,
      -(toNext[2] + toPrevious[2]) / 4,
    ]),
  );
}

/** The control quaternions on either side of each key: segment i uses outgoing[i], incoming[i+1]. */
export interface SquadControls {
  readonly incoming: readonly Quaternion[];
  readonly outgoing: readonly Quaternion[];
}

/**
 * @internal Control quaternions for keys at arbitrary times, chosen so the angular velocity in
 * time (not only the tangent in h) is continuous at every key. With Lᵢ± = log(qᵢ⁻¹qᵢ±₁) (half
 * rotation vectors in the key's own frame) and the intervals Δ± to the neighbours, the body-frame
 * velocity at the key is taken as the central difference Tᵢ = (Lᵢ₊ − Lᵢ₋)/(Δ₋ + Δ₊) (half the
 * angular velocity), and the controls are placed so each segment leaves and enters with it:
 *
 *   outgoing sᵢ = qᵢ·exp((TᵢΔ₊ − Lᵢ₊)/2),   incoming sᵢ = qᵢ·exp(−(TᵢΔ₋ + Lᵢ₋)/2)
 *
 * (squad's tangent at h = 0 is Lᵢ₊ + 2·log(qᵢ⁻¹sᵢ)). For equal intervals both reduce to Shoemake's
 * sᵢ above. End keys get a reflected neighbour (q₋₁ = q₀·(q₀⁻¹q₁)⁻¹ at the same interval), which
 * makes the controls there equal to the keys: two keys give exactly slerp, at constant speed.
 * Keys must be unit and sign-fixed, times strictly increasing.
 */
export function squadControls(
  keys: readonly Quaternion[],
  times: readonly number[],
): SquadControls {
  const incoming: Quaternion[] = [];
  const outgoing: Quaternion[] = [];
  const count = keys.length;
  for (let i = 0; i < count; i += 1) {
    const q = keys[i] as Quaternion;
    const inverse: Quaternion = [q[0], -q[1], -q[2], -q[3]];
    const next = keys[i + 1];
    const previous = keys[i - 1];
    if (next === undefined && previous === undefined) {
      incoming.push(q);
      outgoing.push(q);
      continue;
    }
    // A missing neighbour is the reflection of the other one through qᵢ, at the same interval.
    const towardNext = next && logUnitUnchecked(multiplyUnchecked(inverse, next));
    const towardPrevious = previous && logUnitUnchecked(multiplyUnchecked(inverse, previous));
    const toNext: Vec3 = towardNext ?? negated(towardPrevious as Vec3);
    const toPrevious: Vec3 = towardPrevious ?? negated(toNext);
    const after = next
      ? (times[i + 1] as number) - (times[i] as number)
      : (times[i] as number) - (times[i - 1] as number);
    const before = previous ? (times[i] as number) - (times[i - 1] as number) : after;
    const span = before + after;
    const velocity: Vec3 = [
      (toNext[0] - toPrevious[0]) / span,
      (toNext[1] - toPrevious[1]) / span,
      (toNext[2] - toPrevious[2]) / span,
    ];
    outgoing.push(
      multiplyUnchecked(
        q,
        expPureUnchecked([
          (velocity[0] * after - toNext[0]) / 2,
          (velocity[1] * after - toNext[1]) / 2,
          (velocity[2] * after - toNext[2]) / 2,
        ]),
      ),
    );
    incoming.push(
      multiplyUnchecked(
        q,
        expPureUnchecked([
          -(velocity[0] * before + toPrevious[0]) / 2,
          -(velocity[1] * before + toPrevious[1]) / 2,
          -(velocity[2] * before + toPrevious[2]) / 2,
        ]),
      ),
    );
  }
  return { incoming, outgoing };
}

const negated = (v: Vec3): Vec3 => [-v[0], -v[1], -v[2]];
