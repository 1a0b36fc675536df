// The Hermite curve's tangents as the editor shows them: a line from each point to a tangent
// handle at P + T/3, the Bézier-equivalent control point, drawn instanced like the point handles
// but smaller and in another colour; the drawn curve follows when a tangent changes.
import { afterEach, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  Color,
  CubicBezierCurve3,
  InstancedMesh,
  LineSegments,
  Matrix4,
  Vector3,
  type BufferGeometry,
} from 'three';
import { catmullRomTangents } from '../../../../src/core/curves/catmull-rom';
import { createBezier } from '../../../../src/core/curves/bezier';
import { createHermiteSegment } from '../../../../src/core/curves/hermite';
import { hermiteTangentsOf } from '../../../../src/core/curves/spline';
import type { Vec3 } from '../../../../src/core/vector';
import { defaultScene } from '../../../../src/sim/default-scene';
import type { Scene } from '../../../../src/sim/scene';
import {
  createCurveLayer,
  HANDLE_COLOR,
  SELECTED_TANGENT_COLOR,
  TANGENT_COLOR,
  tangentHandle,
  tangentHandlesOf,
} from '../../../../src/scene/curves/curve-layer';
import { Viewport } from '../../../../src/scene/viewport';
import { setTangent } from '../../../../src/sim/curves/edits';

let viewport: Viewport | null = null;
afterEach(() => {
  viewport?.dispose();
  viewport = null;
  document.body.replaceChildren();
});

const context = { selectedCurveId: null, selectedObjectId: null };

function draw(scene: Scene) {
  const container = document.createElement('div');
  container.style.cssText = 'width: 400px; height: 300px';
  document.body.append(container);
  viewport = new Viewport(container, { antialias: false });
  const layer = createCurveLayer();
  viewport.addLayer(layer);
  viewport.setCameraView(scene.view.camera);
  viewport.update(scene, 0, context);
  viewport.render();
  return { viewport, layer };
}

/** The default scene with its curve as a Hermite curve, tangents derived (an empty list). */
function hermiteScene(): Scene {
  const scene = defaultScene();
  return { ...scene, curves: [{ ...scene.curves[0]!, type: 'hermite', tangents: [] }] };
}

const positionOf = (mesh: InstancedMesh, i: number): Vector3 => {
  const matrix = new Matrix4();
  mesh.getMatrixAt(i, matrix);
  return new Vector3().setFromMatrixPosition(matrix);
};
const scaleOf = (mesh: InstancedMesh, i: number): number => {
  const matrix = new Matrix4();
  mesh.getMatrixAt(i, matrix);
  return new Vector3().setFromMatrixScale(matrix).x;
};
const near = (a: Vector3, b: Vec3): number => a.distanceTo(new Vector3(...b));

describe('the Hermite tangent handle is the Bézier control point', () => {
  it('makes the Hermite segment equal the Bézier P0, P0 + T0/3, P1 − T1/3, P1 (three.js peer)', () => {
    const coordinate = fc.double({ min: -10, max: 10, noNaN: true });
    const vector = fc.tuple(coordinate, coordinate, coordinate);
    fc.assert(
      fc.property(vector, vector, vector, vector, (p0, p1, t0, t1) => {
        const hermite = createHermiteSegment(p0, p1, t0, t1);
        const b1 = tangentHandle(p0, t0);
        const b2: Vec3 = [p1[0] - t1[0] / 3, p1[1] - t1[1] / 3, p1[2] - t1[2] / 3];
        const bezier = createBezier([p0, b1, b2, p1]);
        const three = new CubicBezierCurve3(
          new Vector3(...p0),
          new Vector3(...b1),
          new Vector3(...b2),
          new Vector3(...p1),
        );
        for (const u of [0, 0.125, 1 / 3, 0.5, 0.8, 1]) {
          const h = hermite.point(u);
          const scale = 1 + Math.max(...h.map(Math.abs));
          expect(near(three.getPoint(u), h)).toBeLessThan(1e-12 * scale);
          bezier
            .point(u)
            .forEach((c, k) => expect(Math.abs(c - h[k]!)).toBeLessThan(1e-12 * scale));
        }
      }),
      { numRuns: 200 },
    );
  });

  it('puts the handles at the tangents the curve is drawn with: given ones, derived for the rest', () => {
    const spec = { ...hermiteScene().curves[0]!, closed: true };
    const derived = catmullRomTangents(spec.points, true, spec.catmullRom.tension);
    const partial = { ...spec, tangents: [[3, 0, 0] as Vec3] };
    const expected = spec.points.map((p, i) => tangentHandle(p, i === 0 ? [3, 0, 0] : derived[i]!));
    expect(hermiteTangentsOf(partial)).toEqual([[3, 0, 0], ...derived.slice(1)]);
    expect(tangentHandlesOf(partial)).toEqual(expected);
    // Extra tangents (more than points) are ignored, as createSpline ignores them.
    const extra = { ...spec, tangents: [...derived, [9, 9, 9] as Vec3] };
    expect(hermiteTangentsOf(extra)).toEqual(derived);
  });

  it('has no tangent handles for another family or a single point', () => {
    const scene = defaultScene();
    const spec = scene.curves[0]!;
    expect(tangentHandlesOf(spec)).toEqual([]);
    expect(tangentHandlesOf({ ...spec, type: 'hermite', points: [[1, 2, 3]] })).toEqual([]);
  });
});

describe('tangent handles in the curve layer', () => {
  it('draws one tangent handle per point at P + T/3 of the derived tangents, smaller and in another colour', () => {
    const scene = hermiteScene();
    const spec = scene.curves[0]!;
    const { layer } = draw(scene);
    const tips = layer.object.getObjectByName('tangent handles') as InstancedMesh;
    const points = layer.object.getObjectByName('handles') as InstancedMesh;
    expect(tips).toBeInstanceOf(InstancedMesh);
    expect(tips.count).toBe(spec.points.length);
    const derived = catmullRomTangents(spec.points, false, spec.catmullRom.tension);
    const color = new Color();
    spec.points.forEach((p, i) => {
      const t = derived[i]!;
      expect(
        near(positionOf(tips, i), [p[0] + t[0] / 3, p[1] + t[1] / 3, p[2] + t[2] / 3]),
      ).toBeLessThan(1e-5);
      tips.getColorAt(i, color);
      expect(color.getHex()).toBe(TANGENT_COLOR);
      expect(scaleOf(tips, i)).toBeLessThan(scaleOf(points, i));
      expect(layer.tangentHandleAt(i)).toEqual({ curveId: spec.id, pointIndex: i });
    });
    expect(TANGENT_COLOR).not.toBe(HANDLE_COLOR);
    expect(layer.tangentHandleAt(spec.points.length)).toBeNull();
  });

  it('draws a line from each point to its tangent handle', () => {
    const scene = setTangent(hermiteScene(), 'curve-1', 1, [3, 0, -1.5]);
    const spec = scene.curves[0]!;
    const { layer } = draw(scene);
    const lines = layer.object.getObjectByName('tangent lines') as LineSegments;
    expect(lines).toBeInstanceOf(LineSegments);
    expect(lines.visible).toBe(true);
    const position = (lines.geometry as BufferGeometry).getAttribute('position');
    expect(position.count).toBe(spec.points.length * 2);
    spec.points.forEach((p, i) => {
      const start = new Vector3().fromBufferAttribute(position, 2 * i);
      const end = new Vector3().fromBufferAttribute(position, 2 * i + 1);
      expect(near(start, p)).toBeLessThan(1e-5);
      expect(near(end, tangentHandle(p, spec.tangents[i]!))).toBeLessThan(1e-5);
    });
    const end = new Vector3().fromBufferAttribute(position, 3);
    expect(
      near(end, [spec.points[1]![0] + 1, spec.points[1]![1], spec.points[1]![2] - 0.5]),
    ).toBeLessThan(1e-5);
  });

  it('moves the handle and the drawn curve when a tangent changes, and highlights the selected point’s', () => {
    const scene = hermiteScene();
    const spec = scene.curves[0]!;
    const { viewport: view, layer } = draw(scene);
    const before = layer.linePositions(spec.id).slice();
    const edited = setTangent(scene, spec.id, 2, [0, 6, 0]);
    view.update(edited, 0, context);
    layer.setSelectedPoint(spec.id, 2);
    view.render();
    const tips = layer.object.getObjectByName('tangent handles') as InstancedMesh;
    const p = spec.points[2]!;
    expect(near(positionOf(tips, 2), [p[0], p[1] + 2, p[2]])).toBeLessThan(1e-5);
    const color = new Color();
    tips.getColorAt(2, color);
    expect(color.getHex()).toBe(SELECTED_TANGENT_COLOR);
    tips.getColorAt(1, color);
    expect(color.getHex()).toBe(TANGENT_COLOR);
    const after = layer.linePositions(spec.id);
    expect(after.length).toBe(before.length);
    let largest = 0;
    for (let i = 0; i < after.length; i += 1)
      largest = Math.max(largest, Math.abs(after[i]! - before[i]!));
    expect(largest).toBeGreaterThan(0.1);
    // The curve still passes through its points: the ends of the line are the end points.
    expect(Array.from(after.slice(0, 3))).toEqual(Array.from(before.slice(0, 3)));
  });

  it('removes the tangent handles and lines when the curve stops being a Hermite curve', () => {
    const scene = hermiteScene();
    const { viewport: view, layer } = draw(scene);
    const catmullRom: Scene = { ...scene, curves: [{ ...scene.curves[0]!, type: 'catmull-rom' }] };
    view.update(catmullRom, 0, context);
    view.render();
    expect((layer.object.getObjectByName('tangent handles') as InstancedMesh).count).toBe(0);
    expect((layer.object.getObjectByName('tangent lines') as LineSegments).visible).toBe(false);
  });

  it('grows the instanced tangent handles past their first capacity, still one draw call', () => {
    const scene = hermiteScene();
    const points: Vec3[] = Array.from({ length: 40 }, (_, i) => [i * 0.25, Math.sin(i), 0]);
    const many: Scene = { ...scene, curves: [{ ...scene.curves[0]!, points }] };
    const { layer } = draw(many);
    const meshes = layer.object.children.filter((c) => c.name === 'tangent handles');
    expect(meshes).toHaveLength(1);
    const tips = meshes[0] as InstancedMesh;
    expect(tips.count).toBe(40);
    const expected = tangentHandlesOf(many.curves[0]!);
    expected.forEach((tip, i) => expect(near(positionOf(tips, i), tip)).toBeLessThan(1e-5));
  });
});
