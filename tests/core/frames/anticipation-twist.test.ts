import { describe, expect, it } from 'vitest';
import { createHelix } from '../../../src/core/curves/helix';
import { createPolyline } from '../../../src/core/curves/polyline';
import { anticipationFrameAt } from '../../../src/core/frames/anticipation';
import { rollFrame } from '../../../src/core/frames/frame';
import { createFrameTrack } from '../../../src/core/frames/frame-track';
import { twistAngles } from '../../../src/core/frames/twist';
import { distance, maxAbsDifference, sub, normalize } from '../../../src/core/vector';
import { parametrize, sCurve } from './fixtures';

describe('anticipationFrameAt', () => {
  it('looks at P(s + δs): the frame’s direction is the unit chord to it', () => {
    const path = parametrize(createHelix(2, 0, 1));
    const result = anticipationFrameAt(path, 1, 0.5);
    expect(result.status).toBe('ok');
    const here = path.pointAtArcLength(1 as never);
    expect(distance(result.target, path.pointAtArcLength(1.5 as never))).toBe(0);
    expect(
      maxAbsDifference(result.frame.tangent, normalize(sub(result.target, here))!),
    ).toBeLessThan(1e-15);
  });

  it('on a circle of radius R, the look direction leads the tangent by δs/(2R)', () => {
    const R = 2;
    const path = parametrize(createHelix(R, 0, 1));
    const frame = anticipationFrameAt(path, 3, 1).frame;
    const tangent = createFrameTrack(path, { method: 'up-vector', up: [0, 0, 1] }).frameAt(
      3,
    ).tangent;
    const angle = Math.acos(
      Math.min(
        1,
        frame.tangent[0] * tangent[0] +
          frame.tangent[1] * tangent[1] +
          frame.tangent[2] * tangent[2],
      ),
    );
    expect(Math.abs(angle - 1 / (2 * R))).toBeLessThan(1e-7);
  });

  it('at the end of an open path, falls back to the tangent and says so', () => {
    const path = parametrize(
      createPolyline([
        [0, 0, 0],
        [4, 0, 0],
      ]),
    );
    const result = anticipationFrameAt(path, 4, 1);
    expect(result.status).toBe('target-at-object');
    expect(result.frame.tangent).toEqual([1, 0, 0]);
  });

  it('on a closed path, wraps the point ahead around', () => {
    const path = parametrize(createHelix(1, 0, 1));
    const result = anticipationFrameAt(path, path.length - 0.1, 0.3, { closed: true });
    expect(distance(result.target, path.pointAtArcLength(0.2 as never))).toBeLessThan(1e-12);
  });
});

describe('twistAngles', () => {
  it('of a frame list against itself is 0; of a rolled copy, the roll', () => {
    const path = parametrize(createHelix(1, 0.3, 1));
    const rmf = createFrameTrack(path, { method: 'rotation-minimizing', steps: 20 }).frames;
    expect(twistAngles(rmf, rmf).every((a) => a === 0)).toBe(true);
    const rolled = rmf.map((f, i) => rollFrame(f, 0.1 * i));
    twistAngles(rolled, rmf).forEach((a, i) => expect(Math.abs(a - 0.1 * i)).toBeLessThan(1e-14));
  });

  it('of Frenet against the RMF on a helix grows at the torsion τ = c/(r² + c²) per unit s', () => {
    const helix = createHelix(1, 0.5, 2);
    const path = parametrize(helix);
    const steps = 64;
    const frenet = createFrameTrack(path, { method: 'frenet', steps }).frames;
    const rmf = createFrameTrack(path, {
      method: 'rotation-minimizing',
      steps,
      initialNormal: frenet[0]!.normal,
    }).frames;
    const twist = twistAngles(frenet, rmf);
    const tau = 0.5 / 1.25;
    twist.forEach((a, i) => expect(Math.abs(a - tau * frenet[i]!.s)).toBeLessThan(1e-4));
  });

  it('shows the S-curve’s Frenet flip as a step of ≈ π', () => {
    const path = parametrize(sCurve);
    const frenet = createFrameTrack(path, { method: 'frenet', steps: 64 }).frames;
    const rmf = createFrameTrack(path, {
      method: 'rotation-minimizing',
      steps: 64,
      initialNormal: frenet[0]!.normal,
    }).frames;
    const twist = twistAngles(frenet, rmf);
    const step = Math.abs(twist[33]! - twist[31]!);
    expect(Math.abs(step - Math.PI)).toBeLessThan(1e-6);
  });
});
