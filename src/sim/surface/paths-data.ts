/**
 * The surface paths as plain data (structured-clone safe), the form they cross the heavy-work
 * worker boundary in (sim/work) and the form the panel, the 3D layer and "use as path" read.
 * core/surface `surfacePaths` gives the plane cut with its exact cut curve P(λ), a closure: it is
 * dropped here, and the sampled polyline, its length and error estimate, and the two normals
 * are kept. The other three paths are plain data already.
 */
import {
  surfacePaths,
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

/** core/surface `surfacePaths` on a `grid` × `grid` grid, as plain data. */
export const computeSurfacePathsData = (
  surface: HeightField,
  a: readonly [number, number],
  b: readonly [number, number],
  grid: number,
): SurfacePathsData => surfacePathsData(surfacePaths(surface, a, b, { grid }));
