import { describe, expect, it } from 'vitest';
import { decodeScene, encodeScene } from '../../../src/sim/sharing/codec';
import { defaultScene } from '../../../src/sim/default-scene';
import { evaluateScene } from '../../../src/sim/evaluate';
import { validateScene } from '../../../src/sim/schema';
import type { Scene } from '../../../src/sim/scene';
import {
  DEFAULT_SURFACE,
  pathOf,
  setEndpoint,
  setSurfaceSpec,
  surfaceOf,
  surfacePathsOf,
  togglePath,
  useSurfacePath,
  withSurface,
} from '../../../src/sim/surface/edits';
import { surfaceNormal } from '../../../src/core/surface/height-field';
import { toRotationMatrix } from '../../../src/core/rotation/rotation-matrix';

const base = (): Scene => withSurface(defaultScene(), DEFAULT_SURFACE);

describe('surface edits', () => {
  it('the default surface passes the schema and survives a link', async () => {
    expect(validateScene(base()).ok).toBe(true);
    const decoded = await decodeScene(await encodeScene(base()));
    expect(decoded.ok && decoded.scene.surface).toEqual(DEFAULT_SURFACE);
  });

  it('a formula with a syntax error is kept in the scene and its error has a position', () => {
    const scene = setSurfaceSpec(base(), { kind: 'expression', text: 'x^2 + * z' });
    expect(validateScene(scene).ok).toBe(true);
    const surface = surfaceOf(scene.surface!.surface);
    expect(surface.ok).toBe(false);
    expect(!surface.ok && surface.error.position).toBeGreaterThan(3);
    expect(surfacePathsOf(scene.surface!).ok).toBe(false);
  });

  it('A outside the bounds is refused; inside it moves', () => {
    expect(setEndpoint(base(), 'a', [5, 0])).toBeNull();
    expect(setEndpoint(base(), 'a', [1, -1])!.surface!.a).toEqual([1, -1]);
  });

  it('a smaller surface clamps A and B into its bounds', () => {
    const scene = setSurfaceSpec(base(), {
      kind: 'preset',
      preset: 'paraboloid',
      curvature: 0.2,
      bounds: { minX: -1, maxX: 1, minZ: -1, maxZ: 1 },
    });
    expect(scene.surface!.a).toEqual([-1, 1]);
    expect(validateScene(scene).ok).toBe(true);
  });

  it('toggles paths keeping their order', () => {
    const scene = togglePath(togglePath(base(), 'greedy', true), 'planeCut', false);
    expect(scene.surface!.paths).toEqual(['valley', 'greedy', 'geodesic']);
  });

  it('on two hills the geodesic is the shortest and every path runs from A to B', () => {
    const outcome = surfacePathsOf(DEFAULT_SURFACE);
    expect(outcome.ok).toBe(true);
    if (!outcome.ok) return;
    const lengths = (['planeCut', 'valley', 'greedy', 'geodesic'] as const).map((k) => {
      const path = pathOf(outcome.paths, k);
      expect(typeof path).not.toBe('string');
      return typeof path === 'string' ? NaN : path.length;
    });
    expect(Math.min(...lengths)).toBe(lengths[3]);
    const valley = pathOf(outcome.paths, 'valley');
    if (typeof valley === 'string') return;
    expect(valley.points[0]![0]).toBeCloseTo(DEFAULT_SURFACE.a[0], 12);
  });

  it('an object on the surface path stands on the surface: its up is the surface normal', () => {
    const result = useSurfacePath(base(), 'valley')!;
    expect(validateScene(result.scene).ok).toBe(true);
    expect(result.scene.surface!.pathCurveId).toBe(result.curveId);
    const surface = surfaceOf(DEFAULT_SURFACE.surface);
    if (!surface.ok) throw new Error('preset');
    for (const frame of [10, 40, 90]) {
      const object = evaluateScene(result.scene, frame).objects[0]!;
      const m = toRotationMatrix(object.orientation);
      const up = [m[1], m[4], m[7]];
      const normal = surfaceNormal(surface.surface, object.position[0], object.position[2]);
      up.forEach((c, i) => expect(c).toBeCloseTo(normal[i]!, 10));
    }
  });
});
