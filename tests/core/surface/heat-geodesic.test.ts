import { describe, expect, it } from 'vitest';
import { choleskySolve } from '../../../src/core/fitting/cholesky';
import { bandCholeskyFactor, bandCholeskySolve } from '../../../src/core/surface/band-cholesky';
import { createRandom } from '../../../src/core/smoothing';
import {
  buildHeatMesh,
  createPresetSurface,
  createSurface,
  heatGeodesic,
  planeCut,
  sampleGrid,
  TWO_HILLS,
} from '../../../src/core/surface';

const flat = (() => {
  const result = createSurface({ kind: 'expression', text: '0.3*x - 0.2*z + 1' });
  if (!result.ok) throw new Error('parse');
  return result.surface;
})();

describe('bandCholesky', () => {
  it('solves a banded SPD system like the dense Cholesky of core/fitting', () => {
    const n = 30;
    const w = 5;
    const random = createRandom(9);
    const dense = Array.from({ length: n }, () => new Array<number>(n).fill(0));
    for (let i = 0; i < n; i++) {
      for (let d = 1; d < w && i + d < n; d++) {
        const v = random.uniform() - 0.5;
        dense[i]![i + d] = v;
        dense[i + d]![i] = v;
      }
      dense[i]![i] = 5 + random.uniform();
    }
    const band = new Float64Array(n * w);
    for (let i = 0; i < n; i++)
      for (let k = 0; k < w; k++) band[i * w + k] = dense[i]![i - (w - 1) + k] ?? 0;
    const b = Array.from({ length: n }, () => random.normal());
    expect(bandCholeskyFactor(band, n, w)).toBe(true);
    const x = bandCholeskySolve(band, n, w, Float64Array.from(b));
    const peer = choleskySolve(
      dense,
      b.map((v) => [v]),
    );
    if (!peer.ok) throw new Error('dense Cholesky failed');
    x.forEach((v, i) => expect(v).toBeCloseTo(peer.solution[i]![0]!, 13));
  });
});

describe('buildHeatMesh', () => {
  const grid = sampleGrid(flat, 17, 17);
  const mesh = buildHeatMesh(grid);

  it('has the surface area as total mass (a plane: 36·√(1 + 0.3² + 0.2²))', () => {
    const total = mesh.mass.reduce((s, m) => s + m, 0);
    expect(total).toBeCloseTo(36 * Math.sqrt(1 + 0.09 + 0.04), 11);
  });

  it('the cotangent Laplacian annihilates linear functions at interior vertices', () => {
    const { nx } = grid;
    const value = (v: number) => 2 * (v % nx) - 3 * Math.floor(v / nx);
    for (let j = 1; j < 16; j++) {
      for (let i = 1; i < 16; i++) {
        const v = j * nx + i;
        let sum = mesh.degree[v]! * value(v);
        const offsets = [1, -1, nx, -nx, nx + 1, -nx - 1, 1 - nx, nx - 1];
        offsets.forEach((o, k) => (sum -= mesh.weights[v * 8 + k]! * value(v + o)));
        expect(Math.abs(sum)).toBeLessThan(1e-12);
      }
    }
  });
});

describe('heatGeodesic', () => {
  it('on a plane gives the Euclidean distance: φ within 1 %, the traced path within 0.5 % (65 × 65)', () => {
    const plane = createPresetSurface({ preset: 'paraboloid', curvature: 0 });
    const grid = sampleGrid(plane, 65, 65);
    const result = heatGeodesic(plane, grid, [-2, -1], [2, 1.5]);
    if (!result.ok) throw new Error(result.message);
    const exact = Math.hypot(4, 2.5);
    expect(Math.abs(result.distance - exact) / exact).toBeLessThan(0.01);
    expect(Math.abs(result.length - exact) / exact).toBeLessThan(0.005);
  });

  it('on a paraboloid through its axis follows the meridian: the parabola arc within 1 % (65 × 65)', () => {
    // Meridians of a surface of revolution are geodesics; for k r = 0.375 (< π/2) the one over
    // the apex is the shortest path between opposite points (going round is longer: π r vs 3.26).
    const k = 0.25;
    const r = 1.5;
    const surface = createPresetSurface({ preset: 'paraboloid', curvature: k });
    const grid = sampleGrid(surface, 65, 65);
    const result = heatGeodesic(surface, grid, [-r, 0], [r, 0]);
    if (!result.ok) throw new Error(result.message);
    const exact = r * Math.sqrt(1 + 4 * k * k * r * r) + Math.asinh(2 * k * r) / (2 * k);
    expect(Math.abs(result.length - exact) / exact).toBeLessThan(0.01);
    expect(Math.abs(result.distance - exact) / exact).toBeLessThan(0.02);
    result.points.forEach((p) => expect(Math.abs(p[2])).toBeLessThan(grid.dx));
  });

  it('between two hills is no longer than the plane cut and no shorter than the chord', () => {
    const hills = createPresetSurface(TWO_HILLS);
    const grid = sampleGrid(hills, 65, 65);
    const a = [-1.8, 1.2] as const;
    const b = [1.9, -1] as const;
    const geodesic = heatGeodesic(hills, grid, a, b);
    const cut = planeCut(hills, a, b);
    if (!geodesic.ok || !cut.ok) throw new Error('failed');
    const pa = [a[0], hills.height(a[0], a[1]), a[1]] as const;
    const pb = [b[0], hills.height(b[0], b[1]), b[1]] as const;
    expect(geodesic.length).toBeGreaterThanOrEqual(
      Math.hypot(pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]),
    );
    expect(geodesic.length).toBeLessThan(cut.length * 1.01);
    expect(geodesic.points[0]).toEqual(pa);
    expect(geodesic.points[geodesic.points.length - 1]).toEqual(pb);
  });

  it('refuses NaN end points', () => {
    const grid = sampleGrid(flat, 9, 9);
    expect(() => heatGeodesic(flat, grid, [0, Number.NaN], [1, 1])).toThrow(/A\.z/);
  });
});
