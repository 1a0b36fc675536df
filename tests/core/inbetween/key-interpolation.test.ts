import { describe, expect, it } from 'vitest';
import { createCatmullRom } from '../../../src/core/curves/catmull-rom';
import {
  interpolateKeyShapes,
  type KeyShape,
  type Point2,
  type ShapeKey,
} from '../../../src/core/inbetween';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { closedPolyline } from './helpers';

const square = closedPolyline([
  [0, 0],
  [1, 0],
  [1, 1],
  [0, 1],
]);
const diamond = closedPolyline([
  [0.5, -0.5],
  [1.5, 0.5],
  [0.5, 1.5],
  [-0.5, 0.5],
]);

const shapeOf = (result: ReturnType<typeof interpolateKeyShapes>): KeyShape => {
  if (!result.ok) throw new Error(result.message);
  return result.shape;
};

describe('interpolateKeyShapes', () => {
  it('is the lecture’s linear inbetween (1 − t)A + tB for two keys of equal count', () => {
    const keys: ShapeKey[] = [
      { time: 0, shape: square },
      { time: 10, shape: diamond },
    ];
    const mid = shapeOf(interpolateKeyShapes(keys, 2.5));
    mid.points.forEach((p, i) => {
      const a = square.points[i]!;
      const b = diamond.points[i]!;
      expect(p[0]).toBeCloseTo(0.75 * a[0] + 0.25 * b[0], 15);
      expect(p[1]).toBeCloseTo(0.75 * a[1] + 0.25 * b[1], 15);
    });
  });

  it('takes its timing from a distance–time function: with the sine ease the quarter time is at s(¼)', () => {
    const keys: ShapeKey[] = [
      { time: 0, shape: square },
      { time: 1, shape: diamond },
    ];
    const result = interpolateKeyShapes(keys, 0.25, { timing: easeSine });
    if (!result.ok) throw new Error(result.message);
    const s = easeSine.position(0.25);
    expect(result.shape.points[1]![0]).toBeCloseTo(1 + s * 0.5, 15);
    // Exact velocity: (B − A) · τ′(t) / duration.
    expect(result.velocities[1]![0]).toBeCloseTo(0.5 * easeSine.velocity(0.25), 15);
  });

  it('interpolates the control points of two Bézier paths of one type: the inbetween is the Bézier of the blended controls', () => {
    const a: KeyShape = {
      kind: 'bezier',
      points: [
        [0, 0],
        [1, 2],
        [2, 2],
        [3, 0],
      ],
      closed: false,
    };
    const b: KeyShape = {
      kind: 'bezier',
      points: [
        [0, 0],
        [1, -2],
        [2, -2],
        [3, 0],
      ],
      closed: false,
    };
    const mid = shapeOf(
      interpolateKeyShapes(
        [
          { time: 0, shape: a },
          { time: 1, shape: b },
        ],
        0.5,
      ),
    );
    expect(mid.kind).toBe('bezier');
    expect(mid.points).toEqual([
      [0, 0],
      [1, 0],
      [2, 0],
      [3, 0],
    ]);
  });

  it('with equally spaced keys, Catmull-Rom in time equals the core’s uniform Catmull-Rom through each point’s keyed positions', () => {
    const shapes: Point2[][] = [
      [
        [0, 0],
        [1, 0],
      ],
      [
        [1, 2],
        [2, 1],
      ],
      [
        [3, 1],
        [2, 3],
      ],
      [
        [4, 4],
        [0, 2],
      ],
    ];
    const keys = shapes.map((points, i) => ({ time: 10 * i, shape: closedPolyline(points) }));
    for (let k = 0; k < 2; k++) {
      const curve = createCatmullRom(
        shapes.map((points) => [points[k]![0], points[k]![1], 0] as const),
        { parametrization: 'uniform', tension: 0.5 },
      );
      for (const time of [0, 3, 10, 14.5, 22, 29.9, 30]) {
        const ours = shapeOf(interpolateKeyShapes(keys, time, { method: 'catmull-rom' })).points[
          k
        ]!;
        const theirs = curve.point(time / 30);
        expect(Math.abs(ours[0] - theirs[0])).toBeLessThan(1e-12);
        expect(Math.abs(ours[1] - theirs[1])).toBeLessThan(1e-12);
      }
    }
  });

  it('keeps a point’s velocity continuous across a key when keys are unequally spaced (C¹ in time)', () => {
    const keys: ShapeKey[] = [
      { time: 0, shape: closedPolyline([[0, 0]]) },
      { time: 2, shape: closedPolyline([[1, 3]]) },
      { time: 10, shape: closedPolyline([[5, -1]]) },
    ];
    const before = interpolateKeyShapes(keys, 2 - 1e-9, { method: 'catmull-rom' });
    const after = interpolateKeyShapes(keys, 2 + 1e-9, { method: 'catmull-rom' });
    if (!before.ok || !after.ok) throw new Error('failed');
    expect(Math.abs(before.velocities[0]![0] - after.velocities[0]![0])).toBeLessThan(1e-6);
    expect(Math.abs(before.velocities[0]![1] - after.velocities[0]![1])).toBeLessThan(1e-6);
    // The tangent at the key is the central difference over the neighbours: (5 − 0)/10.
    expect(before.velocities[0]![0]).toBeCloseTo(0.5, 6);
  });

  it('clamps times outside the keys to the first and last key', () => {
    const keys: ShapeKey[] = [
      { time: 0, shape: square },
      { time: 1, shape: diamond },
    ];
    expect(shapeOf(interpolateKeyShapes(keys, -5)).points).toEqual(square.points);
    expect(shapeOf(interpolateKeyShapes(keys, 7)).points).toEqual(diamond.points);
  });

  it('reports counts, kinds, closedness and key times that do not fit, and refuses NaN', () => {
    const three = closedPolyline([
      [0, 0],
      [1, 0],
      [0, 1],
    ]);
    const result = interpolateKeyShapes(
      [
        { time: 0, shape: square },
        { time: 1, shape: three },
      ],
      0.5,
    );
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.reason).toBe('count-mismatch');
    const open = { ...diamond, closed: false };
    const closedness = interpolateKeyShapes(
      [
        { time: 0, shape: square },
        { time: 1, shape: open },
      ],
      0.5,
    );
    expect(!closedness.ok && closedness.reason).toBe('closedness-mismatch');
    const times = interpolateKeyShapes(
      [
        { time: 1, shape: square },
        { time: 1, shape: diamond },
      ],
      0.5,
    );
    expect(!times.ok && times.reason).toBe('key-times');
    expect(() => interpolateKeyShapes([{ time: 0, shape: square }], NaN)).toThrow(RangeError);
  });
});
