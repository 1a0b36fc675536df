import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PerspectiveCamera, Vector3 } from 'three';
import { createHelix } from '../../../src/core/curves/helix';
import { createPolyline } from '../../../src/core/curves/polyline';
import { createArcLengthParametrization } from '../../../src/core/arc-length/parametrization';
import { cameraFrame, cameraOrientation, upReference } from '../../../src/core/camera/camera-frame';
import { cameraOnPath } from '../../../src/core/camera/camera-on-path';
import { cross, dot, maxAbsDifference, type Vec3 } from '../../../src/core/vector';

const coordinate = fc.double({ min: -10, max: 10, noNaN: true });
const point = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;

const orthonormal = (f: { view: Vec3; up: Vec3; right: Vec3 }): number =>
  Math.max(
    Math.abs(dot(f.view, f.view) - 1),
    Math.abs(dot(f.up, f.up) - 1),
    Math.abs(dot(f.right, f.right) - 1),
    Math.abs(dot(f.view, f.up)),
    Math.abs(dot(f.view, f.right)),
    Math.abs(dot(f.up, f.right)),
  );

describe('cameraFrame', () => {
  it('follows the lecture: w = COI − POS, u = w × y, v = u × w (normalized)', () => {
    const { frame, status } = cameraFrame([1, 2, 3], [4, 0, -1]);
    expect(status).toBe('ok');
    const w: Vec3 = [3, -2, -4];
    const u = cross(w, [0, 1, 0]);
    const v = cross(u, w);
    expect(dot(frame.view, w) / Math.hypot(...w)).toBeCloseTo(1, 15);
    expect(dot(frame.right, u) / Math.hypot(...u)).toBeCloseTo(1, 15);
    expect(dot(frame.up, v) / Math.hypot(...v)).toBeCloseTo(1, 15);
  });

  it('agrees with three.js Camera.lookAt (same up) to 1e-12 on random positions', () => {
    fc.assert(
      fc.property(point, point, (position, target) => {
        const { frame, status } = cameraFrame(position, target);
        fc.pre(status === 'ok');
        const camera = new PerspectiveCamera();
        camera.position.set(...position);
        camera.lookAt(new Vector3(...target));
        const q = cameraOrientation(frame);
        const t = camera.quaternion;
        const sign = Math.sign(q[0] * t.w + q[1] * t.x + q[2] * t.y + q[3] * t.z) || 1;
        return (
          Math.max(
            Math.abs(q[0] - sign * t.w),
            Math.abs(q[1] - sign * t.x),
            Math.abs(q[2] - sign * t.y),
            Math.abs(q[3] - sign * t.z),
          ) < 1e-12
        );
      }),
    );
  });

  it('a tilt of 90° (right-handed about the view) turns the up onto the old right', () => {
    const plain = cameraFrame([0, 0, 0], [0, 0, -5]).frame;
    const tilted = cameraFrame([0, 0, 0], [0, 0, -5], { tilt: Math.PI / 2 }).frame;
    expect(maxAbsDifference(plain.up, [0, 1, 0])).toBe(0);
    // About w = −z, a positive turn takes y to +x and x to −y.
    expect(maxAbsDifference(tilted.up, [1, 0, 0])).toBeLessThan(1e-16);
    expect(maxAbsDifference(tilted.right, [0, -1, 0])).toBeLessThan(1e-16);
  });

  it('looking straight down (view ∥ up) keeps the previous roll and says so', () => {
    const previous = cameraFrame([0, 5, 0], [0, 0, -1]).frame;
    const { frame, status } = cameraFrame([0, 5, 0], [0, 0, 0], { previous });
    expect(status).toBe('view-parallel-to-up');
    expect(maxAbsDifference(frame.view, [0, -1, 0])).toBe(0);
    // The previous up made perpendicular to the new view: the roll carries on.
    expect(dot(frame.up, previous.up)).toBeGreaterThan(0);
    expect(orthonormal(frame)).toBeLessThan(1e-15);
  });

  it('with the COI at the camera, keeps the previous view (or −z), never NaN', () => {
    const previous = cameraFrame([0, 0, 0], [1, 0, 0]).frame;
    const kept = cameraFrame([2, 2, 2], [2, 2, 2], { previous });
    expect(kept.status).toBe('center-of-interest-at-camera');
    expect(kept.frame.view).toEqual(previous.view);
    const fresh = cameraFrame([2, 2, 2], [2, 2, 2]);
    expect(fresh.frame.view).toEqual([0, 0, -1]);
    expect(orthonormal(fresh.frame)).toBeLessThan(1e-15);
  });

  it('is orthonormal (1e-14) and finite for random positions, COIs and up vectors, degenerate ones included (property)', () => {
    const maybeSame = fc.oneof(point, fc.constant<Vec3>([0, 0, 0]));
    fc.assert(
      fc.property(maybeSame, maybeSame, maybeSame, (position, coi, up) => {
        const { frame } = cameraFrame(position, coi, { up });
        return orthonormal(frame) < 1e-14;
      }),
    );
  });
});

describe('up modes and cameraOnPath', () => {
  it('an up path gives the direction U(s′) − P(s) at the same fraction of its length', () => {
    const up = createArcLengthParametrization(
      createPolyline([
        [0, 10, 0],
        [10, 10, 0],
      ]),
    );
    expect(upReference({ kind: 'path', path: up }, [5, 0, 0], 0.5)).toEqual([0, 10, 0]);
  });

  it('a camera on a zero-length path with a point-ahead COI reports zero-length-path, no NaN', () => {
    const path = createArcLengthParametrization(
      createPolyline([
        [1, 1, 1],
        [1, 1, 1],
      ]),
    );
    const result = cameraOnPath({
      path,
      s: 0,
      time: 0,
      seconds: 0,
      centerOfInterest: { kind: 'ahead', lookAhead: 1 },
    });
    expect(result.status).toBe('zero-length-path');
    expect(orthonormal(result.frame)).toBeLessThan(1e-15);
  });

  it('a camera circling an arena looks at its centre: the view is the inward radius', () => {
    const path = createArcLengthParametrization(createHelix(10, 0, 1));
    const result = cameraOnPath({
      path,
      s: 7,
      time: 0,
      seconds: 0,
      centerOfInterest: { kind: 'fixed', point: [0, 0, 0] },
      up: { kind: 'vector', up: [0, 0, 1] },
    });
    const p = result.frame.position;
    expect(maxAbsDifference(result.frame.view, [-p[0] / 10, -p[1] / 10, 0])).toBeLessThan(1e-12);
    expect(maxAbsDifference(result.frame.up, [0, 0, 1])).toBeLessThan(1e-15);
  });
});

describe('public boundary', () => {
  it('refuses NaN in the position, the COI, the up vector and the tilt', () => {
    expect(() => cameraFrame([Number.NaN, 0, 0], [1, 0, 0])).toThrow(RangeError);
    expect(() => cameraFrame([0, 0, 0], [1, Number.POSITIVE_INFINITY, 0])).toThrow(RangeError);
    expect(() => cameraFrame([0, 0, 0], [1, 0, 0], { up: [0, Number.NaN, 0] })).toThrow(RangeError);
    expect(() => cameraFrame([0, 0, 0], [1, 0, 0], { tilt: Number.NaN })).toThrow(RangeError);
  });
});
