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
  SELECTED_HANDLE_COLOR,
} from '../../../../src/scene/curves/curve-layer';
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
});
