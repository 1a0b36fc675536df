/**
 * The surface paths as plain data (structured-clone safe), the form they cross the heavy-work
 * worker boundary in (sim/work) and the form the panel, the 3D layer and "use as path" read.
 * core/surface `surfacePaths` gives the plane cut with its exact cut curve P(λ), a closure: it is
 * dropped here, and the sampled polyline, its length and error estimate, and the two normals
 * are kept. The other three paths are plain data already.
 */
import {
  gridDescent,
  heatGeodesic,
  planeCut,
  sampleGrid,
  steepestDescent,
  type DescentPath,
  type GridPath,
  type HeatGeodesic,
  type HeightField,
  type PlaneCut,
  type SurfacePaths,
} from '../../core/surface';

/** A plane cut without its curve closure: points, length, normals, or its failure. */
export type PlaneCutData =
  | Omit<Extract<PlaneCut, { readonly ok: true }>, 'curve'>
  | Extract<PlaneCut, { readonly ok: false }>;

export interface SurfacePathsData {
  readonly planeCut: PlaneCutData;
  readonly valley: DescentPath;
  readonly greedy: GridPath;
  readonly geodesic: HeatGeodesic;
}

/** `paths` without the plane cut's curve closure (every other field as it is). */
export function surfacePathsData(paths: SurfacePaths): SurfacePathsData {
  let planeCut: PlaneCutData;
  if (paths.planeCut.ok) {
    const { curve: _curve, ...rest } = paths.planeCut;
    planeCut = rest;
  } else planeCut = paths.planeCut;
  return { planeCut, valley: paths.valley, greedy: paths.greedy, geodesic: paths.geodesic };
}

/**
 * core/surface `surfacePaths` on a `grid` × `grid` grid, as plain data: the same four calls in
 * the same order (tests/browser/work checks the result equals `surfacePaths`'s), reporting the
 * fraction done after each (weights: the plane cut and the descent are quick, the grid sample,
 * and above all the heat method's two solves, are the bulk).
 */
export function computeSurfacePathsData(
  surface: HeightField,
  a: readonly [number, number],
  b: readonly [number, number],
  grid: number,
  onProgress: (fraction: number) => void = () => {},
): SurfacePathsData {
  const size = Math.max(3, Math.floor(grid));
  const cut = planeCut(surface, a, b);
  onProgress(0.05);
  const valley = steepestDescent(surface, a, { target: b });
  onProgress(0.1);
  const sampled = sampleGrid(surface, size, size);
  onProgress(0.2);
  const greedy = gridDescent(sampled, a, b);
  onProgress(0.25);
  const geodesic = heatGeodesic(surface, sampled, a, b);
  onProgress(1);
  return surfacePathsData({ planeCut: cut, valley, greedy, geodesic });
}
