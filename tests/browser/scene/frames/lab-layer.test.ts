// The frame lab layer in Chromium: its ribbon vertices are P ± (w/2)·N of the core's frames (plus
// the lane shift), its red markers sit at the core's flip positions, and it is four draw calls.
import { describe, expect, it } from 'vitest';
import { createFrameTrack } from '../../../../src/core/frames';
import { pointAt } from '../../../../src/core/frames/samples';
import { parametrizationOf } from '../../../../src/sim/build-curve';
import { sampleScenes } from '../../../../src/sim/default-scene';
import { createFrameLabLayer } from '../../../../src/scene/frames/lab-layer';

const sample = (id: string) => sampleScenes.find((s) => s.id === id)!.scene;
const CONTEXT = { selectedCurveId: null, selectedObjectId: null };

describe('frame lab layer', () => {
  it('ribbon vertices equal the core frames (float32), each method in its lane', () => {
    const scene = sample('knot-seam');
    const layer = createFrameLabLayer();
    layer.update(scene, 0, CONTEXT);
    const curve = scene.curves[0]!;
    const path = parametrizationOf(curve);
    scene.frameLab!.methods.forEach((method, lane) => {
      const frames = createFrameTrack(path, { method, steps: 96, closed: true }).frames;
      const drawn = layer.ribbonVertices(method);
      expect(drawn.length).toBe(frames.length * 2);
      frames.forEach((f, i) => {
        for (const [k, side] of [
          [0, -0.5],
          [1, 0.5],
        ] as const) {
          const v = drawn[2 * i + k]!;
          for (let c = 0; c < 3; c++) {
            const expected =
              f.position[c]! +
              side * layer.width * f.normal[c]! +
              (c === 1 ? lane * layer.laneGap : 0);
            expect(Math.abs(v[c]! - expected)).toBeLessThan(1e-5);
          }
        }
      });
    });
    layer.dispose();
  });

  it("red markers at the core's flip positions on the S-curve", () => {
    const scene = sample('frenet-flip');
    const layer = createFrameLabLayer();
    layer.update(scene, 0, CONTEXT);
    const path = parametrizationOf(scene.curves[0]!);
    const report = createFrameTrack(path, { method: 'frenet', steps: 96 }).frenet!;
    const expected = report.flips.map((flip) => pointAt(path, flip.s));
    expect(layer.markers.count).toBe(expected.length);
    expect(layer.markerPositions().slice(0, expected.length)).toEqual(expected);
    layer.dispose();
  });

  it('undefined runs of the straight-run example are red stretches; ticks when asked', () => {
    const base = sample('straight-run');
    const layer = createFrameLabLayer();
    layer.update(base, 0, CONTEXT);
    expect(layer.stretches.geometry.getAttribute('position').count).toBeGreaterThan(0);
    expect(layer.ribbons.visible).toBe(true);
    layer.update({ ...base, frameLab: { ...base.frameLab!, display: 'ticks' } }, 0, CONTEXT);
    expect(layer.ticks.visible).toBe(true);
    expect(layer.ribbons.visible).toBe(false);
    expect(layer.ticks.geometry.getAttribute('position').count).toBe(3 * 97 * 2);
    layer.dispose();
  });
});
