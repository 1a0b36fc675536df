import { describe, expect, it } from 'vitest';
import { createArcLengthParametrization } from '../../../src/core/arc-length/parametrization';
import { createPolyline } from '../../../src/core/curves/polyline';
import { sampledAngularSpeed, viewAngularSpeed } from '../../../src/core/camera/angular-speed';
import { cameraOnPath } from '../../../src/core/camera/camera-on-path';

describe('fly-near effect', () => {
  const v = 12;
  const d = 1.5;
  const coi: [number, number, number] = [0, d, 0];

  it('exact: a straight pass at speed v, distance d peaks at v/d at the closest approach (1e-15)', () => {
    expect(Math.abs(viewAngularSpeed([0, 0, 0], [v, 0, 0], coi) - v / d)).toBeLessThan(1e-15);
    for (const t of [-1, -0.2, 0.3]) {
      const omega = viewAngularSpeed([v * t, 0, 0], [v, 0, 0], coi);
      expect(Math.abs(omega - (v * d) / (d * d + v * v * t * t))).toBeLessThan(1e-15);
    }
  });

  it('sampled from camera frames at 240 fps, the peak is v/d within 0.1% (in °/s)', () => {
    const path = createArcLengthParametrization(
      createPolyline([
        [-24, 0, 0],
        [24, 0, 0],
      ]),
    );
    const fps = 240;
    const views = [];
    const times = [];
    for (let i = 0; i <= 4 * fps; i++) {
      const seconds = i / fps;
      views.push(
        cameraOnPath({
          path,
          s: v * seconds,
          time: seconds / 4,
          seconds,
          centerOfInterest: { kind: 'fixed', point: coi },
        }).frame.view,
      );
      times.push(seconds);
    }
    const series = sampledAngularSpeed(views, times);
    const peak = Math.max(...series.map((p) => p.degreesPerSecond));
    const expected = ((v / d) * 180) / Math.PI;
    expect(Math.abs(peak - expected) / expected).toBeLessThan(1e-3);
    const at = series.find((p) => p.degreesPerSecond === peak)!;
    expect(Math.abs(at.time - 2)).toBeLessThan(1 / fps);
  });
});
