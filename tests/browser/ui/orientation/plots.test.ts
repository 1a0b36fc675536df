// The orientation plots' curves: angles from the first key and angular speeds per method, from
// the paths of sim/orientation/paths.ts (checked there against closed forms and three.js).
import { describe, expect, it } from 'vitest';
import type { OrientationSpec } from '../../../../src/sim/scene';
import { angularSpeedAt } from '../../../../src/sim/orientation/paths';
import { ORIENTATION_PRESETS } from '../../../../src/sim/orientation/presets';
import { orientationCurves } from '../../../../src/ui/orientation/plots';

const DEGREE = Math.PI / 180;

describe('no keys', () => {
  it('no keys: nothing to plot', () => {
    const empty: OrientationSpec = {
      mode: 'keys',
      method: 'slerp',
      longPath: false,
      ghosts: true,
      keys: [],
    };
    expect(orientationCurves(empty, 120)).toBeNull();
  });
});

describe('the plotted curves', () => {
  const threeKeys = ORIENTATION_PRESETS.find((p) => p.id === 'three-keys-chain-vs-squad')!.spec(
    120,
  );
  const curves = orientationCurves(threeKeys, 120)!;
  const speed = (method: 'slerp' | 'squad' | 'bezier', frame: number): number =>
    curves.speeds.get(method)![curves.frames.indexOf(frame)]!;

  it('the slerp chain’s speed is flat per segment and jumps at the middle key; squad’s does not', () => {
    // 90° about Y in 40 frames, then 90° about X in 80 frames.
    expect(speed('slerp', 20)).toBeCloseTo(2.25, 10);
    expect(speed('slerp', 80)).toBeCloseTo(1.125, 10);
    const before = angularSpeedAt(threeKeys, 40 - 1e-6, 'slerp') / DEGREE;
    const after = angularSpeedAt(threeKeys, 40 + 1e-6, 'slerp') / DEGREE;
    expect(before - after).toBeCloseTo(1.125, 8);
    // Squad (and Bézier): C¹, the speed on both sides of the key agrees to 1e-4 °/frame.
    for (const method of ['squad', 'bezier'] as const) {
      const left = angularSpeedAt(threeKeys, 40 - 1e-6, method) / DEGREE;
      const right = angularSpeedAt(threeKeys, 40 + 1e-6, method) / DEGREE;
      expect(Math.abs(left - right)).toBeLessThan(1e-4);
      expect(speed(method, 40)).toBeGreaterThan(0);
    }
  });

  it('the slerp chain’s angle from the first key is linear on the first segment', () => {
    const angles = curves.angles.get('slerp')!;
    for (const f of [0, 10, 20, 30, 40])
      expect(angles[curves.frames.indexOf(f)]).toBeCloseTo(2.25 * f, 10);
  });
});
