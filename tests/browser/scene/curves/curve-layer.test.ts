// The editor's picture of a curve: the curve as a sampled line through the curve's own points,
// the control polygon (closed for a closed curve), and one handle per point, the selected one
// highlighted.
import { afterEach, describe, expect, it } from 'vitest';
import { Color, InstancedMesh, Line, LineLoop, Matrix4, Vector3 } from 'three';
import { defaultScene } from '../../../../src/sim/default-scene';
import { curveOf } from '../../../../src/sim/build-curve';
import type { Scene } from '../../../../src/sim/scene';
import {
  createCurveLayer,
  HANDLE_COLOR,
  lineSamplesOf,
  SELECTED_HANDLE_COLOR,
} from '../../../../src/scene/curves/curve-layer';
import { createCurveSpec } from '../../../../src/sim/default-scene';
import type { Vec3 } from '../../../../src/core/vector';
import { Viewport } from '../../../../src/scene/viewport';

let viewport: Viewport | null = null;
afterEach(() => {
  viewport?.dispose();
  viewport = null;
  document.body.replaceChildren();
});

function draw(scene: Scene) {
  const container = document.createElement('div');
  container.style.cssText = 'width: 400px; height: 300px';
  document.body.append(container);
  viewport = new Viewport(container, { antialias: false });
  const layer = createCurveLayer();
  viewport.addLayer(layer);
  viewport.setCameraView(scene.view.camera);
  viewport.update(scene, 0, { selectedCurveId: null, selectedObjectId: null });
  viewport.render();
  return { viewport, layer };
}

const named = (layer: { object: { getObjectByName(name: string): unknown } }, name: string) =>
  layer.object.getObjectByName(name);

describe('curve layer', () => {
  it('draws the curve through points of the curve itself', () => {
    const scene = defaultScene();
    const spec = scene.curves[0]!;
    const { layer } = draw(scene);
    const positions = layer.linePositions(spec.id);
    const samples = layer.sampleCount(spec.id);
    expect(positions.length).toBe(samples * 3);
    expect(named(layer, `curve ${spec.id}`)).toBeDefined();
    const curve = curveOf(spec);
    for (const i of [0, Math.floor(samples / 3), samples - 1]) {
      const p = curve.point(i / (samples - 1));
      expect(new Vector3().fromArray(positions, i * 3).distanceTo(new Vector3(...p))).toBeLessThan(
        1e-5,
      );
    }
  });

  it('draws an open polygon for an open curve and a closed one for a closed curve', () => {
    const scene = defaultScene();
    const spec = scene.curves[0]!;
    const open = draw(scene);
    const polygon = named(open.layer, `control polygon ${spec.id}`) as Line;
    expect(polygon).toBeInstanceOf(Line);
    expect(polygon).not.toBeInstanceOf(LineLoop);
    expect(polygon.geometry.getAttribute('position').count).toBe(spec.points.length);
    const closed: Scene = { ...scene, curves: [{ ...spec, closed: true }] };
    open.viewport.update(closed, 0, { selectedCurveId: null, selectedObjectId: null });
    expect(named(open.layer, `control polygon ${spec.id}`)).toBeInstanceOf(LineLoop);
  });

  it('has one handle per point at the point, and highlights the selected one', () => {
    const scene = defaultScene();
    const spec = scene.curves[0]!;
    const { viewport: view, layer } = draw(scene);
    layer.setSelectedPoint(spec.id, 2);
    view.render();
    const handles = named(layer, 'handles') as InstancedMesh;
    expect(handles.count).toBe(spec.points.length);
    const matrix = new Matrix4();
    const color = new Color();
    spec.points.forEach((p, i) => {
      handles.getMatrixAt(i, matrix);
      expect(
        new Vector3().setFromMatrixPosition(matrix).distanceTo(new Vector3(...p)),
      ).toBeLessThan(1e-5);
      handles.getColorAt(i, color);
      expect(color.getHex()).toBe(i === 2 ? SELECTED_HANDLE_COLOR : HANDLE_COLOR);
    });
  });

  it('removes the lines of a deleted curve and hides polygons when the view turns them off', () => {
    const scene = defaultScene();
    const spec = scene.curves[0]!;
    const { viewport: view, layer } = draw(scene);
    view.update({ ...scene, view: { ...scene.view, controlPolygon: false } }, 0, {
      selectedCurveId: null,
      selectedObjectId: null,
    });
    expect((named(layer, `control polygon ${spec.id}`) as Line).visible).toBe(false);
    view.update({ ...scene, curves: [], objects: [] }, 0, {
      selectedCurveId: null,
      selectedObjectId: null,
    });
    expect(named(layer, `curve ${spec.id}`)).toBeUndefined();
  });

  it('draws its first frame with three shader programs: the polygon and tangent lines share the grid’s', () => {
    const scene = defaultScene();
    const hermite = createCurveSpec({ points: scene.curves[0]!.points, type: 'hermite' });
    const { viewport: view, layer } = draw({ ...scene, curves: [...scene.curves, hermite] });
    // Lines with vertex colours (grid, axes, polygons, tangent lines), the wide curve line
    // (LineMaterial), the instanced handles (MeshLambertMaterial).
    expect(view.renderer.info.programs).toHaveLength(3);
    const programOf = (object: unknown) =>
      (
        view.renderer.properties.get((object as Line).material as object) as {
          currentProgram?: unknown;
        }
      ).currentProgram;
    const gridProgram = programOf(view.grid);
    expect(gridProgram).toBeDefined();
    expect(programOf(view.axes)).toBe(gridProgram);
    expect(programOf(named(layer, `control polygon ${hermite.id}`))).toBe(gridProgram);
    expect(programOf(named(layer, 'tangent lines'))).toBe(gridProgram);
  });

  describe('one Bézier of high degree (one segment, 48·⌈√degree⌉ samples)', () => {
    /** Control points of the three test shapes, n of them, extent about 4. */
    const shapes = (n: number): Record<string, Vec3[]> => {
      let seed = 1;
      const random = (): number => {
        seed = (seed * 16807) % 2147483647;
        return seed / 2147483647;
      };
      const range = Array.from({ length: n }, (_, i) => i);
      return {
        zigzag: range.map((i) => [(i / (n - 1)) * 4, i % 2 ? 1 : -1, 0]),
        spiral: range.map((i) => [Math.cos(i * 1.3) * 2, i / n, Math.sin(i * 1.3) * 2]),
        random: range.map(() => [random() * 4 - 2, random() * 4 - 2, random() * 4 - 2]),
      };
    };
    const extentOf = (points: readonly Vec3[]): number => {
      let extent = 0;
      for (const p of points)
        for (const q of points)
          extent = Math.max(extent, Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
      return extent;
    };
    /** Largest distance from the curve (40 points per drawn segment) to the drawn polyline. */
    const chordError = (curve: { point(u: number): Vec3 }, line: Float32Array): number => {
      const segments = line.length / 3 - 1;
      let worst = 0;
      for (let i = 0; i < segments; i++) {
        const a = new Vector3().fromArray(line, i * 3);
        const b = new Vector3().fromArray(line, i * 3 + 3);
        const ab = b.clone().sub(a);
        for (let k = 1; k < 40; k++) {
          const p = new Vector3(...curve.point((i + k / 40) / segments));
          const t = Math.min(
            1,
            Math.max(0, p.clone().sub(a).dot(ab) / Math.max(ab.lengthSq(), 1e-300)),
          );
          worst = Math.max(worst, p.distanceTo(a.clone().addScaledVector(ab, t)));
        }
      }
      return worst;
    };

    it('draws 48·⌈√degree⌉ samples: 336 for degree 40 (was 48 per point, 1,920)', () => {
      const single = (n: number, closed = false) =>
        createCurveSpec({
          points: shapes(n).spiral,
          type: 'bezier',
          closed,
          bezier: { mode: 'single' },
        });
      expect(lineSamplesOf(single(41))).toBe(48 * 7);
      expect(lineSamplesOf(single(4))).toBe(48 * 2);
      expect(lineSamplesOf(single(2))).toBe(48);
      expect(lineSamplesOf(single(40, true))).toBe(48 * 7); // closed: degree n
      // A piecewise cubic keeps 48 per segment.
      const piecewise = createCurveSpec({
        points: shapes(41).spiral,
        type: 'bezier',
        bezier: { mode: 'piecewise-cubic' },
      });
      expect(lineSamplesOf(piecewise)).toBe(48 * 40);
      const scene = defaultScene();
      const spec = single(41);
      const { layer } = draw({ ...scene, curves: [spec], objects: [] });
      expect(layer.sampleCount(spec.id)).toBe(48 * 7 + 1);
    });

    for (const n of [8, 16, 41]) {
      it(`follows a ${n}-point Bézier within 1/1,000 of its extent`, () => {
        const scene = defaultScene();
        for (const [name, points] of Object.entries(shapes(n))) {
          const spec = createCurveSpec({ points, type: 'bezier', bezier: { mode: 'single' } });
          const { layer } = draw({ ...scene, curves: [spec], objects: [] });
          const error = chordError(curveOf(spec), layer.linePositions(spec.id));
          expect(error / extentOf(points), name).toBeLessThan(1e-3);
          viewport?.dispose();
          viewport = null;
        }
      });
    }
  });
});
