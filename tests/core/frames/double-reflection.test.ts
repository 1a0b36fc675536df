import { describe, expect, it } from 'vitest';
import { createHelix } from '../../../src/core/curves/helix';
import { createPolyline } from '../../../src/core/curves/polyline';
import { createCatmullRom } from '../../../src/core/curves/catmull-rom';
import {
  doubleReflectionFrames,
  doubleReflectionStep,
} from '../../../src/core/frames/double-reflection';
import { orthonormalityError } from '../../../src/core/frames/frame';
import { samplePath } from '../../../src/core/frames/samples';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';
import { parametrize } from './fixtures';

describe('doubleReflectionFrames', () => {
  it('on a straight line, keeps the first normal exactly (both reflections fix it)', () => {
    const path = parametrize(
      createPolyline([
        [0, 0, 0],
        [3, 0, 0],
      ]),
    );
    const samples = samplePath(path, 50);
    const frames = doubleReflectionFrames(
      samples.map((p) => p.position),
      samples.map((p) => p.tangent),
      [0, 1, 0],
    );
    for (const f of frames) expect(f.normal).toEqual([0, 1, 0]);
  });

  it('on an oblique straight line, keeps the first normal to 1e-15', () => {
    const path = parametrize(
      createPolyline([
        [0, 0, 0],
        [3, -1, 2],
      ]),
    );
    const samples = samplePath(path, 50);
    const frames = doubleReflectionFrames(
      samples.map((p) => p.position),
      samples.map((p) => p.tangent),
    );
    const first = frames[0]!.normal;
    for (const f of frames) expect(maxAbsDifference(f.normal, first)).toBeLessThan(1e-15);
  });

  it('run backwards over the same samples, returns to its start within 1e-12', () => {
    const path = parametrize(
      createCatmullRom([
        [0, 0, 0],
        [1, 2, 1],
        [3, -1, 2],
        [4, 1, -1],
        [6, 0, 0],
      ]),
    );
    const samples = samplePath(path, 500);
    const positions = samples.map((p) => p.position);
    const tangents = samples.map((p) => p.tangent);
    const forward = doubleReflectionFrames(positions, tangents);
    const backward = doubleReflectionFrames(
      [...positions].reverse(),
      [...tangents].reverse(),
      forward[forward.length - 1]!.normal,
    );
    const error = maxAbsDifference(backward[backward.length - 1]!.normal, forward[0]!.normal);
    expect(error).toBeLessThan(1e-12);
  });

  it('after 10⁴ steps along a helix, the frame is orthonormal within 1e-12', () => {
    const path = parametrize(createHelix(1, 0.3, 20));
    const samples = samplePath(path, 10_000);
    const frames = doubleReflectionFrames(
      samples.map((p) => p.position),
      samples.map((p) => p.tangent),
    );
    const worst = Math.max(...frames.map(orthonormalityError));
    expect(worst).toBeLessThan(1e-12);
  });

  it('where two samples coincide, skips the first reflection and still maps onto the new tangent', () => {
    const p: Vec3 = [1, 2, 3];
    const r = doubleReflectionStep(p, [1, 0, 0], [0, 1, 0], p, [0, 1, 0]);
    // The rotation taking x to y in the xy plane takes y to −x.
    expect(maxAbsDifference(r, [-1, 0, 0])).toBeLessThan(1e-15);
  });

  it('refuses position and tangent lists of different lengths', () => {
    expect(() => doubleReflectionFrames([[0, 0, 0]], [])).toThrow(RangeError);
  });
});
