/**
 * The surface sampled on a regular grid of nx × nz vertices over its bounds (the mesh the app
 * draws, the greedy valley search walks and the heat method triangulates). Vertex (i, j) is at
 * x = minX + i·Δx, z = minZ + j·Δz, stored row by row: index j·nx + i.
 * A non-finite height (a formula outside its domain) raises RangeError naming the vertex.
 */
import type { Vec3 } from '../vector';
import type { HeightField } from './height-field';
import { requireCount } from '../smoothing/samples';

export interface HeightGrid {
  readonly nx: number;
  readonly nz: number;
  readonly minX: number;
  readonly minZ: number;
  readonly dx: number;
  readonly dz: number;
  /** Heights, index j·nx + i. */
  readonly heights: Float64Array;
}

export function sampleGrid(surface: HeightField, nx: number, nz: number): HeightGrid {
  requireCount(nx, 'nx', 2);
  requireCount(nz, 'nz', 2);
  const { minX, maxX, minZ, maxZ } = surface.bounds;
  const dx = (maxX - minX) / (nx - 1);
  const dz = (maxZ - minZ) / (nz - 1);
  const heights = new Float64Array(nx * nz);
  for (let j = 0; j < nz; j++) {
    const z = minZ + j * dz;
    for (let i = 0; i < nx; i++) {
      const x = minX + i * dx;
      const y = surface.height(x, z);
      if (!Number.isFinite(y)) {
        throw new RangeError(
          `the surface has no finite height at grid vertex (${x}, ${z}): got ${y}`,
        );
      }
      heights[j * nx + i] = y;
    }
  }
  return { nx, nz, minX, minZ, dx, dz, heights };
}

export const gridPoint = (grid: HeightGrid, i: number, j: number): Vec3 => [
  grid.minX + i * grid.dx,
  grid.heights[j * grid.nx + i]!,
  grid.minZ + j * grid.dz,
];

/** The grid vertex nearest to (x, z) (clamped into the grid). */
export function nearestVertex(grid: HeightGrid, x: number, z: number): readonly [number, number] {
  const i = Math.min(grid.nx - 1, Math.max(0, Math.round((x - grid.minX) / grid.dx)));
  const j = Math.min(grid.nz - 1, Math.max(0, Math.round((z - grid.minZ) / grid.dz)));
  return [i, j];
}

/** Σ |Pᵢ₊₁ − Pᵢ| of a polyline. */
export function polylineLength(points: readonly Vec3[]): number {
  let sum = 0;
  for (let i = 1; i < points.length; i++) {
    const a = points[i - 1]!;
    const b = points[i]!;
    sum += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }
  return sum;
}
