/**
 * A seeded noisy capture: a known path sampled at a rate, with the faults of real motion capture
 * added, the truth kept so smoothers can be scored against it (metrics.ts).
 *
 * Model, per sample i at tᵢ = t₀ + i/rate (i = 0 … N − 1, N = ⌊duration·rate⌋ + 1):
 * - truth Tᵢ = path(tᵢ);
 * - Gaussian noise: Pᵢ = Tᵢ + σ·(n₁, n₂, n₃), nⱼ ~ N(0, 1) independent (σ in scene units);
 * - spikes: with probability `spikes.probability` a sample is thrown off by `spikes.magnitude` in
 *   a uniformly random direction (a marker swap or reflection);
 * - dropouts: with probability `dropouts.probability` a dropout of 1 … `dropouts.maxLength`
 *   samples starts; 'hold' repeats the last delivered sample (a frozen tracker), 'remove' drops
 *   the samples (a gap in time: times stay strictly increasing, spacing becomes uneven).
 * All randomness comes from `createRandom(seed)` in a fixed order (noise, then spike test and
 * direction, then dropout test and length, per sample), so the same settings give the same
 * capture everywhere. Domain: rate > 0, duration ≥ 0, σ ≥ 0, probabilities in [0, 1] (else
 * RangeError); a path returning NaN raises RangeError naming the time.
 */
import { requireFinite, requireFiniteVec3 } from '../errors';
import { isFiniteVec3, type Vec3 } from '../vector';
import { createRandom } from './random';
import { requireCount, requirePositive } from './samples';

export interface CaptureSettings {
  /** The true path, t in seconds → scene units. */
  readonly path: (time: number) => Vec3;
  readonly rate: number;
  readonly duration: number;
  readonly startTime?: number;
  readonly noiseSigma: number;
  readonly spikes?: { readonly probability: number; readonly magnitude: number };
  readonly dropouts?: {
    readonly probability: number;
    readonly maxLength: number;
    readonly mode: 'hold' | 'remove';
  };
  readonly seed: number;
}

export interface GeneratedCapture {
  readonly times: readonly number[];
  readonly points: readonly Vec3[];
  /** The truth at the same times. */
  readonly truth: readonly Vec3[];
  /** Indices (into points) of the spiked samples. */
  readonly spikes: readonly number[];
  /** Indices of held samples ('hold') or of the samples after each gap ('remove'). */
  readonly dropouts: readonly number[];
}

const requireProbability = (p: number, name: string): number => {
  requireFinite(p, name);
  if (p < 0 || p > 1) throw new RangeError(`${name} must be in [0, 1], got ${p}`);
  return p;
};

export function generateCapture(settings: CaptureSettings): GeneratedCapture {
  const rate = requirePositive(settings.rate, 'rate');
  const duration = requireFinite(settings.duration, 'duration');
  if (duration < 0) throw new RangeError(`duration must be ≥ 0, got ${duration}`);
  const sigma = requireFinite(settings.noiseSigma, 'noiseSigma');
  if (sigma < 0) throw new RangeError(`noiseSigma must be ≥ 0, got ${sigma}`);
  const start = requireFinite(settings.startTime ?? 0, 'startTime');
  const spikeProbability = requireProbability(
    settings.spikes?.probability ?? 0,
    'spikes.probability',
  );
  const spikeMagnitude = requireFinite(settings.spikes?.magnitude ?? 0, 'spikes.magnitude');
  const dropProbability = requireProbability(
    settings.dropouts?.probability ?? 0,
    'dropouts.probability',
  );
  const maxLength = requireCount(settings.dropouts?.maxLength ?? 1, 'dropouts.maxLength', 1);
  const mode = settings.dropouts?.mode ?? 'hold';
  const random = createRandom(requireFinite(settings.seed, 'seed'));
  const count = Math.floor(duration * rate + 1e-9) + 1;

  const times: number[] = [];
  const points: Vec3[] = [];
  const truth: Vec3[] = [];
  const spikes: number[] = [];
  const dropouts: number[] = [];
  let dropLeft = 0;
  let afterGap = false;
  for (let i = 0; i < count; i++) {
    const t = start + i / rate;
    const exact = settings.path(t);
    if (!isFiniteVec3(exact)) requireFiniteVec3(exact, `path(${t})`);
    let p: Vec3 = [
      exact[0] + sigma * random.normal(),
      exact[1] + sigma * random.normal(),
      exact[2] + sigma * random.normal(),
    ];
    const spiked = random.uniform() < spikeProbability;
    if (spiked) {
      // A uniform direction on the sphere: z = 2u − 1, azimuth 2πv.
      const z = 2 * random.uniform() - 1;
      const azimuth = 2 * Math.PI * random.uniform();
      const r = Math.sqrt(Math.max(0, 1 - z * z));
      p = [
        p[0] + spikeMagnitude * r * Math.cos(azimuth),
        p[1] + spikeMagnitude * r * Math.sin(azimuth),
        p[2] + spikeMagnitude * z,
      ];
    }
    if (dropLeft === 0 && i > 0 && random.uniform() < dropProbability) {
      dropLeft = 1 + Math.floor(random.uniform() * maxLength);
    }
    if (dropLeft > 0) {
      dropLeft--;
      if (mode === 'hold') {
        dropouts.push(points.length);
        times.push(t);
        truth.push(exact);
        points.push(points[points.length - 1]!);
      } else afterGap = true;
      continue;
    }
    if (afterGap) {
      dropouts.push(points.length);
      afterGap = false;
    }
    if (spiked) spikes.push(points.length);
    times.push(t);
    truth.push(exact);
    points.push(p);
  }
  return { times, points, truth, spikes, dropouts };
}
