/**
 * Constant speed, the lecture's "simplest (and dullest) control": equal distance in equal time,
 * s(t) = t, v = 1, a = 0 on t ∈ [0, 1] (times outside are clamped). Exact.
 */
import { checkedTime, type DistanceTime } from './distance-time';

export const constantSpeed: DistanceTime = {
  kind: 'constant speed',
  position: (t) => checkedTime(t),
  velocity: (t) => (checkedTime(t), 1),
  acceleration: (t) => (checkedTime(t), 0),
  breakpoints: [0, 1],
};
