/** Curves and measures shared by the frame tests. */
import { createArcLengthParametrization } from '../../../src/core/arc-length/parametrization';
import type { Curve } from '../../../src/core/curves/curve';
import { createBSpline } from '../../../src/core/curves/bspline';
import { createCubicBezier } from '../../../src/core/curves/bezier';
import type { Frame } from '../../../src/core/frames/frame';
import { cross, dot, length, type Vec3 } from '../../../src/core/vector';

/** Angle between two vectors by atan2 (accurate at 0 and π). */
export const angleBetweenVectors = (a: Vec3, b: Vec3): number =>
  Math.atan2(length(cross(a, b)), dot(a, b));

/** Angle of the rotation from one frame to another (same tangents assumed: the normals' angle). */
export const normalAngle = (a: Frame, b: Frame): number => angleBetweenVectors(a.normal, b.normal);

/**
 * Two semicircles of radius 1 in the xy plane joined at (2, 0, 0) with a common tangent (0, −1, 0):
 * centred at (1, 0, 0) for u ∈ [0, ½] and at (3, 0, 0) for u ∈ [½, 1]. G¹, the curvature vector
 * switches from (−1, 0, 0) to (1, 0, 0) at the joint: the lecture's circle into circle.
 */
export const twoCircles: Curve = {
  kind: 'two semicircles',
  breakpoints: [0, 0.5, 1],
  point(u) {
    if (u < 0.5) {
      const t = 2 * Math.PI * u;
      return [1 - Math.cos(t), Math.sin(t), 0];
    }
    const f = 2 * Math.PI * (u - 0.5);
    return [3 - Math.cos(f), -Math.sin(f), 0];
  },
  firstDerivative(u) {
    const w = 2 * Math.PI;
    if (u < 0.5) {
      const t = w * u;
      return [w * Math.sin(t), w * Math.cos(t), 0];
    }
    const f = w * (u - 0.5);
    return [w * Math.sin(f), -w * Math.cos(f), 0];
  },
  secondDerivative(u) {
    const w2 = 4 * Math.PI * Math.PI;
    if (u < 0.5) {
      const t = 2 * Math.PI * u;
      return [w2 * Math.cos(t), -w2 * Math.sin(t), 0];
    }
    const f = 2 * Math.PI * (u - 0.5);
    return [w2 * Math.cos(f), w2 * Math.sin(f), 0];
  },
};

/** A planar S (inflection at u = ½, where the Frenet normal flips). */
export const sCurve = createCubicBezier([0, 0, 0], [1, 1, 0], [2, -1, 0], [3, 0, 0]);

/**
 * A uniform cubic B-spline whose second span has four collinear control points on the x axis:
 * straight from x = 1 to x = 2 (P″ ∥ P′ there), bending up (+y) before and towards +z after, so
 * the Frenet frames at the two ends of the straight run differ by a twist of about 90°.
 */
export const straightRun = createBSpline(
  [
    [-1, 1, 0],
    [0, 0, 0],
    [1, 0, 0],
    [2, 0, 0],
    [3, 0, 0],
    [4, 0, 1],
  ],
  4,
);

export const parametrize = (curve: Curve) => createArcLengthParametrization(curve);
