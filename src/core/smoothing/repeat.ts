/** @internal A channel operation applied `passes` times to x, y and z. */
import type { Vec3 } from '../vector';
import { mapChannels } from './samples';

export function filterPointsMany(
  points: readonly Vec3[],
  passes: number,
  operation: (channel: Float64Array) => Float64Array,
): Vec3[] {
  return mapChannels(points, (channel) => {
    let current = channel;
    for (let pass = 0; pass < passes; pass++) current = operation(current);
    return current;
  });
}
