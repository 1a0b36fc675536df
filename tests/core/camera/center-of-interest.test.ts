import { describe, expect, it } from 'vitest';
import { createArcLengthParametrization } from '../../../src/core/arc-length/parametrization';
import { createHelix } from '../../../src/core/curves/helix';
import { createPolyline } from '../../../src/core/curves/polyline';
import {
  barycenterAhead,
  centerOfInterest,
  easedStops,
  pointAhead,
} from '../../../src/core/camera/center-of-interest';
import { constantSpeed } from '../../../src/core/speed/constant-speed';
import { distance, maxAbsDifference } from '../../../src/core/vector';

const line = createArcLengthParametrization(
  createPolyline([
    [0, 0, 0],
    [10, 0, 0],
  ]),
);
const circle = createArcLengthParametrization(createHelix(1, 0, 1));

describe('center of interest', () => {
  it('ahead on the own path: P(s + δs), clamped at the end of an open path', () => {
    expect(maxAbsDifference(pointAhead(line, 2, 3), [5, 0, 0])).toBeLessThan(1e-12);
    expect(maxAbsDifference(pointAhead(line, 9, 3), [10, 0, 0])).toBeLessThan(1e-12);
  });

  it('barycenter of K points ahead on a line: the point (K + 1)/2·spacing ahead', () => {
    expect(maxAbsDifference(barycenterAhead(line, 1, 0.5, 4), [1 + 1.25, 0, 0])).toBeLessThan(
      1e-12,
    );
  });

  it('barycenter on a circle lies inside it: the average of points on the arc', () => {
    const c = barycenterAhead(circle, 0, 0.5, 4, true);
    expect(Math.hypot(c[0], c[1])).toBeLessThan(1);
    expect(() => barycenterAhead(circle, 0, 0.5, 0)).toThrow(RangeError);
  });

  it('an object: its position at the context’s seconds', () => {
    const coi = centerOfInterest(
      { kind: 'object', position: (t) => [t, 2 * t, 0] },
      { path: line, s: 0, time: 0, seconds: 1.5 },
    );
    expect(coi.point).toEqual([1.5, 3, 0]);
  });

  it('a COI path with its own distance–time function: C(s(t)·L_C)', () => {
    const coiPath = createArcLengthParametrization(
      createPolyline([
        [0, 5, 0],
        [4, 5, 0],
      ]),
    );
    const coi = centerOfInterest(
      { kind: 'path', path: coiPath, distanceTime: constantSpeed },
      { path: line, s: 0, time: 0.25, seconds: 0 },
    );
    expect(maxAbsDifference(coi.point, [1, 5, 0])).toBeLessThan(1e-12);
  });
});

describe('easedStops', () => {
  const stops = easedStops([
    { time: 0, point: [0, 0, 0] },
    { time: 0.4, point: [4, 0, 0] },
    { time: 1, point: [4, 3, 0] },
  ]);
  const at = (t: number) =>
    centerOfInterest(
      { kind: 'path', path: stops.path, distanceTime: stops.distanceTime },
      { path: line, s: 0, time: t, seconds: 0 },
    ).point;

  it('rests exactly at each stop at its time', () => {
    expect(distance(at(0), [0, 0, 0])).toBeLessThan(1e-12);
    expect(distance(at(0.4), [4, 0, 0])).toBeLessThan(1e-12);
    expect(distance(at(1), [4, 3, 0])).toBeLessThan(1e-12);
  });

  it('starts and stops each move at rest (speed 0 at the stops) and is halfway at mid-time', () => {
    for (const t of [0, 0.4, 1])
      expect(Math.abs(stops.distanceTime.velocity(t))).toBeLessThan(1e-15);
    expect(distance(at(0.2), [2, 0, 0])).toBeLessThan(1e-11);
  });
});
