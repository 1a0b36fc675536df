import { describe, expect, it } from 'vitest';
import { surfaceNormal } from '../../../src/core/surface/height-field';
import { planeCut } from '../../../src/core/surface/plane-cut';
import { createPresetSurface } from '../../../src/core/surface/presets';
import { polylineLength } from '../../../src/core/surface/grid';
import { dot, type Vec3 } from '../../../src/core/vector';

const K = 0.4;
const paraboloid = createPresetSurface({ preset: 'paraboloid', curvature: K });

/** Length of the parabola y = kx² over [−r, r]: r√(1 + 4k²r²) + asinh(2kr)/(2k). */
const parabolaLength = (k: number, r: number) =>
  r * Math.sqrt(1 + 4 * k * k * r * r) + Math.asinh(2 * k * r) / (2 * k);

describe('planeCut', () => {
  it("on a paraboloid, A and B symmetric about the axis: the vertical cut's parabola arc, closed form", () => {
    const r = 1.7;
    const cut = planeCut(paraboloid, [-r, 0], [r, 0]);
    if (!cut.ok) throw new Error(cut.message);
    expect(cut.meanNormal).toEqual([expect.closeTo(0, 15), 1, expect.closeTo(0, 15)]);
    expect(Math.abs(cut.length - parabolaLength(K, r))).toBeLessThan(1e-9 * parabolaLength(K, r));
    cut.points.forEach((p) => {
      expect(Math.abs(p[2])).toBeLessThan(1e-15);
      expect(p[1]).toBeCloseTo(K * p[0] * p[0], 13);
    });
  });

  it('off the axis the plane tilts; the cut projects to a circle and matches a dense polyline of it', () => {
    // A, B = (∓r, c): n̄ ∝ (0, 1, −2kc), the plane z = c − 2kc(y − y₀) meets y = k(x² + z²) in a
    // curve whose ground projection is the circle k(x² + z²) + (z − c)/(2kc) = y₀.
    const r = 1.2;
    const c = 0.8;
    const y0 = K * (r * r + c * c);
    const cut = planeCut(paraboloid, [-r, c], [r, c]);
    if (!cut.ok) throw new Error(cut.message);
    const n = cut.planeNormal;
    const expected = Math.hypot(2 * K * c, 1);
    expect(Math.abs(n[1] * expected)).toBeCloseTo(2 * K * c, 12);
    // Independent trace: for each x solve the quadratic K z² + z/(2Kc) + K x² − y₀ − 1/(2K) = 0.
    const reference: Vec3[] = [];
    const m = 20000;
    for (let i = 0; i <= m; i++) {
      const x = -r + (2 * r * i) / m;
      const qa = K;
      const qb = 1 / (2 * K * c);
      const qc = K * x * x - y0 - 1 / (2 * K);
      const z = (-qb + Math.sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
      reference.push([x, K * (x * x + z * z), z]);
    }
    // The polyline is short by ~L h² κ²/24 ≈ 1e-9 here.
    expect(Math.abs(cut.length - polylineLength(reference))).toBeLessThan(1e-7);
    // Every traced point lies in the plane and on the surface.
    cut.points.forEach((p) => {
      expect(Math.abs(dot(n, [p[0] + r, p[1] - y0, p[2] - c]))).toBeLessThan(1e-12);
      expect(p[1]).toBeCloseTo(K * (p[0] * p[0] + p[2] * p[2]), 12);
    });
  });

  it('the plane contains the mean normal of the end points', () => {
    const hills = createPresetSurface({
      preset: 'terrain',
      amplitude: 0.5,
      frequencyX: 1,
      frequencyZ: 0.8,
    });
    const cut = planeCut(hills, [-1.5, -1], [1.2, 1.4]);
    if (!cut.ok) throw new Error(cut.message);
    expect(Math.abs(dot(cut.planeNormal, cut.meanNormal))).toBeLessThan(1e-14);
    const nA = surfaceNormal(hills, -1.5, -1);
    const nB = surfaceNormal(hills, 1.2, 1.4);
    const mean = nA.map((v, i) => v + nB[i]!);
    expect(Math.abs(dot(cut.planeNormal, mean as unknown as Vec3))).toBeLessThan(1e-14);
    // The exact derivative of the cut curve against its traced polyline: lengths agree to O(h²).
    expect(Math.abs(cut.length - polylineLength(cut.points))).toBeLessThan(1e-4 * cut.length);
  });

  it('exact derivatives: P′ and P″ agree with central differences of P', () => {
    const cut = planeCut(paraboloid, [-1, 0.5], [1.3, -0.2]);
    if (!cut.ok) throw new Error(cut.message);
    const h = 1e-5;
    for (const u of [0.2, 0.5, 0.8]) {
      const p1 = cut.curve.point(u + h);
      const p0 = cut.curve.point(u - h);
      const d1 = cut.curve.firstDerivative(u);
      const d2 = cut.curve.secondDerivative(u);
      const f1 = cut.curve.firstDerivative(u + h);
      const f0 = cut.curve.firstDerivative(u - h);
      for (let i = 0; i < 3; i++) {
        expect(d1[i]).toBeCloseTo((p1[i]! - p0[i]!) / (2 * h), 7);
        expect(d2[i]).toBeCloseTo((f1[i]! - f0[i]!) / (2 * h), 6);
      }
    }
  });

  it('returns typed failures: same point, a cut leaving the bounds, a fold', () => {
    expect(planeCut(paraboloid, [1, 1], [1, 1])).toMatchObject({ ok: false, reason: 'same-point' });
    // Near the edge z = 3 the tilted plane's circle bulges beyond it.
    expect(planeCut(paraboloid, [-2.9, 2.9], [2.9, 2.9])).toMatchObject({
      ok: false,
      reason: 'outside',
    });
    // A steep, fast terrain: the line along w grazes a flank.
    const rough = createPresetSurface({
      preset: 'terrain',
      amplitude: 3,
      frequencyX: 4,
      frequencyZ: 4,
    });
    expect(planeCut(rough, [-2, -2], [2, 2])).toMatchObject({ ok: false, reason: 'fold' });
  });

  it('refuses NaN points with a RangeError naming the point', () => {
    expect(() => planeCut(paraboloid, [Number.NaN, 0], [1, 1])).toThrow(/A\.x/);
  });
});
