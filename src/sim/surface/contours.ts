/**
 * Contour lines of a sampled height field by marching squares (Lorensen and Cline's marching
 * cubes in two dimensions): in each grid cell, the level crosses every edge whose end heights lie
 * on either side of it, at the linearly interpolated point; the crossings are joined in pairs
 * (a saddle cell, four crossings, joins them by the cell's centre value). The segments lie on the
 * bilinear surface through the grid heights, within the grid's O(h²) of the true contour.
 */
import type { HeightGrid } from '../../core/surface/grid';
import type { Vec3 } from '../../core/vector';

/** `count` levels evenly inside (min, max) of the grid heights (never at the extremes). */
export function contourLevels(grid: HeightGrid, count: number): number[] {
  let min = Infinity;
  let max = -Infinity;
  for (const h of grid.heights) {
    if (h < min) min = h;
    if (h > max) max = h;
  }
  if (!(max > min)) return [];
  return Array.from({ length: count }, (_, k) => min + ((k + 1) * (max - min)) / (count + 1));
}

/** Segments (pairs of points, on the surface at height `level`) of every contour level. */
export function contourSegments(grid: HeightGrid, levels: readonly number[]): Vec3[] {
  const { nx, nz, minX, minZ, dx, dz, heights } = grid;
  const out: Vec3[] = [];
  for (const level of levels) {
    for (let j = 0; j + 1 < nz; j++) {
      for (let i = 0; i + 1 < nx; i++) {
        const corners = [
          [i, j],
          [i + 1, j],
          [i + 1, j + 1],
          [i, j + 1],
        ] as const;
        const values = corners.map(([a, b]) => heights[b * nx + a]! - level);
        const crossings: Vec3[] = [];
        for (let e = 0; e < 4; e++) {
          const v0 = values[e]!;
          const v1 = values[(e + 1) % 4]!;
          if (v0 < 0 === v1 < 0) continue;
          const f = v0 / (v0 - v1);
          const [a0, b0] = corners[e]!;
          const [a1, b1] = corners[(e + 1) % 4]!;
          crossings.push([
            minX + (a0 + f * (a1 - a0)) * dx,
            level,
            minZ + (b0 + f * (b1 - b0)) * dz,
          ]);
        }
        if (crossings.length === 2) out.push(crossings[0]!, crossings[1]!);
        else if (crossings.length === 4) {
          const centre = values.reduce((s, x) => s + x, 0) / 4;
          // Crossings are on edges 0..3 in order; the centre's sign picks the pairing.
          const positive = values[0]! >= 0 === centre >= 0;
          if (positive) out.push(crossings[0]!, crossings[3]!, crossings[1]!, crossings[2]!);
          else out.push(crossings[0]!, crossings[1]!, crossings[2]!, crossings[3]!);
        }
      }
    }
  }
  return out;
}
