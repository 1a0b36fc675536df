/**
 * Normalized linear interpolation: the chord (lerp) projected back onto S³. Every result is a
 * unit quaternion of the rotation the chord stands for, but equal steps in u are still unequal
 * angles (fastest in the middle): the projection of a uniformly traversed chord onto the arc.
 */
import { requireFinite } from '../errors';
import { normalizeQuaternionOr, requireFiniteQuaternion, type Quaternion } from './quaternion';
import { lerpUnchecked } from './lerp';
import { alignForPathUnchecked, type PathOptions } from './shortest-path';

/**
 * normalize((1 − u)·q₁ + u·q₂′) with q₂′ = ±q₂ chosen by `alignForPath`. Exact at u = 0 (q₁) and
 * u = 1 (q₂′); unit to 1 ulp elsewhere.
 *
 * Degenerate input: when the chord passes through 0 (q₂′ = −q₁, only possible on the long path
 * between equal rotations, at u = ½) there is no direction; q₁ is returned, the fallback of
 * `normalizeQuaternionOr` (every other point of that chord is ±q₁, so the rotation stays put).
 */
export function nlerp(
  q1: Quaternion,
  q2: Quaternion,
  u: number,
  options: PathOptions = {},
): Quaternion {
  requireFiniteQuaternion(q1, 'q1');
  requireFiniteQuaternion(q2, 'q2');
  requireFinite(u, 'u');
  return nlerpUnchecked(q1, alignForPathUnchecked(q1, q2, options.longPath ?? false), u);
}

/** @internal */
export function nlerpUnchecked(q1: Quaternion, q2: Quaternion, u: number): Quaternion {
  if (u === 0) return q1;
  if (u === 1) return q2;
  return normalizeQuaternionOr(lerpUnchecked(q1, q2, u), q1);
}
