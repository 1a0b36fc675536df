// The build's in-line P′ and P″ must be the curves' own derivatives (the same polynomials).
import { describe, expect, it } from 'vitest';
import { hodographOf } from '../../../../src/core/arc-length/parametrization/hodograph';
import { createBezier, createCubicBezier } from '../../../../src/core/curves/bezier';
import { createCatmullRom } from '../../../../src/core/curves/catmull-rom';
import type { Curve } from '../../../../src/core/curves/curve';
import { createHelix } from '../../../../src/core/curves/helix';
import type { Parameter } from '../../../../src/core/units';
import type { Vec3 } from '../../../../src/core/vector';
import { CUSP_POINTS, SHARP_TURN_POINTS } from '../fixtures';

const u = (x: number) => x as Parameter;
const norm = (v: Vec3) => Math.hypot(v[0], v[1], v[2]);
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** Speed, P′ · P″ and |P″| of the hodograph against the curve's own at u (inside a piece). */
function expectSameDerivatives(curve: Curve, scale: number) {
  const hodograph = hodographOf(curve);
  expect(hodograph).not.toBeNull();
  for (let k = 0; k <= 64; k++) {
    const x = (k + 0.31) / 65.31;
    const d1 = curve.firstDerivative(u(x));
    const d2 = curve.secondDerivative(u(x));
    const node = hodograph!.node(x, false);
    expect(Math.abs(hodograph!.speed(x) - norm(d1))).toBeLessThanOrEqual(1e-14 * scale);
    expect(Math.abs(node.speed - norm(d1))).toBeLessThanOrEqual(1e-14 * scale);
    expect(Math.abs(node.rate - dot(d1, d2))).toBeLessThanOrEqual(1e-13 * scale * scale);
    expect(Math.abs(node.bend - norm(d2))).toBeLessThanOrEqual(1e-13 * scale);
  }
}

describe('hodographOf', () => {
  it('gives a cubic, quadratic and linear Bézier’s own P′ and P″', () => {
    expectSameDerivatives(createCubicBezier(...CUSP_POINTS), 10);
    expectSameDerivatives(
      createBezier([
        [0, 0, 0],
        [1, 2, 0.5],
        [3, 0, 0],
      ]),
      10,
    );
    expectSameDerivatives(
      createBezier([
        [0, 0, 0],
        [1, 2, 0.5],
      ]),
      10,
    );
  });

  it('gives a Catmull-Rom spline’s own P′ and P″ on every segment', () => {
    const curve = createCatmullRom(SHARP_TURN_POINTS, { parametrization: 'centripetal' });
    expectSameDerivatives(curve, 100);
  });

  it('takes a breakpoint node from the left on request (the segment that ends there)', () => {
    const curve = createCatmullRom(SHARP_TURN_POINTS, { parametrization: 'centripetal' });
    const hodograph = hodographOf(curve)!;
    const breakpoint = curve.breakpoints[4]!;
    // The left limits by a point just inside the left segment (error O(δ)); the curve at the
    // breakpoint itself answers for the right segment, and the two differ (three.js-style
    // centripetal Catmull-Rom is only G¹ in u: the speed jumps at a knot).
    const delta = 1e-9;
    const left = curve.firstDerivative(u(breakpoint - delta));
    const leftSecond = curve.secondDerivative(u(breakpoint - delta));
    const right = curve.firstDerivative(u(breakpoint));
    const fromLeft = hodograph.node(breakpoint, true);
    const fromRight = hodograph.node(breakpoint, false);
    expect(Math.abs(fromLeft.speed - norm(left))).toBeLessThan(1e-6 * norm(left));
    expect(Math.abs(fromLeft.bend - norm(leftSecond))).toBeLessThan(1e-6 * norm(leftSecond));
    expect(Math.abs(fromRight.speed - norm(right))).toBeLessThan(1e-13 * norm(right));
    expect(Math.abs(fromLeft.speed - fromRight.speed)).toBeGreaterThan(1e-4 * norm(right));
  });

  it('is null for a curve it does not know (the build then calls the curve)', () => {
    expect(hodographOf(createHelix(2, 0.4, 1.25))).toBeNull();
  });
});
