/**
 * The surface a scene starts from: a leaf module (no import of default-scene.ts), so the sample
 * scenes can use it while default-scene.ts is being built.
 */
import { TWO_HILLS } from '../../core/surface/presets';
import type { Scene, SurfaceSceneSpec } from '../scene';

/** Two hills with A and B on either side of the valley between them (the example). */
export const DEFAULT_SURFACE: SurfaceSceneSpec = {
  surface: { kind: 'preset', ...TWO_HILLS },
  a: [-2.2, 1.5],
  b: [2.2, -1.5],
  paths: ['planeCut', 'valley', 'geodesic'],
  pathCurveId: null,
};

export const withSurface = (scene: Scene, surface: SurfaceSceneSpec | null): Scene => ({
  ...scene,
  surface,
});
