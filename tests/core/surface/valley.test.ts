import { describe, expect, it } from 'vitest';
import { gridDescent } from '../../../src/core/surface/grid-descent';
import { sampleGrid } from '../../../src/core/surface/grid';
import { createPresetSurface, TWO_HILLS } from '../../../src/core/surface/presets';
import { steepestDescent } from '../../../src/core/surface/steepest-descent';

const K = 0.4;
const paraboloid = createPresetSurface({ preset: 'paraboloid', curvature: K });

describe('steepestDescent (RK4 on −∇f/|∇f|)', () => {
  it('runs straight down a paraboloid to its bottom; length = the parabola arc ∫√(1 + 4k²r²)', () => {
    const path = steepestDescent(paraboloid, [2, 1]);
    expect(path.stop).toBe('minimum');
    const end = path.points[path.points.length - 1]!;
    expect(Math.hypot(end[0], end[2])).toBeLessThan(6 / 256 / 1024 + 1e-12);
    path.points.forEach((p) => expect(Math.abs(p[2] - p[0] / 2)).toBeLessThan(1e-12));
    const R = Math.sqrt(5);
    const exact = (R * Math.sqrt(1 + 4 * K * K * R * R)) / 2 + Math.asinh(2 * K * R) / (4 * K);
    expect(Math.abs(path.length - exact) / exact).toBeLessThan(1e-4);
  });

  it('follows the flow lines xz = const of a saddle out to the boundary', () => {
    const saddle = createPresetSurface({ preset: 'saddle', curvature: 0.5 });
    const path = steepestDescent(saddle, [1, 0.5]);
    expect(path.stop).toBe('boundary');
    path.points.forEach((p) => expect(Math.abs(p[0] * p[2] - 0.5)).toBeLessThan(1e-7));
    const end = path.points[path.points.length - 1]!;
    expect(end[2]).toBeCloseTo(3, 9);
  });

  it('towards B: reaches B through the valley between two hills', () => {
    const hills = createPresetSurface(TWO_HILLS);
    const path = steepestDescent(hills, [0, 2], { target: [0.2, -2] });
    expect(path.stop).toBe('reached-target');
    expect(path.points[path.points.length - 1]).toEqual([0.2, hills.height(0.2, -2), -2]);
  });

  it('stops at once at a minimum', () => {
    const path = steepestDescent(paraboloid, [0, 0]);
    expect(path).toMatchObject({ stop: 'minimum', steps: 0 });
    expect(path.points.length).toBe(1);
  });

  it('refuses NaN', () => {
    expect(() => steepestDescent(paraboloid, [Number.NaN, 0])).toThrow(RangeError);
  });
});

describe('gridDescent (greedy, 8 neighbours)', () => {
  const grid = sampleGrid(paraboloid, 65, 65);

  it('walks down to the grid minimum with heights strictly falling', () => {
    const path = gridDescent(grid, [2.1, -1.3]);
    expect(path.stop).toBe('minimum');
    expect(path.vertices[path.vertices.length - 1]).toEqual([32, 32]);
    for (let i = 1; i < path.points.length; i++) {
      expect(path.points[i]![1]).toBeLessThan(path.points[i - 1]![1]);
    }
  });

  it('goes diagonally where the gradient is diagonal: (i, i) to the centre in |i − 32| steps', () => {
    const path = gridDescent(grid, [-1.5, -1.5]);
    expect(path.vertices.length).toBe(17);
    path.vertices.forEach(([i, j]) => expect(i).toBe(j));
  });

  it('towards B: arrives at B with the ground distance to B falling every step', () => {
    const hills = sampleGrid(createPresetSurface(TWO_HILLS), 129, 129);
    const path = gridDescent(hills, [0, 2], [0.2, -2]);
    expect(path.stop).toBe('reached-target');
    const goal = path.vertices[path.vertices.length - 1]!;
    const distance = ([i, j]: readonly [number, number]) => Math.hypot(i - goal[0], j - goal[1]);
    for (let k = 1; k < path.vertices.length; k++) {
      expect(distance(path.vertices[k]!)).toBeLessThan(distance(path.vertices[k - 1]!));
    }
  });
});
