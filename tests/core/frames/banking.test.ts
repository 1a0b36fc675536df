import { describe, expect, it } from 'vitest';
import { createHelix } from '../../../src/core/curves/helix';
import { createBSpline } from '../../../src/core/curves/bspline';
import { createPolyline } from '../../../src/core/curves/polyline';
import { bankAngle, bankedFrameAt, objectSpeed } from '../../../src/core/frames/banking';
import { orthonormalityError } from '../../../src/core/frames/frame';
import { samplePathAt } from '../../../src/core/frames/samples';
import { upVectorFrame } from '../../../src/core/frames/up-vector';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { constantSpeed } from '../../../src/core/speed/constant-speed';
import { dot } from '../../../src/core/vector';
import { parametrize } from './fixtures';

const g = 9.81;

/** A level circle of radius R in the xz plane (y up): the helix about z, turned. */
function levelCircle(radius: number) {
  const helix = createHelix(radius, 0, 1);
  return parametrize({
    ...helix,
    point: (u) => {
      const p = helix.point(u);
      return [p[0], 0, p[1]];
    },
    firstDerivative: (u) => {
      const p = helix.firstDerivative(u);
      return [p[0], 0, p[1]];
    },
    secondDerivative: (u) => {
      const p = helix.secondDerivative(u);
      return [p[0], 0, p[1]];
    },
  });
}

describe('bankAngle', () => {
  it('on a level circle of radius R at speed v, is atan(v²/(gR)) to 1e-12', () => {
    for (const [R, v] of [
      [5, 3],
      [20, 15],
      [1, 0.5],
    ] as const) {
      const path = levelCircle(R);
      for (const s of [0, 0.3 * path.length, 0.8 * path.length]) {
        const banked = bankedFrameAt(path, s, v);
        expect(Math.abs(Math.abs(banked.angle) - Math.atan((v * v) / (g * R)))).toBeLessThan(1e-12);
      }
    }
  });

  it('inward leans the normal towards the centre, outward away from it', () => {
    const path = levelCircle(5);
    const s = 0.25 * path.length;
    const here = samplePathAt(path, s);
    const inward = bankedFrameAt(path, s, 6);
    const outward = bankedFrameAt(path, s, 6, { direction: 'outward' });
    expect(dot(inward.frame.normal, here.curvatureVector)).toBeGreaterThan(0);
    expect(dot(outward.frame.normal, here.curvatureVector)).toBeLessThan(0);
    expect(outward.angle).toBe(-inward.angle);
  });

  it('scales by k and stops at the limit', () => {
    const base = upVectorFrame([1, 0, 0], [0, 1, 0]).frame;
    const k: [number, number, number] = [0, 0, 0.1]; // turning towards +z = the binormal
    expect(bankAngle(k, base, 10, { scale: 0.5 })).toBeCloseTo(
      Math.atan((0.5 * 100 * 0.1) / g),
      15,
    );
    expect(bankAngle(k, base, 100, { limit: 0.3 })).toBe(0.3);
    expect(bankAngle(k, base, 10, { scale: 0 })).toBe(0);
  });

  it('on a straight path, is 0 and the frame is the up-vector frame', () => {
    const path = parametrize(
      createPolyline([
        [0, 0, 0],
        [10, 0, 0],
      ]),
    );
    const banked = bankedFrameAt(path, 3, 20);
    expect(banked.angle).toBe(0);
    expect(banked.frame.normal).toEqual([0, 1, 0]);
  });

  it('with a look-ahead, banks before the turn begins (straight start, then a level bend)', () => {
    const path = parametrize(
      createBSpline(
        [
          [0, 0, 0],
          [1, 0, 0],
          [2, 0, 0],
          [3, 0, 0],
          [4, 0, 1],
        ],
        4,
        { clamped: true },
      ),
    );
    const plain = bankedFrameAt(path, 0.1, 6);
    const ahead = bankedFrameAt(path, 0.1, 6, { lookAhead: 0.8 * path.length });
    const there = bankedFrameAt(path, 0.1 + 0.8 * path.length, 6);
    expect(plain.angle).toBe(0);
    expect(Math.abs(ahead.angle)).toBeGreaterThan(0.05);
    expect(Math.abs(ahead.angle - there.angle)).toBeLessThan(1e-12);
    expect(orthonormalityError(ahead.frame)).toBeLessThan(1e-15);
  });

  it('refuses NaN speed and a non-positive gravity', () => {
    const base = upVectorFrame([1, 0, 0], [0, 1, 0]).frame;
    expect(() => bankAngle([0, 0, 1], base, Number.NaN)).toThrow(RangeError);
    expect(() => bankAngle([0, 0, 1], base, 1, { gravity: 0 })).toThrow(RangeError);
  });
});

describe('objectSpeed', () => {
  it('is v(t)·L/T: constant speed on 30 units over 6 s is 5 units/s', () => {
    expect(objectSpeed(constantSpeed, 0.4, 30, 6)).toBeCloseTo(5, 14);
  });

  it('an ease changes the bank: the sine ease peaks at π/2 · L/T mid-way and is 0 at the start', () => {
    expect(objectSpeed(easeSine, 0.5, 30, 6)).toBeCloseTo((Math.PI / 2) * 5, 14);
    expect(objectSpeed(easeSine, 0, 30, 6)).toBe(0);
  });
});
