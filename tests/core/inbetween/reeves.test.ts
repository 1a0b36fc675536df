import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  coonsPoint,
  createReevesNetwork,
  interpolateResampled,
  resamplePair,
  type KeyShape,
  type Point2,
  type ReevesNetwork,
} from '../../../src/core/inbetween';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { easeParabolic } from '../../../src/core/speed/ease-parabolic';
import { closedPolyline, distance2, openPolyline, polygon, star } from './helpers';

const square = closedPolyline([
  [-1, -1],
  [1, -1],
  [1, 1],
  [-1, 1],
]);
const starShape = closedPolyline(star(5, 1.3));

const network = (a: KeyShape, b: KeyShape, options = {}): ReevesNetwork => {
  const result = createReevesNetwork(a, b, options);
  if (!result.ok) throw new Error(result.message);
  return result;
};

describe('coonsPoint', () => {
  it('reproduces four corner-compatible boundary curves exactly (a curved quad)', () => {
    const patch = {
      bottom: (u: number): Point2 => [u, 0.3 * Math.sin(Math.PI * u)],
      top: (u: number): Point2 => [u, 1 + 0.2 * u * u],
      left: (v: number): Point2 => [0.1 * Math.sin(Math.PI * v), v],
      right: (v: number): Point2 => [1 + 0.3 * v * (1 - v), v + 0.2 * v * v],
    };
    for (let i = 0; i <= 20; i++) {
      const w = i / 20;
      expect(distance2(coonsPoint(patch, w, 0), patch.bottom(w))).toBeLessThan(1e-12);
      expect(distance2(coonsPoint(patch, w, 1), patch.top(w))).toBeLessThan(1e-12);
      expect(distance2(coonsPoint(patch, 0, w), patch.left(w))).toBeLessThan(1e-12);
      expect(distance2(coonsPoint(patch, 1, w), patch.right(w))).toBeLessThan(1e-12);
    }
  });
});

describe('createReevesNetwork', () => {
  const movingPoints = [
    { onA: 0.125, onB: 0.1, via: [[2, 0.5]] as Point2[], timing: easeSine },
    {
      onA: 0.6,
      onB: 0.62,
      via: [
        [-0.2, -2],
        [-1, -1.5],
      ] as Point2[],
      timing: easeParabolic(0.2, 0.7),
    },
  ];

  it('makes every patch reproduce its four boundaries (key pieces and moving-point paths) to 1e-12', () => {
    const net = network(square, starShape, { movingPoints, samples: 120 });
    expect(net.patches.length).toBe(2);
    net.patches.forEach((patch, index) => {
      for (let i = 0; i <= 16; i++) {
        const w = i / 16;
        expect(distance2(net.patchPoint(index, w, 0), patch.bottom(w))).toBeLessThan(1e-12);
        expect(distance2(net.patchPoint(index, w, 1), patch.top(w))).toBeLessThan(1e-12);
        expect(distance2(net.patchPoint(index, 0, w), patch.left(w))).toBeLessThan(1e-12);
        expect(distance2(net.patchPoint(index, 1, w), patch.right(w))).toBeLessThan(1e-12);
      }
    });
  });

  it('passes through the moving points: at every time the inbetween contains each moving point’s position', () => {
    const net = network(square, starShape, { movingPoints, samples: 120 });
    for (const v of [0.2, 0.5, 0.8]) {
      const points = net.inbetween(v).points;
      for (const m of net.movingPoints) {
        const nearest = Math.min(...points.map((p) => distance2(p, m.position(v))));
        expect(nearest).toBeLessThan(1e-12);
      }
    }
  });

  it('is the key shapes at v = 0 and v = 1 (resampled by arc length)', () => {
    const net = network(square, starShape, { movingPoints, samples: 120 });
    const first = net.inbetween(0).points;
    // Every sample at v = 0 lies on the square's boundary, and at v = 1 on the star's.
    for (const p of first)
      expect(Math.abs(Math.max(Math.abs(p[0]), Math.abs(p[1])) - 1)).toBeLessThan(1e-12);
    expect(first.length).toBe(120);
    const edges = starShape.points.map((p, i) => [p, starShape.points[(i + 1) % 10]!] as const);
    const offEdge = (q: Point2) =>
      Math.min(
        ...edges.map(([p, r]) => {
          const cross = (r[0] - p[0]) * (q[1] - p[1]) - (r[1] - p[1]) * (q[0] - p[0]);
          return (
            Math.abs(cross) / distance2(p, r) +
            Math.max(0, distance2(p, q) + distance2(q, r) - distance2(p, r))
          );
        }),
      );
    for (const q of net.inbetween(1).points) expect(offEdge(q)).toBeLessThan(1e-10);
  });

  it('reduces to the resampled linear inbetween without moving points (closed: aligned start and winding)', () => {
    const a = closedPolyline(polygon(7, 1, 0.2, 0, 0.3));
    const b = closedPolyline(star(4, 1.2).reverse());
    const count = 90;
    const net = network(a, b, { samples: count });
    const pair = resamplePair(a, b, { count });
    if (!pair.ok) throw new Error(pair.message);
    expect(net.alignment.reversed).toBe(pair.alignment.reversed);
    for (const v of [0, 0.1, 0.37, 0.5, 0.9, 1]) {
      const ours = net.inbetween(v).points;
      const linear = interpolateResampled(pair, v).shape.points;
      expect(ours.length).toBe(count);
      ours.forEach((p, i) => expect(distance2(p, linear[i]!)).toBeLessThan(1e-9));
    }
  });

  it('reduces to the resampled linear inbetween without moving points (open shapes, end to end)', () => {
    const a = openPolyline([
      [0, 0],
      [1, 1],
      [2, 0],
    ]);
    const b: KeyShape = {
      kind: 'bezier',
      points: [
        [0, 2],
        [1, 4],
        [3, 4],
        [4, 2],
      ],
      closed: false,
    };
    const net = network(a, b, { samples: 33 });
    const pair = resamplePair(a, b, { count: 33 });
    if (!pair.ok) throw new Error(pair.message);
    for (const v of [0.25, 0.75]) {
      const ours = net.inbetween(v).points;
      const linear = interpolateResampled(pair, v).shape.points;
      ours.forEach((p, i) => expect(distance2(p, linear[i]!)).toBeLessThan(1e-9));
    }
  });

  it('shows its alignment and takes an override (start point and winding)', () => {
    const net = network(square, starShape, { samples: 40 });
    expect(net.alignment.startOnB).toBeGreaterThanOrEqual(0);
    const forced = network(square, starShape, {
      samples: 40,
      alignment: { startOnB: 0.5, reversed: true },
    });
    expect(forced.alignment).toEqual({ startOnB: 0.5, reversed: true });
    // The implicit moving point pairs A's start with B at half its length: the star's inner vertex at angle π.
    expect(distance2(forced.inbetween(1).points[0]!, [-1.3 * 0.45, 0])).toBeLessThan(1e-9);
  });

  it('gives exact velocities: ∂S/∂v agrees with a central difference of the inbetweens', () => {
    const net = network(square, starShape, { movingPoints, samples: 60 });
    const h = 1e-6;
    const v = 0.43;
    const exact = net.velocities(v);
    const before = net.inbetween(v - h).points;
    const after = net.inbetween(v + h).points;
    exact.forEach((e, i) => {
      const dx = (after[i]![0] - before[i]![0]) / (2 * h);
      const dy = (after[i]![1] - before[i]![1]) / (2 * h);
      expect(Math.abs(e[0] - dx) + Math.abs(e[1] - dy)).toBeLessThan(1e-5);
    });
  });

  it('refuses moving points that meet B in another order than A (their paths would cross)', () => {
    const result = createReevesNetwork(square, starShape, {
      movingPoints: [
        { onA: 0.1, onB: 0.5 },
        { onA: 0.3, onB: 0.2 },
        { onA: 0.6, onB: 0.8 },
      ],
      alignment: { startOnB: 0, reversed: false },
    });
    expect(!result.ok && result.reason).toBe('moving-point-order');
  });

  it('refuses an open shape’s end paired with an inner point, and a closed shape against an open one', () => {
    const a = openPolyline([
      [0, 0],
      [1, 0],
    ]);
    const b = openPolyline([
      [0, 1],
      [1, 1],
    ]);
    const end = createReevesNetwork(a, b, { movingPoints: [{ onA: 0, onB: 0.5 }] });
    expect(!end.ok && end.reason).toBe('unpaired-end');
    const mixed = createReevesNetwork(a, square);
    expect(!mixed.ok && mixed.reason).toBe('closedness-mismatch');
  });

  it('never gives NaN: random shapes and moving points, degenerate ones included, give a network or a typed failure', () => {
    const point = fc.tuple(
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
    );
    const shape = fc.oneof(
      fc.array(point, { minLength: 1, maxLength: 12 }),
      point.map((p) => [p]), // one point
      point.chain((p) =>
        fc.integer({ min: 2, max: 6 }).map((n) => Array.from({ length: n }, () => p)),
      ), // coincident
      fc.tuple(point, point).map(([p, q]) => [p, q, [2 * q[0] - p[0], 2 * q[1] - p[1]] as Point2]), // zero area
    );
    fc.assert(
      fc.property(
        shape,
        shape,
        fc.boolean(),
        fc.array(
          fc.tuple(
            fc.double({ min: 0, max: 1, noNaN: true }),
            fc.double({ min: 0, max: 1, noNaN: true }),
          ),
          {
            maxLength: 4,
          },
        ),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (pa, pb, closed, pairs, v) => {
          const result = createReevesNetwork(
            { kind: 'polyline', points: pa, closed },
            { kind: 'polyline', points: pb, closed },
            { movingPoints: pairs.map(([onA, onB]) => ({ onA, onB })), samples: 24 },
          );
          if (!result.ok) {
            expect(result.message.length).toBeGreaterThan(0);
            return;
          }
          const points = result.inbetween(v).points;
          expect(points.every((p) => Number.isFinite(p[0]) && Number.isFinite(p[1]))).toBe(true);
          expect(
            result.velocities(v).every((p) => Number.isFinite(p[0]) && Number.isFinite(p[1])),
          ).toBe(true);
        },
      ),
      { numRuns: 60 },
    );
  });
});
