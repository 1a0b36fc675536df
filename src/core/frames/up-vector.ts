/**
 * The up-vector frame (Blender's and Maya's "follow path" with an up axis): the tangent and the
 * up vector made perpendicular to it, N = (U − (U·T)T)/|…|, B = T × N. The object stays upright
 * (no roll about the vertical at all), which is what a car or a walker wants, and is undefined
 * where the path runs along the up vector (a vertical climb).
 */
import { requireFiniteVec3 } from '../errors';
import { PARALLEL_UNIT_VECTORS_SINE } from '../tolerance';
import { cross, dot, length, type Vec3 } from '../vector';
import { frameFromTangentAndNormal, perpendicularNormal, unitVector, type Frame } from './frame';

/** Why a frame is what it is: the panel shows this. */
export type UpVectorStatus = 'ok' | 'tangent-parallel-to-up';

export interface UpVectorFrame {
  readonly frame: Frame;
  readonly status: UpVectorStatus;
}

/**
 * The up-vector frame at the unit `tangent` with `up` (any non-zero length; world up is
 * [0, 1, 0]). Exact to round-off.
 *
 * Degenerate input: where sin∠(T, U) < `PARALLEL_UNIT_VECTORS_SINE` (or U = 0) the frame has no
 * up; the previous frame's normal made perpendicular to T is kept (its roll), or without a
 * previous frame (or one whose normal is along T too) `perpendicularNormal(T)`. Status
 * 'tangent-parallel-to-up' then. Never NaN; a non-finite `up` raises RangeError.
 */
export function upVectorFrame(tangent: Vec3, up: Vec3, previous?: Frame): UpVectorFrame {
  requireFiniteVec3(up, 'up');
  const unitUp = unitVector(up);
  const sine = unitUp ? length(cross(tangent, unitUp)) : 0;
  if (sine >= PARALLEL_UNIT_VECTORS_SINE) {
    const frame = frameFromTangentAndNormal(tangent, unitUp as Vec3);
    if (frame) return { frame, status: 'ok' };
  }
  const kept = previous ? frameFromTangentAndNormal(tangent, previous.normal) : null;
  const usable =
    kept && previous && Math.abs(dot(previous.normal, tangent)) < 1 - PARALLEL_UNIT_VECTORS_SINE;
  const frame = usable
    ? kept
    : (frameFromTangentAndNormal(tangent, perpendicularNormal(tangent)) as Frame);
  return { frame, status: 'tangent-parallel-to-up' };
}

/** `upVectorFrame` along unit tangents in path order, each falling back on its predecessor. */
export function upVectorFrames(tangents: readonly Vec3[], up: Vec3): UpVectorFrame[] {
  const result: UpVectorFrame[] = [];
  let previous: Frame | undefined;
  for (const tangent of tangents) {
    const next = upVectorFrame(tangent, up, previous);
    result.push(next);
    previous = next.frame;
  }
  return result;
}
