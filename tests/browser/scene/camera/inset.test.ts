// The camera-view inset in Chromium: with an inset source the viewport draws a second picture in
// the bottom-right corner by scissor; a pixel of an object in front of the scene camera has its
// colour there, and without a source the corner is background.
import { afterEach, describe, expect, it } from 'vitest';
import { BoxGeometry, Mesh, MeshBasicMaterial } from 'three';
import { cameraFrame, cameraOrientation } from '../../../../src/core/camera';
import { insetRectangle, Viewport } from '../../../../src/scene/viewport';
import { createCameraLayer } from '../../../../src/scene/camera/camera-layer';
import { sampleScenes } from '../../../../src/sim/default-scene';

let viewport: Viewport | null = null;
afterEach(() => {
  viewport?.dispose();
  viewport = null;
  document.body.replaceChildren();
});

function create(): Viewport {
  const container = document.createElement('div');
  container.style.cssText = 'width: 400px; height: 300px';
  document.body.append(container);
  viewport = new Viewport(container, { antialias: false });
  return viewport;
}

function pixelAt(view: Viewport, x: number, y: number): number[] {
  const gl = view.renderer.getContext();
  const out = new Uint8Array(4);
  gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return [...out];
}

describe('camera inset', () => {
  it('draws the scene camera view in the corner: the box in front of it is red there', () => {
    const view = create();
    const box = new Mesh(new BoxGeometry(1, 1, 1), new MeshBasicMaterial({ color: 0xff0000 }));
    box.position.set(0, 0, -50); // behind the orbit camera's view, in front of the scene camera
    view.root.add(box);
    view.setCameraView({ position: [0, 0, 5], target: [0, 0, 10] });
    const frame = cameraFrame([0, 0, -45], [0, 0, -50]).frame;
    view.setInsetSource(() => ({
      position: frame.position,
      orientation: cameraOrientation(frame),
      fovDegrees: 50,
      placement: 'inset',
    }));
    view.render();
    const gl = view.renderer.getContext();
    const rect = insetRectangle(gl.drawingBufferWidth, gl.drawingBufferHeight);
    expect(view.lastInset).toEqual(rect);
    const centre = pixelAt(view, rect.x + rect.width / 2, rect.y + rect.height / 2);
    expect(centre.slice(0, 3)).toEqual([255, 0, 0]);
    // Outside the inset the orbit view looks away from the box: background.
    const outside = pixelAt(view, 10, gl.drawingBufferHeight - 10);
    expect(outside[0]).not.toBe(255);
    view.setInsetSource(null);
    view.render();
    expect(view.lastInset).toBeNull();
    expect(
      pixelAt(view, rect.x + rect.width / 2, rect.y + rect.height / 2).slice(0, 3),
    ).not.toEqual([255, 0, 0]);
  });

  it("the camera layer's frustum apex is the core camera position and its view line ends at the COI", () => {
    const scene = sampleScenes.find((s) => s.id === 'arena-camera')!.scene;
    const layer = createCameraLayer();
    layer.update(scene, 15, { selectedCurveId: null, selectedObjectId: null });
    const [camera] = layer.cameras();
    const position = layer.lines.geometry.getAttribute('position');
    expect(
      [position.getX(0), position.getY(0), position.getZ(0)].map((x) => Math.fround(x)),
    ).toEqual(camera!.position.map((x) => Math.fround(x)));
    // Segment 10 is the view line (points 20, 21): it ends at the fixed COI, the origin.
    expect([position.getX(21), position.getY(21), position.getZ(21)]).toEqual([0, 0, 0]);
    expect(layer.shown()!.id).toBe('camera-1');
    layer.dispose();
  });
});
