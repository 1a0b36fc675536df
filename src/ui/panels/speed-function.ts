/**
 * The distance–time function s(t) of a SpeedSpec for the editor's plots and warnings: the core's
 * `createDistanceTime` (a keyed spec with `monotone` set gets the Fritsch–Carlson velocities),
 * cached per spec object, since scenes are immutable and one render asks several times.
 */
import type { DistanceTime } from '../../core/speed/distance-time';
import { createDistanceTime } from '../../core/speed/speed-function';
import type { SpeedSpec } from '../../sim/scene';

const cache = new WeakMap<SpeedSpec, DistanceTime>();

export function speedFunction(spec: SpeedSpec): DistanceTime {
  let ease = cache.get(spec);
  if (ease === undefined) {
    ease = createDistanceTime(spec);
    cache.set(spec, ease);
  }
  return ease;
}
