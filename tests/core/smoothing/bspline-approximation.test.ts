import { describe, expect, it } from 'vitest';
import { fitBSpline } from '../../../src/core/fitting/bspline-fit';
import { bsplineApproximation, createRandom } from '../../../src/core/smoothing';
import type { Vec3 } from '../../../src/core/vector';

describe('bsplineApproximation', () => {
  const random = createRandom(7);
  const times = Array.from({ length: 240 }, (_, i) => i / 60);
  const noisy: Vec3[] = times.map(
    (t) =>
      [Math.sin(t) + 0.05 * random.normal(), Math.cos(2 * t), t + 0.05 * random.normal()] as const,
  );

  it("gives core/fitting's QR control points (banded normal equations agree to 1e-10)", () => {
    for (const clamped of [true, false]) {
      const ours = bsplineApproximation(noisy, { controlPoints: 12, order: 4, times, clamped });
      const peer = fitBSpline(
        times.map((t, j) => ({ t, p: noisy[j]! })),
        { order: 4, controlPoints: 12, solver: 'qr', clamped },
      );
      if (!ours.ok || !peer.ok) throw new Error('fit failed');
      ours.controlPoints.forEach((c, i) =>
        c.forEach((v, axis) =>
          expect(Math.abs(v - peer.controlPoints[i]![axis]!)).toBeLessThan(1e-10),
        ),
      );
      // The smoothed samples are the curve at the sample times.
      ours.points.forEach((p, j) => {
        const q = ours.curve.point(j / (times.length - 1));
        p.forEach((v, axis) => expect(v).toBeCloseTo(q[axis]!, 12));
      });
    }
  });

  it('reproduces a cubic in time exactly (cubics lie in the spline space)', () => {
    const cubic = (t: number): Vec3 => [t ** 3 - 2 * t, 0.5 * t * t, 1 - t];
    const points = times.map(cubic);
    const fit = bsplineApproximation(points, { controlPoints: 6, times });
    if (!fit.ok) throw new Error('fit failed');
    fit.points.forEach((p, j) =>
      p.forEach((v, axis) => expect(Math.abs(v - cubic(times[j]!)[axis]!)).toBeLessThan(1e-10)),
    );
  });

  it('fails, typed, for fewer samples than control points or a control point without samples', () => {
    const short = bsplineApproximation(noisy.slice(0, 5), { controlPoints: 8 });
    expect(short.ok).toBe(false);
    // All samples in the first tenth of the time span: later control points have no data.
    const clustered = [...times.slice(0, 20), 100];
    const gap = bsplineApproximation(noisy.slice(0, 21), { controlPoints: 10, times: clustered });
    expect(gap).toMatchObject({ ok: false, reason: 'singular' });
  });
});
