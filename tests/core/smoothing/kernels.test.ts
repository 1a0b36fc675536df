import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { erf } from '../../../src/core/smoothing/erf';
import { convolve, kernelWeights, type KernelSpec } from '../../../src/core/smoothing';
import type { Vec3 } from '../../../src/core/vector';

const sum = (w: readonly number[]) => w.reduce((a, b) => a + b, 0);

describe('erf', () => {
  it('matches tabulated values (A&S Table 7.1, erfc(3) from DLMF)', () => {
    expect(erf(0.5)).toBeCloseTo(0.5204998778130465, 14);
    expect(erf(1)).toBeCloseTo(0.8427007929497149, 14);
    expect(erf(2)).toBeCloseTo(0.9953222650189527, 14);
    expect(1 - erf(3)).toBeCloseTo(2.209049699858544e-5, 15);
    expect(erf(-1)).toBeCloseTo(-0.8427007929497149, 14);
    expect(erf(0)).toBe(0);
  });

  it('is continuous where the series hands over to the continued fraction', () => {
    // erf′(2) = 2e⁻⁴/√π: the step across the hand-over is that slope times 1e-12, no more.
    const slope = (2 * Math.exp(-4)) / Math.sqrt(Math.PI);
    expect(Math.abs(erf(2) - erf(2 - 1e-12) - slope * 1e-12)).toBeLessThan(2e-15);
  });
});

describe('kernelWeights', () => {
  it('sum to 1 and are symmetric for every shape, width and sampling', () => {
    fc.assert(
      fc.property(
        fc.constantFrom('box', 'tent', 'gaussian'),
        fc.double({ min: 0.2, max: 12, noNaN: true }),
        fc.constantFrom('continuous', 'discrete'),
        (shape, width, sampling) => {
          const spec = (
            shape === 'gaussian'
              ? { shape, sigma: width / 3, sampling }
              : { shape, halfWidth: width, sampling }
          ) as KernelSpec;
          const w = kernelWeights(spec);
          expect(Math.abs(sum(w) - 1)).toBeLessThan(1e-14);
          w.forEach((v, k) => expect(v).toBeCloseTo(w[w.length - 1 - k]!, 15));
          w.forEach((v) => expect(v).toBeGreaterThanOrEqual(0));
        },
      ),
    );
  });

  it('box s = 1.5 integrated over the cells: three thirds', () => {
    expect(kernelWeights({ shape: 'box', halfWidth: 1.5 })).toEqual(
      [1, 1, 1].map((v) => expect.closeTo(v / 3, 15)),
    );
  });

  it('box s = 2 integrated: the end cells are half inside (⅛, ¼, ¼, ¼, ⅛)', () => {
    expect(kernelWeights({ shape: 'box', halfWidth: 2 })).toEqual(
      [1, 2, 2, 2, 1].map((v) => expect.closeTo(v / 8, 15)),
    );
    expect(kernelWeights({ shape: 'box', halfWidth: 2, sampling: 'discrete' })).toEqual(
      [1, 1, 1, 1, 1].map((v) => expect.closeTo(v / 5, 15)),
    );
  });

  it('tent s = 1 integrated: ∫ over [−½, ½] = ¾, the rest ⅛ each', () => {
    expect(kernelWeights({ shape: 'tent', halfWidth: 1 })).toEqual(
      [1 / 8, 3 / 4, 1 / 8].map((v) => expect.closeTo(v, 15)),
    );
    // Discrete tent s = 2: g(k) ∝ 2 − |k| → (1, 2, 1)/4 (the 3-point average); the ends are 0.
    expect(kernelWeights({ shape: 'tent', halfWidth: 2, sampling: 'discrete' })).toEqual(
      [0, 1, 2, 1, 0].map((v) => expect.closeTo(v / 4, 15)),
    );
  });

  it('Gaussian σ = 1, 3σ truncation: cell masses erf differences over erf(3/√2)', () => {
    const w = kernelWeights({ shape: 'gaussian', sigma: 1 });
    const mass = erf(3 / Math.SQRT2);
    expect(w[3]).toBeCloseTo(erf(0.5 / Math.SQRT2) / mass, 14);
    expect(w[4]).toBeCloseTo((0.5 * (erf(1.5 / Math.SQRT2) - erf(0.5 / Math.SQRT2))) / mass, 14);
    // The outer cell [2.5, 3.5] is cut at 3.
    expect(w[6]).toBeCloseTo((0.5 * (erf(3 / Math.SQRT2) - erf(2.5 / Math.SQRT2))) / mass, 14);
    const d = kernelWeights({ shape: 'gaussian', sigma: 1, sampling: 'discrete' });
    const z = [0, 1, 2, 3].map((k) => Math.exp((-k * k) / 2));
    const total = z[0]! + 2 * (z[1]! + z[2]! + z[3]!);
    expect(d[3]).toBeCloseTo(1 / total, 15);
    expect(d[5]).toBeCloseTo(z[2]! / total, 15);
  });

  it('refuses a zero or NaN width', () => {
    expect(() => kernelWeights({ shape: 'box', halfWidth: 0 })).toThrow(RangeError);
    expect(() => kernelWeights({ shape: 'gaussian', sigma: Number.NaN })).toThrow(RangeError);
  });
});

describe('convolve', () => {
  const line: Vec3[] = Array.from({ length: 30 }, (_, i) => [0.5 * i, 1, -i] as const);

  it('keeps a straight line in the interior (a symmetric kernel summing to 1)', () => {
    const out = convolve(line, { kernel: { shape: 'gaussian', sigma: 2 } }).points;
    for (let i = 6; i < 24; i++) expect(out[i]![0]).toBeCloseTo(0.5 * i, 12);
  });

  it("'lecture' ends keep the first and last sample where they were captured", () => {
    const wiggle: Vec3[] = line.map((p, i) => [p[0] + (i % 2), p[1], p[2]] as const);
    const out = convolve(wiggle, {
      kernel: { shape: 'tent', halfWidth: 3 },
      ends: 'lecture',
    }).points;
    expect(out[0]).toEqual(wiggle[0]);
    expect(out[29]).toEqual(wiggle[29]);
  });

  it("'shrink' renormalizes the kernel at the ends: a constant stays constant", () => {
    const flat: Vec3[] = new Array(10).fill([2, 2, 2]);
    const out = convolve(flat, { kernel: { shape: 'box', halfWidth: 4 }, ends: 'shrink' }).points;
    out.forEach((p) => expect(p[0]).toBeCloseTo(2, 14));
  });

  it("'mirror' at the end: box s = 1.5 at index 0 averages P₁, P₀, P₁", () => {
    const out = convolve(line, { kernel: { shape: 'box', halfWidth: 1.5 }, ends: 'mirror' }).points;
    expect(out[0]![0]).toBeCloseTo((0.5 + 0 + 0.5) / 3, 14);
  });
});
