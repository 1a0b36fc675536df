import { describe, expect, it } from 'vitest';
import { CatmullRomCurve3, Curve as ThreeCurve, Vector3 } from 'three';
import { createCatmullRom } from '../../../src/core/curves/catmull-rom';
import { createHelix } from '../../../src/core/curves/helix';
import { perpendicularNormal } from '../../../src/core/frames/frame';
import { rotationMethodFrames } from '../../../src/core/frames/rotation-method';
import { samplePath } from '../../../src/core/frames/samples';
import { maxAbsDifference, type Vec3 } from '../../../src/core/vector';
import { parametrize } from './fixtures';

/** A three.js curve whose `getTangentAt(i/n)` returns the given tangents: the same input to both. */
class GivenTangents extends ThreeCurve<Vector3> {
  constructor(private readonly tangents: readonly Vec3[]) {
    super();
  }
  override getPoint(_t: number, target = new Vector3()): Vector3 {
    return target.set(0, 0, 0);
  }
  override getTangentAt(u: number, target = new Vector3()): Vector3 {
    const t = this.tangents[Math.round(u * (this.tangents.length - 1))]!;
    return target.set(t[0], t[1], t[2]);
  }
}

const toVec3 = (v: Vector3): Vec3 => [v.x, v.y, v.z];

function compareWithThree(tangents: readonly Vec3[]): number {
  const ours = rotationMethodFrames(tangents);
  const three = new GivenTangents(tangents).computeFrenetFrames(tangents.length - 1, false);
  let worst = 0;
  ours.forEach((f, i) => {
    worst = Math.max(worst, maxAbsDifference(f.normal, toVec3(three.normals[i]!)));
    worst = Math.max(worst, maxAbsDifference(f.binormal, toVec3(three.binormals[i]!)));
  });
  return worst;
}

describe('rotationMethodFrames', () => {
  it('given the exact tangents of a Catmull-Rom curve, equals three.js computeFrenetFrames to 1e-9', () => {
    const path = parametrize(
      createCatmullRom([
        [0, 0, 0],
        [1, 2, 1],
        [3, -1, 2],
        [4, 1, -1],
        [6, 0, 0],
      ]),
    );
    const tangents = samplePath(path, 400).map((p) => p.tangent);
    expect(compareWithThree(tangents)).toBeLessThan(1e-9);
  });

  it('given a helix’s tangents at 1,000 steps, equals three.js to 1e-9', () => {
    const tangents = samplePath(parametrize(createHelix(1, 0.4, 3)), 1000).map((p) => p.tangent);
    expect(compareWithThree(tangents)).toBeLessThan(1e-9);
  });

  it('given three.js’s own tangents of a CatmullRomCurve3, equals its frames to 1e-9', () => {
    const curve = new CatmullRomCurve3(
      [new Vector3(0, 0, 0), new Vector3(1, 1, 0), new Vector3(2, 0, 1), new Vector3(3, 1, 1)],
      false,
      'centripetal',
    );
    const n = 200;
    const tangents = Array.from({ length: n + 1 }, (_, i) => toVec3(curve.getTangentAt(i / n)));
    const three = curve.computeFrenetFrames(n, false);
    const ours = rotationMethodFrames(tangents);
    ours.forEach((f, i) => {
      expect(maxAbsDifference(f.normal, toVec3(three.normals[i]!))).toBeLessThan(1e-9);
    });
  });

  it('starts from three.js’s first normal: the axis of the smallest tangent component made perpendicular', () => {
    expect(perpendicularNormal([1, 0, 0])).toEqual([-0, -0, -1].map((x) => x + 0));
    const t: Vec3 = [0.6, 0.8, 0];
    const n = perpendicularNormal(t);
    expect(Math.abs(n[0] * t[0] + n[1] * t[1] + n[2] * t[2])).toBeLessThan(1e-16);
  });

  it('where consecutive tangents are opposite (a cusp), keeps the normal across the new tangent', () => {
    const frames = rotationMethodFrames(
      [
        [1, 0, 0],
        [-1, 0, 0],
      ],
      [0, 1, 0],
    );
    expect(frames[1]!.normal).toEqual([0, 1, 0]);
  });
});
