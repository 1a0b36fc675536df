// Where a click lands: the pointer ray meets the work plane, and handles are picked in screen space.
import { describe, expect, it } from 'vitest';
import { PerspectiveCamera, Vector2, Vector3 } from 'three';
import {
  cameraFacingPlane,
  nearestPointOnScreen,
  pointerOnPlane,
  workPlaneThrough,
} from '../../../../src/scene/curves/work-plane';

function camera(position: [number, number, number], target: [number, number, number] = [0, 0, 0]) {
  const c = new PerspectiveCamera(45, 1.5, 0.01, 100);
  c.position.set(...position);
  c.lookAt(new Vector3(...target));
  c.updateMatrixWorld();
  return c;
}

describe('work plane', () => {
  it('puts a click at the centre of the view on the point the camera looks at (XZ plane)', () => {
    const c = camera([3, 5, 4], [1, 0, -2]);
    const hit = pointerOnPlane(c, new Vector2(0, 0), workPlaneThrough('xz', null))!;
    expect(hit[0]).toBeCloseTo(1, 9);
    expect(hit[1]).toBeCloseTo(0, 9);
    expect(hit[2]).toBeCloseTo(-2, 9);
  });

  it('offsets the plane to pass through the selected point', () => {
    const c = camera([0, 0, 10]);
    const plane = workPlaneThrough('xy', [0, 0, 2]);
    const hit = pointerOnPlane(c, new Vector2(0.3, -0.2), plane)!;
    expect(hit[2]).toBeCloseTo(2, 9);
    expect(plane.distanceToPoint(new Vector3(5, -3, 2))).toBeCloseTo(0, 12);
    expect(workPlaneThrough('yz', [4, 1, 1]).distanceToPoint(new Vector3(4, 9, -9))).toBeCloseTo(
      0,
      12,
    );
  });

  it('puts a point exactly on an axis-aligned plane, with no round-off in its normal coordinate', () => {
    const c = camera([3.1, 5.3, 4.7], [1, 0, -2]);
    for (const [orientation, through, axis] of [
      ['xz', null, 1],
      ['xy', [0.3, 0.7, 1.9], 2],
      ['yz', [-2.2, 0, 0], 0],
    ] as const) {
      for (const ndc of [
        new Vector2(0.31, -0.17),
        new Vector2(-0.6, 0.4),
        new Vector2(0.05, 0.9),
      ]) {
        const hit = pointerOnPlane(c, ndc, workPlaneThrough(orientation, through));
        if (hit === null) continue;
        expect(hit[axis]).toBe(through === null ? 0 : through[axis]);
      }
    }
  });

  it('returns null for a ray parallel to the plane or meeting it behind the camera', () => {
    const edgeOn = camera([0, 0, 10]);
    expect(pointerOnPlane(edgeOn, new Vector2(0, 0), workPlaneThrough('xz', null))).toBeNull();
    const above = camera([0, 5, 0.001], [0, 10, 0]);
    expect(pointerOnPlane(above, new Vector2(0, 0), workPlaneThrough('xz', null))).toBeNull();
  });

  it('makes a camera-facing plane through the point', () => {
    const c = camera([0, 0, 10]);
    const plane = cameraFacingPlane(c, [1, 2, 3]);
    expect(plane.normal.z).toBeCloseTo(-1, 9);
    expect(plane.distanceToPoint(new Vector3(1, 2, 3))).toBeCloseTo(0, 12);
  });

  it('picks the handle nearest the pointer within the radius, or none', () => {
    const c = camera([0, 0, 10]);
    const points: [number, number, number][] = [
      [0, 0, 0],
      [1, 0, 0],
      [-1, 1, 0],
    ];
    const size = { width: 600, height: 400 };
    const at = (p: [number, number, number]) => {
      const v = new Vector3(...p).project(c);
      return new Vector2(v.x, v.y);
    };
    expect(nearestPointOnScreen(points, c, at([1, 0, 0]), size, 10)).toBe(1);
    const near = at([-1, 1, 0]).add(new Vector2(6 / 300, 0)); // 6 px to the right
    expect(nearestPointOnScreen(points, c, near, size, 10)).toBe(2);
    expect(nearestPointOnScreen(points, c, near, size, 5)).toBeNull();
    // A point behind the camera is never picked.
    expect(nearestPointOnScreen([[0, 0, 20]], c, new Vector2(0, 0), size, 50)).toBeNull();
  });
});
