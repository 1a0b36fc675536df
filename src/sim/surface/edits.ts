/**
 * The Surface panel's edits as pure functions Scene → Scene (tested in Node), and the surface's
 * derived data cached per value: the height field (core/surface `createSurface`, a formula with a
 * syntax error gives its message and position) and the paths between A and B
 * (core/surface `surfacePaths` on a SCENE_LIMITS.surfaceGrid grid).
 */
import {
  createSurface,
  TWO_HILLS,
  type HeightField,
  type SurfaceResult,
  type SurfaceSpec,
} from '../../core/surface';
import { DEFAULT_BOUNDS, insideBounds } from '../../core/surface/height-field';
import { addPathCurve, type PathCurveResult } from '../capture/path-curve';
import { SCENE_LIMITS } from '../limits';
import { DEFAULT_SURFACE, withSurface } from './defaults';
import { computeSurfacePathsData, type SurfacePathsData } from './paths-data';

export { DEFAULT_SURFACE, withSurface } from './defaults';
import { memoPerValue } from '../memo';
import type { Scene, SurfacePathKind, SurfaceSceneSpec } from '../scene';

export const SURFACE_PATH_KINDS: readonly SurfacePathKind[] = [
  'planeCut',
  'valley',
  'greedy',
  'geodesic',
];

export const SURFACE_PATH_NAMES: Readonly<Record<SurfacePathKind, string>> = {
  planeCut: 'plane cut',
  valley: 'valley (RK4 descent)',
  greedy: 'greedy grid walk',
  geodesic: 'geodesic (heat method)',
};

/** Each path's colour in 3D and in the table. */
export const SURFACE_PATH_COLORS: Readonly<Record<SurfacePathKind, string>> = {
  planeCut: '#f08c00',
  valley: '#1c7ed6',
  greedy: '#868e96',
  geodesic: '#d6336c',
};

/** The preset of each kind with the parameters the panel starts from. */
export const SURFACE_PRESETS: Readonly<Record<string, SurfaceSpec>> = {
  hills: { kind: 'preset', ...TWO_HILLS },
  saddle: { kind: 'preset', preset: 'saddle', curvature: 0.25 },
  paraboloid: { kind: 'preset', preset: 'paraboloid', curvature: 0.2 },
  terrain: { kind: 'preset', preset: 'terrain', amplitude: 0.4, frequencyX: 1.2, frequencyZ: 0.9 },
};

const surfaceOrDefault = (scene: Scene): SurfaceSceneSpec => scene.surface ?? DEFAULT_SURFACE;

/** A new surface; A and B are moved into its bounds (clamped) when they fall outside. */
export function setSurfaceSpec(scene: Scene, surface: SurfaceSpec): Scene {
  const spec = surfaceOrDefault(scene);
  const box = surface.bounds ?? DEFAULT_BOUNDS;
  const clamp = ([x, z]: readonly [number, number]): readonly [number, number] => [
    Math.min(box.maxX, Math.max(box.minX, x)),
    Math.min(box.maxZ, Math.max(box.minZ, z)),
  ];
  return withSurface(scene, { ...spec, surface, a: clamp(spec.a), b: clamp(spec.b) });
}

/** Moves A or B to (x, z); a point outside the bounds is refused (null). */
export function setEndpoint(
  scene: Scene,
  which: 'a' | 'b',
  point: readonly [number, number],
): Scene | null {
  const spec = surfaceOrDefault(scene);
  const box = spec.surface.bounds ?? DEFAULT_BOUNDS;
  if (!insideBounds(box, point[0], point[1])) return null;
  return withSurface(scene, { ...spec, [which]: [point[0], point[1]] });
}

export function togglePath(scene: Scene, kind: SurfacePathKind, shown: boolean): Scene {
  const spec = surfaceOrDefault(scene);
  const paths = SURFACE_PATH_KINDS.filter((k) => (k === kind ? shown : spec.paths.includes(k)));
  return withSurface(scene, { ...spec, paths });
}

/** The height field of the spec, or the formula's error. Cached per spec value. */
export const surfaceOf = memoPerValue((spec: SurfaceSpec): SurfaceResult => createSurface(spec));

export type SurfacePathsOutcome =
  | { readonly ok: true; readonly surface: HeightField; readonly paths: SurfacePathsData }
  | { readonly ok: false; readonly message: string };

/**
 * The four paths between A and B (plain data, paths-data.ts), or why there are none (the formula
 * does not parse, a height is not finite). Cached per surface value, shared by the panel and the
 * 3D layer. `computeSurfacePaths` and `surfacePathsOf` compute on the calling thread (0.3–0.5 s
 * for two hills on a loaded 2-core machine, see limits.ts surfaceGrid); the app reads the paths
 * through paths-tracker.ts, which computes them in the heavy-work worker and stores the finished
 * result here (`storeSurfacePaths`).
 */
const pathsCache = new WeakMap<SurfaceSceneSpec, SurfacePathsOutcome>();

export function computeSurfacePaths(spec: SurfaceSceneSpec): SurfacePathsOutcome {
  const surface = surfaceOf(spec.surface);
  if (!surface.ok) return { ok: false, message: surface.error.message };
  try {
    const paths = computeSurfacePathsData(
      surface.surface,
      spec.a,
      spec.b,
      SCENE_LIMITS.surfaceGrid,
    );
    return { ok: true, surface: surface.surface, paths };
  } catch (error) {
    return { ok: false, message: error instanceof Error ? error.message : String(error) };
  }
}

/** The cached paths of `spec`, or null when they have not been computed yet. */
export const cachedSurfacePaths = (spec: SurfaceSceneSpec): SurfacePathsOutcome | null =>
  pathsCache.get(spec) ?? null;

/** Keeps `outcome` as the paths of `spec` (a finished worker job, paths-tracker.ts). */
export function storeSurfacePaths(spec: SurfaceSceneSpec, outcome: SurfacePathsOutcome): void {
  pathsCache.set(spec, outcome);
}

/** The paths of `spec`, computed here (on the calling thread) when not cached. */
export function surfacePathsOf(spec: SurfaceSceneSpec): SurfacePathsOutcome {
  const cached = pathsCache.get(spec);
  if (cached) return cached;
  const outcome = computeSurfacePaths(spec);
  pathsCache.set(spec, outcome);
  return outcome;
}

/** The points and length of one path, or its failure message. */
export function pathOf(
  paths: SurfacePathsData,
  kind: SurfacePathKind,
):
  | { readonly points: readonly (readonly [number, number, number])[]; readonly length: number }
  | string {
  const path = paths[kind];
  if ('ok' in path && !path.ok) return path.message;
  return { points: path.points, length: path.length };
}

/**
 * "Use as path": the chosen surface path as a polyline curve that an object follows, marked as
 * the surface's path curve (objects on it take the surface normal as their up vector).
 */
export function useSurfacePath(
  scene: Scene,
  kind: SurfacePathKind,
  objectId: string | null = null,
): PathCurveResult | null {
  if (!scene.surface) return null;
  const outcome = surfacePathsOf(scene.surface);
  if (!outcome.ok) return null;
  const path = pathOf(outcome.paths, kind);
  if (typeof path === 'string' || path.points.length < 2) return null;
  const added = addPathCurve(scene, path.points, {
    name: `Surface path (${SURFACE_PATH_NAMES[kind]})`,
    type: 'polyline',
    objectId,
  });
  const surface = { ...scene.surface, pathCurveId: added.curveId };
  return { ...added, scene: withSurface(added.scene, surface) };
}
