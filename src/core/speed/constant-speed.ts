/**
 * Constant speed, the lecture's "simplest (and dullest) control": equal distance in equal time,
 * s(t) = t, v = 1, a = 0 on t ∈ [0, 1] (times outside are clamped). Exact.
 */
import { clampTime, type DistanceTime } from './distance-time';

export const constantSpeed: DistanceTime = {
  kind: 'constant speed',
  position: (t) => clampTime(t),
  velocity: () => 1,
  acceleration: () => 0,
  breakpoints: [0, 1],
};
