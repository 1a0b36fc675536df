/**
 * Key sign fixing for chains of keys: each key is replaced by whichever of ±qᵢ makes its dot
 * product with the (already fixed) previous key ≥ 0. Every segment of a chain then takes the short
 * way and the quaternion path itself is continuous at the keys (no jump from q to −q), which squad
 * and the Bézier curve need: their control points are built from logs of neighbouring keys.
 */
import { requireFiniteQuaternion, type Quaternion } from './quaternion';
import { alignForPathUnchecked } from './shortest-path';

/**
 * The keys with signs fixed so that consecutive dot products are ≥ 0 (or, with `longPath`, < 0,
 * so every segment goes the long way, as `alignForPath` decides for a single pair). The first key
 * is kept as it is. Each output is the same rotation as its input.
 */
export function fixKeySigns(keys: readonly Quaternion[], longPath = false): Quaternion[] {
  keys.forEach((q, i) => requireFiniteQuaternion(q, `keys[${i}]`));
  const fixed: Quaternion[] = [];
  for (const q of keys) {
    const previous = fixed[fixed.length - 1];
    fixed.push(previous === undefined ? q : alignForPathUnchecked(previous, q, longPath));
  }
  return fixed;
}
