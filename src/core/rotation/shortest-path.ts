/**
 * The lecture's shortest path: q and −q are the same orientation, so an interpolation from q₁ may
 * aim at q₂ or at −q₂. The arc to whichever has the positive dot product with q₁ is the shorter
 * (cos θ = q₁·q₂ > 0 means θ < 90° on S³, a rotation of less than 180°); the other is the long way.
 */
import { requireFiniteQuaternion, type Quaternion } from './quaternion';

/** Options shared by the interpolations of two rotations. */
export interface PathOptions {
  /** Take the long way round: aim at whichever of ±q₂ has q₁·q₂ < 0. Default false. */
  readonly longPath?: boolean;
}

/**
 * The end point the interpolation from `from` should aim at: `to` or `−to`. Shortest path: −to
 * when from·to < 0. Long path: −to when from·to ≥ 0, so that at exactly 180° (from·to = 0, both
 * arcs equally long) the long path is still the other arc, turning the other way round.
 */
export function alignForPath(from: Quaternion, to: Quaternion, longPath = false): Quaternion {
  requireFiniteQuaternion(from, 'from');
  requireFiniteQuaternion(to, 'to');
  return alignForPathUnchecked(from, to, longPath);
}

/** @internal */
export function alignForPathUnchecked(
  from: Quaternion,
  to: Quaternion,
  longPath: boolean,
): Quaternion {
  const cosine = from[0] * to[0] + from[1] * to[1] + from[2] * to[2] + from[3] * to[3];
  const flip = longPath ? cosine >= 0 : cosine < 0;
  return flip ? [-to[0], -to[1], -to[2], -to[3]] : to;
}
