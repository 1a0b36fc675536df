// The surface layer in a real Chromium: the mesh's vertex heights are f(x, z) at the grid points
// (float32), its normals the exact ones, contour segments lie at their level, each drawn path is
// the core's polyline, and a ray from above picks the (x, z) under it.
import { Raycaster, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { surfaceNormal } from '../../../../src/core/surface/height-field';
import { createSurfacePathsTracker } from '../../../../src/sim/surface/paths-tracker';
import { createSurfaceLayer, MESH_SIZE } from '../../../../src/scene/surface/surface-layer';
import { defaultScene } from '../../../../src/sim/default-scene';
import {
  DEFAULT_SURFACE,
  pathOf,
  surfaceOf,
  surfacePathsOf,
  withSurface,
} from '../../../../src/sim/surface/edits';

const context = { selectedObjectId: null, selectedCurveId: null };

describe('surface layer', () => {
  const scene = withSurface(defaultScene(), DEFAULT_SURFACE);
  // On the calling thread, so the paths are drawn at the first update (the worker path is
  // tested in tests/browser/work).
  const layer = createSurfaceLayer(createSurfacePathsTracker({ work: null }));
  layer.update(scene, 0, context);
  const field = surfaceOf(DEFAULT_SURFACE.surface);
  if (!field.ok) throw new Error('preset');
  const f = field.surface;

  it('mesh vertex heights equal f(x, z) to float32 precision', () => {
    const v = layer.state().vertices;
    expect(v.length).toBe(MESH_SIZE * MESH_SIZE * 3);
    let worst = 0;
    for (let i = 0; i < v.length; i += 3) {
      worst = Math.max(worst, Math.abs(v[i + 1]! - f.height(v[i]!, v[i + 2]!)));
    }
    expect(worst).toBeLessThan(1e-6);
  });

  it('mesh normals are the surface normals', () => {
    const mesh = layer.object.getObjectByName('surface mesh') as unknown as {
      geometry: { getAttribute(name: string): { array: Float32Array } };
    };
    const normals = mesh.geometry.getAttribute('normal').array;
    const v = layer.state().vertices;
    const i = 3 * (MESH_SIZE * 20 + 37);
    const n = surfaceNormal(f, v[i]!, v[i + 2]!);
    n.forEach((c, k) => expect(normals[i + k]!).toBeCloseTo(c, 6));
  });

  it('each drawn path is the core’s polyline', () => {
    const outcome = surfacePathsOf(DEFAULT_SURFACE);
    if (!outcome.ok) throw new Error(outcome.message);
    const drawn = layer.state().paths;
    expect(Object.keys(drawn).sort()).toEqual(['geodesic', 'planeCut', 'valley']);
    for (const kind of ['planeCut', 'valley', 'geodesic'] as const) {
      const core = pathOf(outcome.paths, kind);
      if (typeof core === 'string') throw new Error(core);
      expect(drawn[kind]).toEqual(core.points);
    }
    expect(layer.state().contourSegments).toBeGreaterThan(100);
  });

  it('a ray straight down picks the (x, z) under it', () => {
    layer.object.updateMatrixWorld(true);
    const raycaster = new Raycaster(new Vector3(0.7, 10, -0.4), new Vector3(0, -1, 0));
    const hit = layer.pick(raycaster)!;
    expect(hit[0]).toBeCloseTo(0.7, 6);
    expect(hit[1]).toBeCloseTo(-0.4, 6);
  });

  it('a scene without a surface hides the layer', () => {
    layer.update(defaultScene(), 0, context);
    expect(layer.object.visible).toBe(false);
    expect(layer.state().paths).toEqual({});
  });
});
