import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createPresetSurface,
  framesAlongPath,
  pathCurve,
  surfaceFrame,
  surfaceNormal,
  surfacePaths,
  TWO_HILLS,
} from '../../../src/core/surface';
import { cross, dot, length, type Vec3 } from '../../../src/core/vector';

const terrain = createPresetSurface({
  preset: 'terrain',
  amplitude: 0.7,
  frequencyX: 1.2,
  frequencyZ: 0.9,
});

describe('surfaceFrame', () => {
  it('is right-handed and orthonormal with up = the surface normal', () => {
    const coordinate = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(
      fc.property(
        coordinate,
        coordinate,
        fc.tuple(coordinate, coordinate, coordinate),
        (x, z, d) => {
          const frame = surfaceFrame(terrain, x, z, d as Vec3);
          expect(frame.up).toEqual(surfaceNormal(terrain, x, z));
          for (const v of [frame.forward, frame.up, frame.side])
            expect(length(v)).toBeCloseTo(1, 12);
          expect(Math.abs(dot(frame.forward, frame.up))).toBeLessThan(1e-12);
          const handed = cross(frame.forward, frame.up);
          // forward × up = −side for side = up × forward.
          handed.forEach((v, i) => expect(v).toBeCloseTo(-frame.side[i]!, 12));
        },
      ),
      { numRuns: 100 },
    );
  });

  it('the normal of y = f(x, z) is (−f_x, 1, −f_z)/√(1 + f_x² + f_z²): on the plane y = x it is (−1, 1, 0)/√2', () => {
    const saddleFree = createPresetSurface({ preset: 'paraboloid', curvature: 0.5 });
    // f = ½(x² + z²): at (1, 0) the gradient is (1, 0).
    const n = surfaceNormal(saddleFree, 1, 0);
    expect(n).toEqual([
      expect.closeTo(-Math.SQRT1_2, 15),
      expect.closeTo(Math.SQRT1_2, 15),
      expect.closeTo(0, 15),
    ]);
  });

  it('falls back to the x direction when the travel direction is the normal', () => {
    const frame = surfaceFrame(terrain, 0.3, 0.2, surfaceNormal(terrain, 0.3, 0.2));
    expect(frame.fallback).toBe(true);
    expect(Math.abs(dot(frame.forward, frame.up))).toBeLessThan(1e-12);
  });

  it('refuses NaN', () => {
    expect(() => surfaceFrame(terrain, Number.NaN, 0, [1, 0, 0])).toThrow(RangeError);
  });
});

describe('surfacePaths', () => {
  it('gives the three paths between two hills, each from A to B, with frames riding on the surface', () => {
    const hills = createPresetSurface(TWO_HILLS);
    const a = [-2, 1.5] as const;
    const b = [2, -1.5] as const;
    const paths = surfacePaths(hills, a, b, { grid: 48 });
    if (!paths.planeCut.ok || !paths.geodesic.ok) throw new Error('failed');
    expect(paths.valley.stop).toBe('reached-target');
    expect(paths.greedy.stop).toBe('reached-target');
    // The geodesic is the shortest of the smooth paths (to its 1 % discretization error).
    expect(paths.geodesic.length).toBeLessThan(1.01 * paths.planeCut.length);
    expect(paths.geodesic.length).toBeLessThan(1.01 * paths.valley.length);
    const frames = framesAlongPath(hills, paths.valley.points);
    frames.forEach((f, i) => {
      expect(f.up).toEqual(
        surfaceNormal(hills, paths.valley.points[i]![0], paths.valley.points[i]![2]),
      );
    });
    const curve = pathCurve(paths.geodesic.points);
    expect(curve.point(0)).toEqual(paths.geodesic.points[0]);
    expect(curve.point(1)).toEqual(paths.geodesic.points[paths.geodesic.points.length - 1]);
  });
});
