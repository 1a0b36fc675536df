import { describe, expect, it } from 'vitest';
import { orthonormalityError, rollFrame } from '../../../src/core/frames/frame';
import { tiltFrames } from '../../../src/core/frames/tilt';
import { upVectorFrame, upVectorFrames } from '../../../src/core/frames/up-vector';
import { arcLength, parameter } from '../../../src/core/units';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';

describe('upVectorFrame', () => {
  it('for a level tangent and world up, the normal is up and the binormal T × up', () => {
    const { frame, status } = upVectorFrame([1, 0, 0], [0, 1, 0]);
    expect(status).toBe('ok');
    expect(frame.normal).toEqual([0, 1, 0]);
    expect(frame.binormal).toEqual([0, 0, 1]);
  });

  it('for a climbing tangent, the normal is up made perpendicular (1e-15)', () => {
    const t: Vec3 = [Math.SQRT1_2, Math.SQRT1_2, 0];
    const { frame } = upVectorFrame(t, [0, 2, 0]);
    expect(maxAbsDifference(frame.normal, [-Math.SQRT1_2, Math.SQRT1_2, 0])).toBeLessThan(1e-15);
  });

  it('where the tangent runs along up, keeps the previous roll and says so', () => {
    const previous = upVectorFrame([Math.SQRT1_2, Math.SQRT1_2, 0], [0, 1, 0]).frame;
    const { frame, status } = upVectorFrame([0, 1, 0], [0, 1, 0], previous);
    expect(status).toBe('tangent-parallel-to-up');
    expect(maxAbsDifference(frame.normal, [-1, 0, 0])).toBeLessThan(1e-15);
    expect(orthonormalityError(frame)).toBeLessThan(1e-15);
  });

  it('with a zero up vector and no previous frame, still gives an orthonormal frame', () => {
    const { frame, status } = upVectorFrame([0, 0, 1], [0, 0, 0]);
    expect(status).toBe('tangent-parallel-to-up');
    expect(orthonormalityError(frame)).toBeLessThan(1e-15);
  });

  it('along a vertical climb, every frame falls back on its predecessor', () => {
    const frames = upVectorFrames(
      [
        [1, 0, 0],
        [0, 1, 0],
        [0, 1, 0],
      ],
      [0, 1, 0],
    );
    expect(frames.map((f) => f.status)).toEqual([
      'ok',
      'tangent-parallel-to-up',
      'tangent-parallel-to-up',
    ]);
    expect(maxAbsDifference(frames[2]!.frame.normal, frames[1]!.frame.normal)).toBe(0);
  });
});

describe('tilt', () => {
  const base = {
    ...upVectorFrame([1, 0, 0], [0, 1, 0]).frame,
    s: arcLength(0),
    u: parameter(0),
    position: [0, 0, 0] as Vec3,
  };

  it('a constant tilt of 90° turns the up onto the binormal', () => {
    const [tilted] = tiltFrames([base], Math.PI / 2);
    expect(maxAbsDifference(tilted!.normal, [0, 0, 1])).toBeLessThan(1e-16);
    expect(maxAbsDifference(tilted!.binormal, [0, -1, 0])).toBeLessThan(1e-16);
  });

  it('a keyed tilt is applied per sample and equals rollFrame', () => {
    const frames = [base, { ...base, s: arcLength(2) }];
    const tilted = tiltFrames(frames, (f) => 0.1 * f.s);
    expect(tilted[0]).toBe(frames[0]);
    expect(maxAbsDifference(tilted[1]!.normal, rollFrame(base, 0.2).normal)).toBe(0);
  });

  it('refuses a NaN tilt', () => {
    expect(() => tiltFrames([base], Number.NaN)).toThrow(RangeError);
  });
});
