// Moving objects as drawn: all objects of a shape share one InstancedMesh (one draw call for a
// hundred arrows), each instance at the position and orientation evaluateScene gives.
import { afterEach, describe, expect, it } from 'vitest';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { createObject, defaultScene } from '../../../src/sim/default-scene';
import { evaluateScene } from '../../../src/sim/evaluate';
import type { Scene } from '../../../src/sim/scene';
import { createObjectLayer } from '../../../src/scene/object-layer';
import { Viewport } from '../../../src/scene/viewport';

let viewport: Viewport | null = null;
afterEach(() => {
  viewport?.dispose();
  viewport = null;
  document.body.replaceChildren();
});

function withObjects(count: number): Scene {
  const scene = defaultScene();
  const curveId = scene.curves[0]!.id;
  const objects = Array.from({ length: count }, (_, i) =>
    createObject(curveId, { id: `object-${i + 1}`, speed: { kind: 'sine' } }),
  );
  return { ...scene, objects };
}

function draw(scene: Scene, frame: number) {
  const container = document.createElement('div');
  container.style.cssText = 'width: 500px; height: 350px';
  document.body.append(container);
  viewport = new Viewport(container, { antialias: false });
  const layer = createObjectLayer();
  viewport.addLayer(layer);
  viewport.setCameraView(scene.view.camera);
  viewport.update(scene, frame, { selectedCurveId: null, selectedObjectId: null });
  viewport.render();
  return { viewport, layer };
}

describe('object layer', () => {
  it('places each arrow at its evaluated position and orientation', () => {
    const scene = withObjects(3);
    const { layer } = draw(scene, 40);
    const evaluated = evaluateScene(scene, 40);
    const mesh = layer.mesh('arrow');
    expect(mesh.count).toBe(3);
    const matrix = new Matrix4();
    const position = new Vector3();
    const rotation = new Quaternion();
    const scale = new Vector3();
    evaluated.objects.forEach((object, i) => {
      mesh.getMatrixAt(i, matrix);
      matrix.decompose(position, rotation, scale);
      expect(position.distanceTo(new Vector3(...object.position))).toBeLessThan(1e-5);
      const [w, x, y, z] = object.orientation;
      // q and −q are one rotation: compare |q₁ · q₂| with 1.
      const dot = Math.abs(rotation.w * w + rotation.x * x + rotation.y * y + rotation.z * z);
      expect(dot).toBeCloseTo(1, 5);
    });
  });

  it('draws 100 objects with the same number of draw calls as one', () => {
    const one = draw(withObjects(1), 10);
    const callsOne = one.viewport.renderer.info.render.calls;
    one.viewport.dispose();
    const hundred = draw(withObjects(100), 10);
    expect(hundred.layer.mesh('arrow').count).toBe(100);
    expect(hundred.viewport.renderer.info.render.calls).toBe(callsOne);
  });

  it('moves the objects when only the frame changes', () => {
    const scene = withObjects(1);
    const { viewport: view, layer } = draw(scene, 0);
    const at = (): Vector3 => {
      const matrix = new Matrix4();
      layer.mesh('arrow').getMatrixAt(0, matrix);
      return new Vector3().setFromMatrixPosition(matrix);
    };
    const start = at();
    view.update(scene, 60, { selectedCurveId: null, selectedObjectId: null });
    view.render();
    const middle = at();
    expect(start.distanceTo(new Vector3(...scene.curves[0]!.points[0]!))).toBeLessThan(1e-5);
    expect(middle.distanceTo(start)).toBeGreaterThan(1);
  });
});
