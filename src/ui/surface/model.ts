/**
 * The Surface panel's view model (plain TypeScript, tested in Node): the surface's kind and
 * formula, the formula's error with a caret under its position, A and B with their heights, and
 * the table of paths with their lengths and how each stopped.
 */
import type { SurfaceSpec } from '../../core/surface/surface-spec';
import type { Scene, SurfacePathKind, SurfaceSceneSpec } from '../../sim/scene';
import {
  cachedSurfacePaths,
  DEFAULT_SURFACE,
  pathOf,
  SURFACE_PATH_COLORS,
  SURFACE_PATH_KINDS,
  SURFACE_PATH_NAMES,
  surfaceOf,
  type SurfacePathsOutcome,
} from '../../sim/surface/edits';
import { formatValue } from '../plot/ticks';

export type SurfaceChoice = 'hills' | 'saddle' | 'paraboloid' | 'terrain' | 'expression';

export const SURFACE_CHOICES: readonly { readonly value: SurfaceChoice; readonly label: string }[] =
  [
    { value: 'hills', label: 'two hills' },
    { value: 'saddle', label: 'saddle' },
    { value: 'paraboloid', label: 'paraboloid' },
    { value: 'terrain', label: 'sin·cos terrain' },
    { value: 'expression', label: 'formula y = f(x, z)' },
  ];

export const choiceOf = (spec: SurfaceSpec): SurfaceChoice =>
  spec.kind === 'expression' ? 'expression' : spec.preset;

export interface PathRow {
  readonly kind: SurfacePathKind;
  readonly name: string;
  readonly color: string;
  readonly shown: boolean;
  /** The length (scene units) or the reason there is no path. */
  readonly length: string;
  readonly available: boolean;
}

export interface SurfaceView {
  readonly spec: SurfaceSceneSpec;
  readonly choice: SurfaceChoice;
  readonly formula: string;
  /** The formula's error: message, and the formula with a caret line under the position. */
  readonly error: {
    readonly message: string;
    readonly position: number;
    readonly caret: string;
  } | null;
  readonly heights: { readonly a: number | null; readonly b: number | null };
  /** null while the paths are computed (in the worker). */
  readonly rows: readonly PathRow[] | null;
  readonly failure: string | null;
}

export function surfaceView(
  scene: Scene,
  paths: SurfacePathsOutcome | null = cachedSurfacePaths(scene.surface ?? DEFAULT_SURFACE),
): SurfaceView {
  const spec = scene.surface ?? DEFAULT_SURFACE;
  const surface = surfaceOf(spec.surface);
  const formula = spec.surface.kind === 'expression' ? spec.surface.text : '';
  const error = surface.ok
    ? null
    : {
        message: `${surface.error.message} (at character ${surface.error.position + 1})`,
        position: surface.error.position,
        caret: `${formula}\n${' '.repeat(surface.error.position)}^`,
      };
  const height = (p: readonly [number, number]) => {
    if (!surface.ok) return null;
    const y = surface.surface.height(p[0], p[1]);
    return Number.isFinite(y) ? y : null;
  };
  const rows =
    paths === null || !paths.ok
      ? null
      : SURFACE_PATH_KINDS.map((kind): PathRow => {
          const path = pathOf(paths.paths, kind);
          return {
            kind,
            name: SURFACE_PATH_NAMES[kind],
            color: SURFACE_PATH_COLORS[kind],
            shown: spec.paths.includes(kind),
            length: typeof path === 'string' ? path : formatValue(path.length),
            available: typeof path !== 'string',
          };
        });
  return {
    spec,
    choice: choiceOf(spec.surface),
    formula,
    error,
    heights: { a: height(spec.a), b: height(spec.b) },
    rows,
    failure: paths !== null && !paths.ok && surface.ok ? paths.message : null,
  };
}
