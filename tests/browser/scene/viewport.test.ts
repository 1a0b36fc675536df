// The viewport: renders on demand, counts its frames, and keeps the exact camera it was given
// (a link must reopen bit for bit the view it was made with).
import { afterEach, describe, expect, it } from 'vitest';
import { defaultScene } from '../../../src/sim/default-scene';
import { isSoftwareRenderer, Viewport } from '../../../src/scene/viewport';

let viewport: Viewport | null = null;
afterEach(() => {
  viewport?.dispose();
  viewport = null;
  document.body.replaceChildren();
});

function create(): Viewport {
  const container = document.createElement('div');
  container.style.cssText = 'width: 320px; height: 240px';
  document.body.append(container);
  viewport = new Viewport(container);
  return viewport;
}

describe('viewport', () => {
  it('keeps the camera it is given exactly (regression: the orbit round trip moved it by an ulp)', () => {
    const view = create();
    const camera = { position: [0, 7.5, 9], target: [0.1, 0, -0.3] } as const;
    view.setCameraView(camera);
    view.render();
    expect(view.cameraView()).toEqual(camera);
  });

  it('draws only when something changed, and counts the frames it drew', () => {
    const view = create();
    view.renderIfNeeded();
    const frames = view.frames;
    expect(view.renderIfNeeded()).toBe(false);
    expect(view.frames).toBe(frames);
    view.update(defaultScene(), 0, { selectedCurveId: null, selectedObjectId: null });
    expect(view.renderIfNeeded()).toBe(true);
    expect(view.frames).toBe(frames + 1);
  });

  it('shows the grid and axes as the scene says', () => {
    const view = create();
    const scene = defaultScene();
    view.update({ ...scene, view: { ...scene.view, grid: false, axes: true } }, 0, {
      selectedCurveId: null,
      selectedObjectId: null,
    });
    expect(view.grid.visible).toBe(false);
    expect(view.axes.visible).toBe(true);
  });

  it('on a software rasterizer the page creates one WebGL context, not a multisampled one first', () => {
    const getContext = HTMLCanvasElement.prototype.getContext;
    let contexts = 0;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, ...args: never[]) {
      if (String(args[0]).startsWith('webgl')) contexts += 1;
      return (getContext as (...a: never[]) => RenderingContext | null).apply(this, args);
    } as typeof getContext;
    try {
      const view = create();
      expect(contexts).toBe(isSoftwareRenderer(view.renderer) ? 1 : 2);
    } finally {
      HTMLCanvasElement.prototype.getContext = getContext;
    }
  });

  it('sizes the drawing buffer once, at the first resize or draw, to the container', () => {
    const view = create();
    const ratio = view.renderer.getPixelRatio();
    view.render();
    expect(view.canvas.width).toBe(Math.floor(320 * ratio));
    expect(view.canvas.height).toBe(Math.floor(240 * ratio));
    const before = view.frames;
    view.resize(); // same size: nothing to do, no new draw requested
    expect(view.renderIfNeeded()).toBe(false);
    expect(view.frames).toBe(before);
  });

  it('renders without multisampling on a software rasterizer', () => {
    const view = create();
    const attributes = view.renderer.getContext().getContextAttributes();
    if (isSoftwareRenderer(view.renderer)) expect(attributes?.antialias).toBe(false);
    else expect(attributes?.antialias).toBe(true);
  });
});
