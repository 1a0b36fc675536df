// What the orientation views and plots draw: every method's path over the timeline and the
// rotation-vector picture of S³ — checked against closed forms and against three.js's
// Quaternion.slerpQuaternions as an independent peer. The plotted curves: ui/orientation/plots.
import { describe, expect, it } from 'vitest';
import { Quaternion as ThreeQuaternion } from 'three';
import type { OrientationSpec, Quaternion } from '../../../src/sim/scene';
import {
  angularSpeedAt,
  orientationAt,
  orientationPath,
  sampleFrames,
} from '../../../src/sim/orientation/paths';
import { rotationDegrees } from '../../../src/sim/orientation/presets';

const IDENTITY: Quaternion = [1, 0, 0, 0];
const DEGREE = Math.PI / 180;

const twoKeys = (angle: number, longPath = false): OrientationSpec => ({
  mode: 'keys',
  method: 'slerp',
  longPath,
  ghosts: true,
  keys: [
    { frame: 0, q: IDENTITY },
    { frame: 120, q: rotationDegrees([0, 1, 0], angle) },
  ],
});

describe('sampleFrames', () => {
  it('takes every frame of a short timeline, both ends included', () => {
    expect(sampleFrames(4)).toEqual([0, 1, 2, 3, 4]);
  });

  it('caps a long timeline at the sample count, still ending on the last frame', () => {
    const frames = sampleFrames(100_000, 480);
    expect(frames.length).toBe(481);
    expect(frames[0]).toBe(0);
    expect(frames.at(-1)).toBe(100_000);
  });
});

describe('orientation paths', () => {
  it('slerp agrees with three.js slerpQuaternions for 170° keys', () => {
    const spec = twoKeys(170);
    const a = new ThreeQuaternion(0, 0, 0, 1);
    const q2 = spec.keys[1]!.q;
    const b = new ThreeQuaternion(q2[1], q2[2], q2[3], q2[0]);
    for (const frame of [0, 7, 30, 60, 93, 120]) {
      const ours = orientationAt(spec, frame, 'slerp')!.rotation;
      const peer = new ThreeQuaternion().slerpQuaternions(a, b, frame / 120);
      [peer.w, peer.x, peer.y, peer.z].forEach((c, i) => expect(ours[i]).toBeCloseTo(c, 12));
    }
  });

  it('lerp leaves the unit sphere by the closed form |q|² = (1 + cos(θ/2))/2 at the middle', () => {
    const at = orientationAt(twoKeys(170), 60, 'lerp')!;
    expect(at.norm ** 2).toBeCloseTo((1 + Math.cos(85 * DEGREE)) / 2, 14);
    // Its rotation is nlerp's.
    const nlerp = orientationAt(twoKeys(170), 60, 'nlerp')!;
    at.rotation.forEach((c, i) => expect(c).toBeCloseTo(nlerp.rotation[i]!, 15));
    expect(nlerp.norm).toBeCloseTo(1, 15);
  });

  it('slerp turns at the constant exact rate θ / frames; the long path at (2π − θ) / frames', () => {
    const path = orientationPath(twoKeys(170), 'slerp', sampleFrames(120))!;
    for (const w of path.angularSpeed) expect(w).toBeCloseTo((170 * DEGREE) / 120, 13);
    const long = orientationPath(twoKeys(170, true), 'slerp', sampleFrames(120))!;
    for (const w of long.angularSpeed) expect(w).toBeCloseTo((190 * DEGREE) / 120, 13);
  });

  it('nlerp is fastest in the middle: 1.24 × slerp’s rate for 170°', () => {
    const spec = twoKeys(170);
    // d/du of 2·atan2(u sin h, 1 − u + u cos h) at u = ½ is 4 sin h / (1 + cos h) = 4 tan(h/2).
    const middle = 4 * Math.tan((85 * DEGREE) / 2);
    expect(angularSpeedAt(spec, 60, 'nlerp') * 120).toBeCloseTo(middle, 12);
    expect(middle / (170 * DEGREE)).toBeCloseTo(1.2353, 4);
  });

  it('no keys: nothing to draw', () => {
    const empty: OrientationSpec = { ...twoKeys(10), keys: [] };
    expect(orientationAt(empty, 3, 'slerp')).toBeNull();
    expect(orientationPath(empty, 'slerp', [0, 1])).toBeNull();
  });
});
