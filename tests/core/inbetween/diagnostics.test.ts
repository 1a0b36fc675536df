import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createReevesNetwork,
  interpolateResampled,
  pointMotion,
  resamplePair,
  selfIntersections,
  type Point2,
} from '../../../src/core/inbetween';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { closedPolyline, distance2, polygon, star } from './helpers';

describe('selfIntersections', () => {
  it('finds the crossing of a bow tie at its centre', () => {
    const bowTie: Point2[] = [
      [0, 0],
      [2, 2],
      [2, 0],
      [0, 2],
    ];
    const found = selfIntersections(bowTie, true);
    expect(found.length).toBe(1);
    expect(found[0]!.first).toBe(0);
    expect(found[0]!.second).toBe(2);
    expect(distance2(found[0]!.point, [1, 1])).toBeLessThan(1e-15);
    expect(found[0]!.firstFraction).toBeCloseTo(0.5, 15);
  });

  it('finds none on a convex polygon or a star (simple closed shapes)', () => {
    expect(selfIntersections(polygon(50), true)).toEqual([]);
    expect(selfIntersections(star(6), true)).toEqual([]);
  });

  it('reports a collinear overlap of a shape that folds back on itself (zero area)', () => {
    const folded: Point2[] = [
      [0, 0],
      [2, 0],
      [3, 0],
      [1, 0],
    ];
    const found = selfIntersections(folded, false);
    expect(found.length).toBe(1);
    expect(found[0]!.point[1]).toBe(0);
    expect(found[0]!.point[0]).toBeGreaterThanOrEqual(1);
    expect(found[0]!.point[0]).toBeLessThanOrEqual(2);
  });

  it('ignores repeated points and shapes of fewer than four points', () => {
    expect(
      selfIntersections(
        [
          [0, 0],
          [0, 0],
          [1, 0],
        ],
        false,
      ),
    ).toEqual([]);
    expect(selfIntersections([[0, 0]], true)).toEqual([]);
  });

  it('flags the inbetween of a square into its own mirror image when the winding is forced wrong', () => {
    const a = closedPolyline([
      [0, 0],
      [2, 0],
      [2, 1],
      [0, 1],
    ]);
    const b = closedPolyline([
      [0, 0],
      [0, 1],
      [2, 1],
      [2, 0],
    ]);
    const wrong = resamplePair(a, b, { count: 16, alignment: { offset: 0, reversed: false } });
    if (!wrong.ok) throw new Error(wrong.message);
    const mid = interpolateResampled(wrong, 0.5).shape.points;
    expect(selfIntersections(mid, true).length).toBeGreaterThan(0);
    const right = resamplePair(a, b, { count: 16 });
    if (!right.ok) throw new Error(right.message);
    expect(selfIntersections(interpolateResampled(right, 0.5).shape.points, true)).toEqual([]);
  });

  it('never gives NaN on random point lists', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: -3, max: 3 }), fc.integer({ min: -3, max: 3 })), {
          maxLength: 14,
        }),
        fc.boolean(),
        (points, closed) => {
          for (const hit of selfIntersections(points, closed)) {
            expect(Number.isFinite(hit.point[0]) && Number.isFinite(hit.point[1])).toBe(true);
            expect(hit.firstFraction).toBeGreaterThanOrEqual(0);
            expect(hit.firstFraction).toBeLessThanOrEqual(1);
          }
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe('pointMotion', () => {
  it('gives each point of a linear inbetween the path length |B − A| and speed τ′(t)|B − A|', () => {
    const a = closedPolyline(polygon(8));
    const b = closedPolyline(polygon(8, 3, 1, 2));
    const pair = resamplePair(a, b, { count: 8 });
    if (!pair.ok) throw new Error(pair.message);
    const motion = pointMotion(
      (t) => interpolateResampled(pair, t, easeSine).velocities,
      [0, 1],
      [0.5],
    );
    motion.lengths.forEach((length, i) => {
      const expected = distance2(pair.a[i]!, pair.b[i]!);
      expect(length).toBeCloseTo(expected, 12);
      expect(motion.speeds[0]![i]).toBeCloseTo((Math.PI / 2) * expected, 12);
    });
  });

  it('gives a moving point the length of its own path (an arc through a via point)', () => {
    const a = closedPolyline(polygon(6));
    const b = closedPolyline(polygon(6, 1, 4, 0));
    const net = createReevesNetwork(a, b, {
      movingPoints: [{ onA: 0, onB: 0, via: [[2.5, 1.5]], timing: easeSine }],
      alignment: { startOnB: 0, reversed: false },
      samples: 12,
    });
    if (!net.ok) throw new Error(net.message);
    const motion = pointMotion((v) => net.velocities(v), [0, 1], [], 32);
    expect(motion.lengths[0]).toBeCloseTo(net.movingPoints[0]!.pathLength, 6);
  });

  it('refuses fewer than two breakpoints', () => {
    expect(() => pointMotion(() => [], [0], [])).toThrow(RangeError);
  });
});
