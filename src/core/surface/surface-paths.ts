/**
 * The Surface panel's one call: the three paths between A and B — the lecture's plane cut and
 * valley following (RK4 descent towards B, and the greedy grid walk towards B) and the heat
 * method's geodesic — with their lengths for the table. Each entry is the path's typed result,
 * so one failing method (a plane cut that folds) does not hide the others. `pathCurve` turns any
 * of them into a scene curve (a polyline through its points) for an object to follow.
 */
import { createPolyline, type PolylineCurve } from '../curves/polyline';
import type { Vec3 } from '../vector';
import { gridDescent, type GridPath } from './grid-descent';
import { sampleGrid } from './grid';
import type { HeightField } from './height-field';
import { heatGeodesic, type HeatGeodesic } from './heat-geodesic';
import { planeCut, type PlaneCut } from './plane-cut';
import { steepestDescent, type DescentPath } from './steepest-descent';

export interface SurfacePathOptions {
  /** Grid vertices per side for the greedy walk and the geodesic's mesh (default 64). */
  readonly grid?: number;
}

export interface SurfacePaths {
  readonly planeCut: PlaneCut;
  readonly valley: DescentPath;
  readonly greedy: GridPath;
  readonly geodesic: HeatGeodesic;
}

export function surfacePaths(
  surface: HeightField,
  a: readonly [number, number],
  b: readonly [number, number],
  options: SurfacePathOptions = {},
): SurfacePaths {
  const size = Math.max(3, Math.floor(options.grid ?? 64));
  const grid = sampleGrid(surface, size, size);
  return {
    planeCut: planeCut(surface, a, b),
    valley: steepestDescent(surface, a, { target: b }),
    greedy: gridDescent(grid, a, b),
    geodesic: heatGeodesic(surface, grid, a, b),
  };
}

/** A path's points as a scene curve (u ∈ [0, 1] along the polyline). */
export const pathCurve = (points: readonly Vec3[]): PolylineCurve => createPolyline(points);
