/**
 * The fast paths of bench/smoothing.ts against their reference forms, bit for bit (Object.is on
 * every output): the register-blocked FIR interior against the one-output-at-a-time loop, the
 * `…Into` forms against the allocating ones (with dirty output arrays), Savitzky–Golay 'interp'
 * against one least-squares fit per end sample, the one-pass One Euro channels against the
 * per-sample `oneEuroStep`, and the orientation channels against align → filter → normalize on
 * tuples.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { normalize, type Quaternion } from '../../../src/core/rotation/quaternion';
import {
  alignQuaternionSigns,
  applySmootherToChannels,
  applySmootherToChannelsInto,
  bandCholeskySolve,
  channelsOf,
  createChannels,
  createQuaternionChannels,
  END_MODES,
  extendedIndex,
  filterChannel,
  filterChannelInto,
  leastSquaresReadWeights,
  oneEuroFilter,
  oneEuroFilterChannels,
  quaternionChannelsOf,
  quaternionsOf,
  savitzkyGolayChannels,
  smoothOrientationChannels,
  smoothOrientationChannelsInto,
  smoothOrientations,
  threePointAverageChannels,
  type Channels,
  type EndMode,
  type SmootherSpec,
} from '../../../src/core/smoothing';
import { KERNEL_WEIGHT_SUM_FLOOR } from '../../../src/core/tolerance';
import type { Vec3 } from '../../../src/core/vector';

/** The filter as first written: one output at a time, every tap in order k = −m … m. */
function referenceFilter(
  values: Float64Array,
  weights: Float64Array,
  mode: EndMode,
  constant = 0,
): Float64Array {
  const count = values.length;
  const m = (weights.length - 1) >> 1;
  const out = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    if (i >= m && i < count - m) {
      let sum = 0;
      for (let k = 0; k < weights.length; k++) sum += weights[k]! * values[i - m + k]!;
      out[i] = sum;
    } else if (mode === 'shrink' || mode === 'fixed') {
      let sum = 0;
      let weight = 0;
      for (let k = -m; k <= m; k++) {
        const j = i + k;
        if (j < 0 || j >= count) continue;
        sum += weights[k + m]! * values[j]!;
        weight += weights[k + m]!;
      }
      out[i] = Math.abs(weight) > KERNEL_WEIGHT_SUM_FLOOR ? sum / weight : values[i]!;
    } else {
      let sum = 0;
      for (let k = -m; k <= m; k++) {
        const j = extendedIndex(i + k, count, mode);
        sum += weights[k + m]! * (j < 0 ? constant : values[j]!);
      }
      out[i] = sum;
    }
  }
  if (mode === 'fixed' && count > 0) {
    out[0] = values[0]!;
    out[count - 1] = values[count - 1]!;
  }
  return out;
}

const identical = (a: ArrayLike<number>, b: ArrayLike<number>): boolean =>
  a.length === b.length && Array.from(a).every((v, i) => Object.is(v, b[i]));

const sameChannels = (a: Channels, b: Channels): boolean =>
  identical(a.x, b.x) && identical(a.y, b.y) && identical(a.z, b.z);

const dirty = (n: number): Channels => {
  const out = createChannels(n);
  out.x.fill(NaN);
  out.y.fill(-1e300);
  out.z.fill(Infinity);
  return out;
};

const value = fc.double({ min: -1e3, max: 1e3, noNaN: true, noDefaultInfinity: true });
const values = (max: number) => fc.array(value, { minLength: 0, maxLength: max });
const oddWeights = fc
  .array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: 1, maxLength: 15 })
  .map((w) => (w.length % 2 === 1 ? w : w.slice(1)));
const point = fc.tuple(value, value, value) as fc.Arbitrary<Vec3>;

describe('filterChannelInto (four outputs at a time)', () => {
  it('equals the one-output-at-a-time filter bit for bit, every end mode', () => {
    fc.assert(
      fc.property(
        values(60),
        oddWeights,
        fc.constantFrom(...END_MODES),
        value,
        (v, w, mode, constant) => {
          const input = Float64Array.from(v);
          const weights = Float64Array.from(w);
          const out = new Float64Array(input.length).fill(NaN);
          const fast = filterChannelInto(out, input, weights, mode, constant);
          expect(fast).toBe(out);
          expect(identical(fast, referenceFilter(input, weights, mode, constant))).toBe(true);
        },
      ),
      { numRuns: 400 },
    );
  });

  it('equals it on 10⁴ samples and 11 taps (the blocked loop and its remainder)', () => {
    for (const n of [10_000, 10_001, 10_002, 10_003]) {
      const input = Float64Array.from({ length: n }, (_, i) => Math.sin(0.37 * i) + 1e-3 * i);
      const weights = Float64Array.from({ length: 11 }, (_, k) => 1 / (1 + Math.abs(k - 5)));
      expect(
        identical(
          filterChannel(input, weights, 'mirror'),
          referenceFilter(input, weights, 'mirror'),
        ),
      ).toBe(true);
    }
  });
});

const SPECS: readonly SmootherSpec[] = [
  { method: 'three-point' },
  { method: 'three-point', passes: 2 },
  { method: 'three-point', passes: 3, ends: 'mirror' },
  { method: 'five-point-cubic' },
  { method: 'five-point-cubic', ends: 'nearest' },
  { method: 'savitzky-golay', window: 7, order: 3 },
  { method: 'savitzky-golay', window: 5, order: 2, mode: 'wrap' },
  { method: 'convolution', kernel: { shape: 'gaussian', sigma: 1.5 } },
  { method: 'convolution', kernel: { shape: 'box', halfWidth: 2 }, ends: 'lecture' },
  { method: 'bspline', controlPoints: 4 },
  { method: 'one-euro', minCutoff: 1, beta: 0.3 },
];

describe('applySmootherToChannelsInto', () => {
  it.each(SPECS.map((spec) => [JSON.stringify(spec), spec] as const))(
    '%s: equals the allocating form bit for bit, into dirty output arrays',
    (_, spec) => {
      fc.assert(
        fc.property(fc.array(point, { minLength: 0, maxLength: 30 }), (points) => {
          const channels = channelsOf(points);
          const times = points.map((__, i) => i / 60);
          const fresh = applySmootherToChannels(spec, times, channels);
          const out = dirty(points.length);
          const into = applySmootherToChannelsInto(out, spec, times, channels);
          if (typeof fresh === 'string') {
            expect(into).toBe(fresh);
            return;
          }
          expect(typeof into).not.toBe('string');
          if (typeof into === 'string') return;
          expect(into.channels).toBe(out);
          expect(sameChannels(into.channels, fresh.channels)).toBe(true);
          for (const key of ['method', 'weights', 'ends', 'fallback', 'controlPoints'] as const)
            expect((into as unknown as Record<string, unknown>)[key]).toEqual(
              (fresh as unknown as Record<string, unknown>)[key],
            );
        }),
        { numRuns: 60 },
      );
    },
  );

  it('refuses an output array that is an input array, or of another length', () => {
    const channels = channelsOf([
      [0, 0, 0],
      [1, 2, 3],
      [2, 1, 0],
    ]);
    const spec: SmootherSpec = { method: 'three-point' };
    expect(() =>
      applySmootherToChannelsInto(
        { ...createChannels(3), y: channels.y },
        spec,
        [0, 1, 2],
        channels,
      ),
    ).toThrow(RangeError);
    expect(() => applySmootherToChannelsInto(createChannels(2), spec, [0, 1, 2], channels)).toThrow(
      /length 3/,
    );
    const shared = new Float64Array(3);
    expect(() =>
      applySmootherToChannelsInto(
        { x: shared, y: shared, z: new Float64Array(3) },
        spec,
        [0, 1, 2],
        channels,
      ),
    ).toThrow(/different/);
  });
});

describe('three-point passes', () => {
  it('n passes equal n calls of the reference filter, bit for bit', () => {
    fc.assert(
      fc.property(values(40), fc.integer({ min: 1, max: 5 }), (v, passes) => {
        const c = Float64Array.from(v);
        const result = threePointAverageChannels({ x: c, y: c, z: c }, { passes });
        let expected: Float64Array = c;
        for (let p = 0; p < passes; p++)
          expected = referenceFilter(expected, Float64Array.from([0.25, 0.5, 0.25]), 'fixed');
        expect(identical(result.channels.x, expected)).toBe(true);
        expect(identical(result.channels.z, expected)).toBe(true);
      }),
    );
  });
});

describe("Savitzky–Golay 'interp'", () => {
  it('equals one least-squares fit per end sample and the centre weights inside, bit for bit', () => {
    fc.assert(
      fc.property(
        values(40),
        fc.integer({ min: 0, max: 6 }),
        fc.integer({ min: 0, max: 5 }),
        (v, m, extra) => {
          const window = 2 * m + 1;
          const order = Math.min(extra, window - 1);
          const c = Float64Array.from(v);
          const n = c.length;
          const result = savitzkyGolayChannels({ x: c, y: c, z: c }, { window, order });
          const expected = new Float64Array(n);
          const dotAt = (row: readonly number[], start: number) =>
            row.reduce((sum, w, i) => sum + w * c[start + i]!, 0);
          if (n < window) {
            const nodes = Array.from({ length: n }, (_, i) => i);
            const degree = Math.max(0, Math.min(order, n - 1));
            for (let i = 0; i < n; i++)
              expected[i] = dotAt(leastSquaresReadWeights(nodes, degree, i), 0);
          } else {
            const centre = leastSquaresReadWeights(
              Array.from({ length: window }, (_, i) => i - m),
              order,
              0,
            );
            const filtered = referenceFilter(c, Float64Array.from(centre), 'constant');
            expected.set(filtered);
            const nodes = Array.from({ length: window }, (_, i) => i);
            for (let i = 0; i < m; i++) {
              expected[i] = dotAt(leastSquaresReadWeights(nodes, order, i), 0);
              expected[n - m + i] = dotAt(
                leastSquaresReadWeights(nodes, order, window - m + i),
                n - window,
              );
            }
          }
          expect(identical(result.channels.y, expected)).toBe(true);
        },
      ),
      { numRuns: 200 },
    );
  });
});

describe('One Euro channels (one pass for x, y, z)', () => {
  it('equal the per-sample oneEuroStep (tuple form) bit for bit, repeated and uneven times included', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(point, fc.constantFrom(0, 1 / 60, 1 / 60, 1 / 30, 0.013)), {
          minLength: 0,
          maxLength: 40,
        }),
        fc.double({ min: 0.1, max: 5, noNaN: true }),
        fc.double({ min: 0, max: 2, noNaN: true }),
        fc.constantFrom('filtered' as const, 'raw' as const),
        (samples, minCutoff, beta, derivativeOf) => {
          const points = samples.map(([p]) => p);
          let t = 0;
          const times = samples.map(([, step]) => (t += step));
          const parameters = { minCutoff, beta, derivativeOf };
          const tuples = oneEuroFilter(times, points, parameters);
          const channels = oneEuroFilterChannels(times, channelsOf(points), parameters);
          expect(sameChannels(channels.channels, channelsOf(tuples.points))).toBe(true);
        },
      ),
      { numRuns: 200 },
    );
  });
});

/** align → filter each component → normalize, on tuples (the first written form). */
function referenceOrientations(
  samples: readonly Quaternion[],
  weights: readonly number[],
  ends: EndMode,
) {
  const { orientations: aligned, flipped } = alignQuaternionSigns(samples);
  const w = Float64Array.from(weights);
  const components = [0, 1, 2, 3].map((c) =>
    referenceFilter(
      Float64Array.from(aligned, (q) => q[c]!),
      w,
      ends,
    ),
  );
  let fallbacks = 0;
  const orientations = aligned.map((a, i): Quaternion => {
    const q = normalize([
      components[0]![i]!,
      components[1]![i]!,
      components[2]![i]!,
      components[3]![i]!,
    ]);
    if (q !== null) return q;
    fallbacks++;
    return normalize(a) ?? a;
  });
  return { orientations, flipped, fallbacks };
}

describe('orientation channels', () => {
  const component = fc.double({ min: -1, max: 1, noNaN: true });
  const quaternion = fc.oneof(
    fc.tuple(component, component, component, component) as fc.Arbitrary<Quaternion>,
    fc.constant<Quaternion>([0, 0, 0, 0]),
    fc.constant<Quaternion>([1, 0, 0, 0]),
    fc.constant<Quaternion>([-1, 0, 0, 0]),
  );

  it('equal align → filter → normalize on tuples bit for bit (flips and zero sums included)', () => {
    fc.assert(
      fc.property(
        fc.array(quaternion, { minLength: 0, maxLength: 30 }),
        oddWeights,
        fc.constantFrom(...END_MODES),
        (samples, weights, ends) => {
          const expected = referenceOrientations(samples, weights, ends);
          const tuples = smoothOrientations(samples, weights, ends);
          expect(tuples.flipped).toBe(expected.flipped);
          expect(tuples.fallbacks).toBe(expected.fallbacks);
          expect(tuples.orientations.every((q, i) => identical(q, expected.orientations[i]!))).toBe(
            true,
          );
          const out = createQuaternionChannels(samples.length);
          out.w.fill(NaN);
          const into = smoothOrientationChannelsInto(
            out,
            quaternionChannelsOf(samples),
            weights,
            ends,
          );
          expect(into.channels).toBe(out);
          expect(quaternionsOf(out).every((q, i) => identical(q, expected.orientations[i]!))).toBe(
            true,
          );
        },
      ),
      { numRuns: 300 },
    );
  });

  it('names the first non-finite sample, and refuses an input array as output', () => {
    const channels = quaternionChannelsOf([
      [1, 0, 0, 0],
      [1, 0, 0, 0],
    ]);
    channels.y[1] = NaN;
    expect(() => smoothOrientationChannels(channels, [1])).toThrow(/orientations\[1\]/);
    const good = quaternionChannelsOf([[1, 0, 0, 0]]);
    expect(() =>
      smoothOrientationChannelsInto({ ...createQuaternionChannels(1), x: good.x }, good, [1]),
    ).toThrow(RangeError);
  });
});

describe('bandCholeskySolve (upper band, on core/fitting/band-cholesky.ts)', () => {
  it('solves a banded positive definite system for three right sides (residual ≤ 1e-12)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 30 }),
        fc.integer({ min: 1, max: 5 }),
        fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 400, maxLength: 400 }),
        (n, width, random) => {
          // A = diagonally dominant: |off-diagonal| ≤ 1, diagonal 2·width + random.
          const a = (i: number, j: number) =>
            i === j
              ? 2 * width + Math.abs(random[i % 400]!)
              : Math.abs(i - j) < width
                ? random[(7 * Math.min(i, j) + Math.abs(i - j)) % 400]!
                : 0;
          const band = new Float64Array(n * width);
          for (let i = 0; i < n; i++)
            for (let d = 0; d < width && i + d < n; d++) band[i * width + d] = a(i, i + d);
          const b = Float64Array.from({ length: 3 * n }, (_, k) => random[(k * 13) % 400]!);
          const x = Float64Array.from(b);
          expect(bandCholeskySolve(band, x, n, width)).toBe(true);
          for (let i = 0; i < n; i++) {
            for (let c = 0; c < 3; c++) {
              let sum = 0;
              for (let j = 0; j < n; j++) sum += a(i, j) * x[j * 3 + c]!;
              expect(Math.abs(sum - b[i * 3 + c]!)).toBeLessThanOrEqual(1e-12);
            }
          }
        },
      ),
      { numRuns: 100 },
    );
  });

  it('refuses a singular matrix (a zero row)', () => {
    const band = Float64Array.from([1, 0, 0, 0, 1, 0]); // diag(1, 0, 1), width 2
    expect(bandCholeskySolve(band, new Float64Array(9), 3, 2)).toBe(false);
  });
});
