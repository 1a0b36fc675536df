/**
 * Anticipation, the lecture's "when we move, we anticipate curves" (like a car's lights that do
 * not follow the road): the object looks at the point P(s + δs) ahead on its own path, δs in arc
 * length, instead of along the tangent. The frame's `tangent` is then the look direction
 * (normalized P(s + δs) − P(s)), not the path's tangent; its up comes from the up vector.
 */
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import { requireFinite } from '../errors';
import { FRAME_RELATIVE_SPEED_ZERO } from '../tolerance';
import { length, sub, type Vec3 } from '../vector';
import { aheadArcLength } from './banking';
import { unitVector, type Frame } from './frame';
import { pointAt, samplePathAt } from './samples';
import { upVectorFrame } from './up-vector';

export type AnticipationStatus = 'ok' | 'target-at-object' | 'tangent-parallel-to-up';

export interface AnticipationFrame {
  readonly frame: Frame;
  /** The point looked at, P(s + δs). */
  readonly target: Vec3;
  readonly status: AnticipationStatus;
}

/**
 * The frame at s looking at P(s + δs) (δs = `lookAhead` ≥ 0 typical, scene units; clamped to the
 * path, or wrapped on a closed one), with up `up` (default world y). Exact to the
 * parametrization's accuracy (u ≲ 1e-11).
 *
 * Degenerate input: where the target is at the object (δs = 0, the end of an open path, a
 * stationary stretch, a path of length 0: |P(s + δs) − P(s)| ≤ `FRAME_RELATIVE_SPEED_ZERO`·L,
 * the relative threshold of a zero speed) the path's tangent at s is used, status
 * 'target-at-object'; a look direction along `up` keeps the previous roll (`upVectorFrame`).
 */
export function anticipationFrameAt(
  path: ArcLengthParametrization,
  s: number,
  lookAhead: number,
  options: { readonly up?: Vec3; readonly closed?: boolean; readonly previous?: Frame } = {},
): AnticipationFrame {
  requireFinite(lookAhead, 'lookAhead');
  const here = samplePathAt(path, s);
  const target = pointAt(
    path,
    aheadArcLength(path.length, here.s, lookAhead, options.closed ?? false),
  );
  const toward = sub(target, here.position);
  const distance = length(toward);
  const atObject = !(distance > FRAME_RELATIVE_SPEED_ZERO * (path.length as number));
  const direction: Vec3 = (atObject ? null : unitVector(toward)) ?? here.tangent;
  const framed = upVectorFrame(direction, options.up ?? [0, 1, 0], options.previous);
  return {
    frame: framed.frame,
    target,
    status: atObject ? 'target-at-object' : framed.status,
  };
}
