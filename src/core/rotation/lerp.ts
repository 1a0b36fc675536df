/**
 * Linear interpolation of quaternions, the chord between two points of S³: (1 − u)·q₁ + u·q₂. The
 * lecture's first attempt: it leaves the unit sphere (|q| dips to cos(θ/2) at u = ½ for an S³
 * angle θ), and though the rotation it stands for (q/|q|, the same as nlerp's) goes the right way,
 * its speed is not constant: equal steps along the chord are unequal arcs on the sphere.
 */
import { requireFinite } from '../errors';
import { requireFiniteQuaternion, type Quaternion } from './quaternion';
import { alignForPathUnchecked, type PathOptions } from './shortest-path';

/**
 * (1 − u)·q₁ + u·q₂′, NOT normalized, where q₂′ = ±q₂ is chosen by `alignForPath` (shortest path
 * unless `longPath`). Exact at u = 0 (q₁) and u = 1 (q₂′). u ∈ [0, 1] interpolates; other finite
 * values extrapolate along the same line.
 */
export function lerp(
  q1: Quaternion,
  q2: Quaternion,
  u: number,
  options: PathOptions = {},
): Quaternion {
  requireFiniteQuaternion(q1, 'q1');
  requireFiniteQuaternion(q2, 'q2');
  requireFinite(u, 'u');
  return lerpUnchecked(q1, alignForPathUnchecked(q1, q2, options.longPath ?? false), u);
}

/** @internal The chord from q1 to q2 exactly as given (no sign choice). */
export function lerpUnchecked(q1: Quaternion, q2: Quaternion, u: number): Quaternion {
  const v = 1 - u;
  return [
    v * q1[0] + u * q2[0],
    v * q1[1] + u * q2[1],
    v * q1[2] + u * q2[2],
    v * q1[3] + u * q2[3],
  ];
}
