// The lecture's first picture as drawn: each bead set is one InstancedMesh with one instance per
// bead, at the positions the sim evaluates, drawn with one draw call however many beads there are.
import { afterEach, describe, expect, it } from 'vitest';
import { Matrix4, Vector3 } from 'three';
import { defaultScene } from '../../../../src/sim/default-scene';
import { beadsOfCurve } from '../../../../src/sim/evaluate';
import type { Scene } from '../../../../src/sim/scene';
import { createBeadLayer } from '../../../../src/scene/arc-length/bead-layer';
import { Viewport } from '../../../../src/scene/viewport';

let viewport: Viewport | null = null;
afterEach(() => {
  viewport?.dispose();
  viewport = null;
  document.body.replaceChildren();
});

function setUp(scene: Scene) {
  const container = document.createElement('div');
  container.style.cssText = 'width: 600px; height: 400px';
  document.body.append(container);
  viewport = new Viewport(container, { antialias: false });
  const layer = createBeadLayer();
  viewport.addLayer(layer);
  viewport.setCameraView(scene.view.camera);
  viewport.update(scene, 0, { selectedCurveId: null, selectedObjectId: null });
  viewport.render();
  return { viewport, layer };
}

const withBeads = (scene: Scene, count: number): Scene => ({
  ...scene,
  view: { ...scene.view, beads: { ...scene.view.beads, count } },
});

describe('bead layer', () => {
  it('has one instance per bead at the evaluated equal-Δu and equal-Δs positions', () => {
    const scene = defaultScene();
    const { layer } = setUp(scene);
    const expected = beadsOfCurve(scene.curves[0]!, scene.view.beads.count);
    for (const set of ['equalU', 'equalS'] as const) {
      const mesh = layer.mesh(set);
      expect(mesh.count).toBe(scene.view.beads.count);
      const matrix = new Matrix4();
      const position = new Vector3();
      expected[set].forEach((p, i) => {
        mesh.getMatrixAt(i, matrix);
        position.setFromMatrixPosition(matrix);
        // Instance matrices are float32.
        expect(position.distanceTo(new Vector3(...p))).toBeLessThan(1e-5);
      });
      expect(layer.positions(set)).toEqual(expected[set]);
    }
  });

  it('draws each set with one draw call, for 20 beads as for 1000', () => {
    const small = setUp(withBeads(defaultScene(), 20));
    const callsSmall = small.viewport.renderer.info.render.calls;
    small.viewport.dispose();
    const large = setUp(withBeads(defaultScene(), 1000));
    expect(large.layer.mesh('equalS').count).toBe(1000);
    expect(large.viewport.renderer.info.render.calls).toBe(callsSmall);
  });

  it('puts the bead colour on the canvas where an equal-Δs bead is', () => {
    const scene = defaultScene();
    const { viewport: view, layer } = setUp(scene);
    // A bead away from the ends, where the two sets do not overlap.
    const bead = layer.positions('equalS')[7]!;
    const projected = new Vector3(...bead).project(view.camera);
    const gl = view.renderer.getContext();
    const x = Math.round(((projected.x + 1) / 2) * gl.drawingBufferWidth);
    const y = Math.round(((projected.y + 1) / 2) * gl.drawingBufferHeight);
    view.render();
    const pixel = new Uint8Array(4);
    gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    // EQUAL_S_COLOR is blue; lit, so not the exact colour, but clearly blue, not the grey background.
    expect(pixel[2]!).toBeGreaterThan(pixel[0]! + 60);
  });

  it('shows no beads for a set the scene turns off, and none on a curve of one point', () => {
    const scene = defaultScene();
    const off: Scene = {
      ...scene,
      view: { ...scene.view, beads: { ...scene.view.beads, equalU: false } },
    };
    const { layer } = setUp(off);
    expect(layer.mesh('equalU').count).toBe(0);
    expect(layer.mesh('equalS').count).toBe(scene.view.beads.count);
    const single: Scene = {
      ...scene,
      curves: [{ ...scene.curves[0]!, points: [scene.curves[0]!.points[0]!] }],
    };
    viewport?.dispose();
    const again = setUp(single);
    expect(again.layer.mesh('equalS').count).toBe(0);
  });
});
