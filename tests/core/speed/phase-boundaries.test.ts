import { describe, expect, it } from 'vitest';
import type { DistanceTime } from '../../../src/core/speed/distance-time';
import { easeParabolic } from '../../../src/core/speed/ease-parabolic';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { easeSineCruise } from '../../../src/core/speed/ease-sine-cruise';
import { generalDistanceTime } from '../../../src/core/speed/general-distance-time';
import { SPEED_PRESETS } from '../../../src/core/speed/presets';
import { createDistanceTime } from '../../../src/core/speed/speed-function';

/**
 * The one-sided rule of `distance-time.ts`: at a split the piece on the right is used, at t = 1
 * the piece on the left. With an empty phase (t₁ = t₂, t₁ = 0, t₂ = 1) the piece on a side is
 * the nearest non-empty one, never the empty phase itself. The one-sided limits are read δ away
 * from the split, where every piece is smooth: a(b ± δ) differs from the limit by O(δ).
 */
const delta = 1e-9;

const splitPairs: readonly (readonly [number, number])[] = [
  [0, 0],
  [0, 0.5],
  [0, 1],
  [0.5, 0.5],
  [0.25, 0.75],
  [0.5, 1],
  [1, 1],
  [0.3, 0.3],
];

const cases: readonly (readonly [string, DistanceTime])[] = [
  ['sine ease', easeSine],
  ...splitPairs.map(([t1, t2]) => [`sine-cruise(${t1}, ${t2})`, easeSineCruise(t1, t2)] as const),
  ...splitPairs.map(([t1, t2]) => [`parabolic(${t1}, ${t2})`, easeParabolic(t1, t2)] as const),
  [
    'keys with accelerations',
    generalDistanceTime([
      { t: 0, s: 0, v: 0, a: 4 },
      { t: 0.5, s: 0.5, v: 1, a: -3 },
      { t: 1, s: 1, v: 0, a: -2 },
    ]),
  ],
  ...SPEED_PRESETS.map(
    (preset) => [`preset ${preset.id}`, createDistanceTime(preset.spec)] as const,
  ),
];

function splitsOf(ease: DistanceTime): number[] {
  const extra = 't1' in ease && 't2' in ease ? [ease.t1 as number, ease.t2 as number] : [];
  return [...new Set([...ease.breakpoints, ...extra])].sort((a, b) => a - b);
}

describe('every ease at its splits and ends, empty phases included', () => {
  for (const [name, ease] of cases) {
    for (const split of splitsOf(ease)) {
      const side = split < 1 ? 'right' : 'left';
      it(`${name} at t = ${split} gives the ${side}-hand acceleration, position and velocity`, () => {
        const near = split < 1 ? split + delta : split - delta;
        const scale = Math.max(1, Math.abs(ease.acceleration(near)));
        expect(Math.abs(ease.acceleration(split) - ease.acceleration(near))).toBeLessThan(
          1e-6 * scale,
        );
        expect(Math.abs(ease.velocity(split) - ease.velocity(near))).toBeLessThan(1e-6 * scale);
        expect(Math.abs(ease.position(split) - ease.position(near))).toBeLessThan(1e-6);
      });
    }
  }

  it('parabolic(1, 1) is s = t² and keeps a = 2 at t = 1 (regression: the empty cruise gave 0)', () => {
    const ease = easeParabolic(1, 1);
    expect(ease.position(1)).toBe(1);
    expect(ease.velocity(1)).toBe(2);
    expect(ease.acceleration(1)).toBe(2);
  });

  it('parabolic(0, 0) decelerates from t = 0: a = −2, v = 2', () => {
    const ease = easeParabolic(0, 0);
    expect(ease.acceleration(0)).toBe(-2);
    expect(ease.velocity(0)).toBe(2);
    expect(ease.acceleration(1)).toBe(-2);
  });

  it('parabolic(0.3, 0.3) at t₁ = t₂ gives the deceleration, not the empty cruise', () => {
    const ease = easeParabolic(0.3, 0.3);
    expect(ease.acceleration(0.3)).toBeCloseTo(-ease.decelerationRate, 14);
  });
});
