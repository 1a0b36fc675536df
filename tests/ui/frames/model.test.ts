import { describe, expect, it } from 'vitest';
import { sampleScenes } from '../../../src/sim/default-scene';
import { setFrameMode } from '../../../src/sim/frames/edits';
import type { Scene } from '../../../src/sim/scene';
import { framesPanelModel } from '../../../src/ui/frames/model';
import { cameraPanelModel } from '../../../src/ui/camera/model';

const sample = (id: string): Scene => sampleScenes.find((s) => s.id === id)!.scene;

describe('Frames panel model', () => {
  it('the S-curve: Frenet mode, one flip reported, a twist series per method', () => {
    const model = framesPanelModel(sample('frenet-flip'), null, 10);
    expect(model.object!.mode).toBe('frenet');
    expect(model.lab.flaws).toContain('1 Frenet flip');
    expect(model.lab.twist.map((s) => s.id)).toEqual([
      'frenet',
      'rotation-method',
      'rotation-minimizing',
    ]);
    // The RMF's twist against itself is 0.
    expect(model.lab.twist[2]!.points.every(([, y]) => Math.abs(y) < 1e-9)).toBe(true);
    expect(model.lab.seam).toBe('');
  });

  it('the knot reports its seam; the banked coaster shows the bank and its options', () => {
    expect(framesPanelModel(sample('knot-seam'), null, 0).lab.seam).toMatch(/^seam -?\d+\.\d\d°/);
    const coaster = framesPanelModel(sample('coaster'), null, 60).object!;
    expect(coaster.shows).toEqual({
      up: true,
      bank: true,
      lookAhead: false,
      extraTurns: false,
      tilt: true,
    });
    expect(coaster.status).toMatch(/^bank -?\d+\.\d° · tilt 0\.0°/);
  });

  it('the original facing shows no options and no status', () => {
    const scene = setFrameMode(sample('coaster'), 'object-1', 'facing');
    const model = framesPanelModel(scene, null, 0).object!;
    expect(model.mode).toBe('facing');
    expect(model.shows.tilt).toBe(false);
    expect(model.status).toBe('');
  });
});

describe('Camera panel model', () => {
  it('lists the cameras, says the status and gives an angular-speed series per camera', () => {
    const model = cameraPanelModel(sample('coi-modes'), 'camera-2', 30);
    expect(model.cameras.map((c) => c.name)).toEqual(['Point ahead', 'Barycenter', 'COI path']);
    expect(model.camera!.id).toBe('camera-2');
    expect(model.status).toBe('ok');
    expect(model.angularSpeed.length).toBe(3);
    expect(model.angularSpeed[1]!.width).toBe(3);
    expect(model.peak).toMatch(/^peak \d+\.\d °\/s at \d+\.\d\d s$/);
  });
});
