import { describe, expect, it } from 'vitest';
import { cameraOnPath } from '../../../src/core/camera';
import { parametrizationOf } from '../../../src/sim/build-curve';
import {
  angularSpeedSeries,
  evaluateCamera,
  evaluateCameras,
  shownCamera,
} from '../../../src/sim/camera/evaluate';
import { addCamera, createCamera, removeCamera, setCamera } from '../../../src/sim/camera/edits';
import { createCurveSpec, createScene, sampleScenes } from '../../../src/sim/default-scene';
import { validateScene } from '../../../src/sim/schema';
import type { Scene } from '../../../src/sim/scene';

const sample = (id: string): Scene => sampleScenes.find((s) => s.id === id)!.scene;

describe('cameras in the scene', () => {
  it("a camera equals the core's cameraOnPath at its arc length (fixed COI)", () => {
    const scene = sample('arena-camera');
    const camera = scene.cameras![0]!;
    const curve = scene.curves[0]!;
    const path = parametrizationOf(curve);
    for (const frame of [0, 30, 77]) {
      const t = frame / scene.timeline.frames;
      const core = cameraOnPath({
        path,
        s: t * path.length,
        time: t,
        seconds: frame / scene.timeline.fps,
        centerOfInterest: { kind: 'fixed', point: [0, 0, 0] },
        closed: true,
      });
      const ours = evaluateCamera(scene, camera, frame);
      expect(ours.frame).toEqual(core.frame);
      expect(ours.status).toBe('ok');
    }
  });

  it('a camera looking straight down (view along up) keeps the previous roll and says so', () => {
    const curve = createCurveSpec({
      id: 'curve-1',
      points: [
        [0, 5, -1],
        [0, 5, 1],
      ],
      type: 'polyline',
    });
    let scene = createScene({ curves: [curve] });
    scene = {
      ...scene,
      cameras: [
        createCamera(curve.id, {
          id: 'camera-1',
          centerOfInterest: { kind: 'fixed', point: [0, 0, 0] },
        }),
      ],
    };
    const middle = evaluateCamera(scene, scene.cameras![0]!, 60);
    expect(middle.status).toBe('view-parallel-to-up');
    expect([...middle.frame.up, ...middle.frame.right].every(Number.isFinite)).toBe(true);
    const before = evaluateCamera(scene, scene.cameras![0]!, 59);
    const dot = middle.frame.right.reduce((sum, x, i) => sum + x * before.frame.right[i]!, 0);
    expect(dot).toBeGreaterThan(0.99);
  });

  it('damping: the damped COI lags the target and is the same whether frames are asked in order or not', () => {
    const base = sample('coi-modes');
    const scene = setCamera(base, 'camera-1', { damping: 1 });
    const late = evaluateCamera(scene, scene.cameras![0]!, 80).centerOfInterest;
    const fresh = setCamera(base, 'camera-1', { damping: 1 });
    for (let f = 0; f <= 80; f += 7) evaluateCamera(fresh, fresh.cameras![0]!, f);
    expect(evaluateCamera(fresh, fresh.cameras![0]!, 80).centerOfInterest).toEqual(late);
    const undamped = evaluateCamera(base, base.cameras![0]!, 80).centerOfInterest;
    expect(Math.hypot(...late.map((x, i) => x - undamped[i]!))).toBeGreaterThan(1e-3);
  });

  it('the angular speed is smoother with the barycenter than with one point ahead (before the end, where both points ahead reach the camera)', () => {
    const scene = sample('coi-modes');
    const [ahead, barycenter] = scene.cameras!;
    const jerk = (all: readonly { degreesPerSecond: number }[]) => {
      const series = all.slice(0, Math.floor(all.length * 0.8));
      return Math.max(
        ...series
          .slice(1)
          .map((p, i) => Math.abs(p.degreesPerSecond - series[i]!.degreesPerSecond)),
      );
    };
    expect(jerk(angularSpeedSeries(scene, barycenter!))).toBeLessThan(
      jerk(angularSpeedSeries(scene, ahead!)),
    );
  });

  it('edits: add (inset when none is shown), show one view at a time, remove; the schema accepts them', () => {
    const scene = sample('arena-camera');
    const added = addCamera(scene, 'curve-2')!;
    expect(added.scene.cameras![1]!.view).toBe('off');
    const switched = setCamera(added.scene, added.cameraId, { view: 'main' });
    expect(switched.cameras!.map((c) => c.view)).toEqual(['off', 'main']);
    expect(shownCamera(switched)!.id).toBe(added.cameraId);
    expect(validateScene(switched).ok).toBe(true);
    expect(removeCamera(switched, added.cameraId).cameras!.length).toBe(1);
    expect(evaluateCameras(switched, 10).length).toBe(2);
  });

  it('the schema refuses a camera on a curve that does not exist, naming the field', () => {
    const scene = setCamera(sample('arena-camera'), 'camera-1', { curveId: 'nope' });
    const result = validateScene(scene);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.issues[0].path).toBe('cameras[0].curveId');
  });
});
