// The motion-trail layer in Chromium: one dot per frame where the object is, one draw call.
import { describe, expect, it } from 'vitest';
import { Color, PerspectiveCamera, Scene as ThreeScene, Vector3, WebGLRenderer } from 'three';
import { distance } from '../../../../src/core/vector';
import { createCurveSpec, createObject, createScene } from '../../../../src/sim/default-scene';
import { evaluateObject } from '../../../../src/sim/evaluate';
import type { Scene, SpeedSpec } from '../../../../src/sim/scene';
import {
  createTrailLayer,
  MAX_TRAIL_DOTS,
  TRAIL_SHADE,
} from '../../../../src/scene/speed/trail-layer';

const context = { selectedObjectId: null, selectedCurveId: null };

function sceneWith(speed: SpeedSpec, frames = 60, trail = true): Scene {
  const curve = createCurveSpec({
    points: [
      [-3, 0, 0],
      [-1, 0, 1],
      [1, 0, -1],
      [3, 0, 0],
    ],
  });
  return createScene({
    curves: [curve],
    objects: [createObject(curve.id, { speed, trail })],
    timeline: { frames, fps: 30, loop: false, frame: 0 },
  });
}

const gaps = (dots: readonly (readonly [number, number, number])[]) =>
  dots.slice(1).map((p, i) => distance(dots[i]!, p));

describe('the motion trail', () => {
  it('puts dot f exactly where the object is at frame f', () => {
    const scene = sceneWith({ kind: 'parabolic', t1: 0.25, t2: 0.75 });
    const layer = createTrailLayer();
    layer.update(scene, 0, context);
    const object = scene.objects[0]!;
    const dots = layer.dots(object.id);
    expect(dots).toHaveLength(61);
    for (const f of [0, 7, 30, 59, 60]) {
      expect(dots[f]).toEqual(evaluateObject(scene, object, f).position);
    }
    layer.dispose();
  });

  it('clusters dots where the object is slow and spreads them where it is fast', () => {
    const layer = createTrailLayer();
    const scene = sceneWith({ kind: 'parabolic', t1: 0.25, t2: 0.75 });
    layer.update(scene, 0, context);
    const spacing = gaps(layer.dots(scene.objects[0]!.id));
    // Accelerating from rest: the first gap is much smaller than a cruise gap.
    expect(spacing[0]!).toBeLessThan(spacing[30]! / 10);
    expect(spacing[59]!).toBeLessThan(spacing[30]! / 10);
    layer.dispose();
  });

  it('respreads the dots when t₁ changes', () => {
    const layer = createTrailLayer();
    const before = sceneWith({ kind: 'parabolic', t1: 0.25, t2: 0.75 });
    layer.update(before, 0, context);
    const id = before.objects[0]!.id;
    const old = layer.dots(id);
    const after: Scene = {
      ...before,
      objects: [{ ...before.objects[0]!, speed: { kind: 'parabolic', t1: 0.5, t2: 0.75 } }],
    };
    layer.update(after, 0, context);
    const dots = layer.dots(id);
    expect(dots[15]).not.toEqual(old[15]);
    expect(dots[15]).toEqual(evaluateObject(after, after.objects[0]!, 15).position);
    // Longer acceleration: at frame 15 the object is not as far along.
    expect(distance(dots[0]!, dots[15]!)).toBeLessThan(distance(old[0]!, old[15]!));
    layer.dispose();
  });

  it('draws nothing for objects without a trail', () => {
    const layer = createTrailLayer();
    const scene = sceneWith({ kind: 'constant' }, 60, false);
    layer.update(scene, 0, context);
    expect(layer.dots(scene.objects[0]!.id)).toEqual([]);
    layer.beforeRender(new PerspectiveCamera(), new Vector3());
    expect(layer.mesh.count).toBe(0);
    layer.dispose();
  });

  it('thins a very long timeline to the cap with one stride for all', () => {
    const layer = createTrailLayer();
    const scene = sceneWith({ kind: 'constant' }, 100_000);
    layer.update(scene, 0, context);
    expect(layer.stride).toBe(Math.ceil(100_001 / MAX_TRAIL_DOTS));
    expect(layer.dots(scene.objects[0]!.id).length).toBeLessThanOrEqual(MAX_TRAIL_DOTS);
    layer.dispose();
  });

  it('renders every dot in one draw call, in a dark shade of the object’s colour', () => {
    const canvas = document.createElement('canvas');
    canvas.width = 200;
    canvas.height = 200;
    const renderer = new WebGLRenderer({ canvas, preserveDrawingBuffer: true });
    const three = new ThreeScene();
    const camera = new PerspectiveCamera(50, 1, 0.1, 100);
    camera.position.set(0, 10, 0.001);
    camera.lookAt(0, 0, 0);
    const layer = createTrailLayer();
    const scene = sceneWith({ kind: 'constant' });
    layer.update(scene, 30, context);
    layer.beforeRender(camera, new Vector3());
    three.add(layer.object);
    renderer.render(three, camera);
    expect(renderer.info.render.calls).toBe(1);
    expect(layer.mesh.count).toBe(61);
    // The dot at the middle of the straight-ish path: read the pixel where it projects.
    const p = new Vector3(...layer.dots(scene.objects[0]!.id)[30]!).project(camera);
    const x = Math.round(((p.x + 1) / 2) * 200);
    const y = Math.round(((p.y + 1) / 2) * 200);
    const gl = renderer.getContext();
    const pixel = new Uint8Array(4);
    gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    // A darker shade of the object's colour (in linear light, as three.js works).
    const expected = new Color(scene.objects[0]!.color).multiplyScalar(TRAIL_SHADE).getHexString();
    const [r, g, b] = [0, 2, 4].map((i) => parseInt(expected.slice(i, i + 2), 16));
    // Colours go through the sRGB output transform; allow a small difference.
    expect(Math.abs(pixel[0]! - r!)).toBeLessThan(12);
    expect(Math.abs(pixel[1]! - g!)).toBeLessThan(12);
    expect(Math.abs(pixel[2]! - b!)).toBeLessThan(12);
    layer.dispose();
    renderer.dispose();
  });
});
