/**
 * The seeded capture generator as plain data, the form a scene and a link store: which path,
 * the sample rate, the faults, the seed. `generateFromSpec` turns it into samples and truth by
 * core/smoothing's `generateCapture`; the same spec gives the same capture on every load.
 *
 * Paths (t in seconds, duration D, scene units, Y up):
 * - 'circle': (r cos ωt, h, r sin ωt), ω = 2π/period;
 * - 'lissajous': (a sin(3ωt), b sin(2ωt)/2, a sin(2ωt + π/4)) — a figure a hand might draw;
 * - 'curve': one of the scene's curves (a SplineDescription), traversed in parameter at
 *   u = t/D (not at constant speed: a capture of a hand moving along the curve's own pacing).
 */
import { createSpline, type SplineDescription } from '../../core/curves/spline';
import { generateCapture, type GeneratedCapture } from '../../core/smoothing/capture-generator';
import type { Vec3 } from '../../core/vector';

export type CapturePathSpec =
  | {
      readonly kind: 'circle';
      readonly radius: number;
      readonly period: number;
      readonly height?: number;
    }
  | { readonly kind: 'lissajous'; readonly size: number; readonly period: number }
  | { readonly kind: 'curve'; readonly curve: SplineDescription };

export interface CaptureGeneratorSpec {
  readonly path: CapturePathSpec;
  readonly rate: number;
  readonly duration: number;
  readonly noiseSigma: number;
  readonly spikes?: { readonly probability: number; readonly magnitude: number };
  readonly dropouts?: {
    readonly probability: number;
    readonly maxLength: number;
    readonly mode: 'hold' | 'remove';
  };
  readonly seed: number;
}

/** The lecture's situation: a noisy capture with spikes (for 3-point vs cubic vs Gaussian). */
export const NOISY_SPIKES_EXAMPLE: CaptureGeneratorSpec = {
  path: { kind: 'lissajous', size: 2, period: 8 },
  rate: 30,
  duration: 8,
  noiseSigma: 0.02,
  spikes: { probability: 0.03, magnitude: 0.4 },
  seed: 2012,
};

export function pathFunction(spec: CapturePathSpec, duration: number): (t: number) => Vec3 {
  switch (spec.kind) {
    case 'circle': {
      const omega = (2 * Math.PI) / spec.period;
      const h = spec.height ?? 0;
      return (t) => [spec.radius * Math.cos(omega * t), h, spec.radius * Math.sin(omega * t)];
    }
    case 'lissajous': {
      const omega = (2 * Math.PI) / spec.period;
      const a = spec.size;
      return (t) => [
        a * Math.sin(3 * omega * t),
        0.5 * a * Math.sin(2 * omega * t),
        a * Math.sin(2 * omega * t + Math.PI / 4),
      ];
    }
    case 'curve': {
      const curve = createSpline(spec.curve);
      const span = duration > 0 ? duration : 1;
      return (t) => curve.point(Math.min(1, Math.max(0, t / span)));
    }
  }
}

export function generateFromSpec(spec: CaptureGeneratorSpec): GeneratedCapture {
  return generateCapture({
    path: pathFunction(spec.path, spec.duration),
    rate: spec.rate,
    duration: spec.duration,
    noiseSigma: spec.noiseSigma,
    ...(spec.spikes ? { spikes: spec.spikes } : {}),
    ...(spec.dropouts ? { dropouts: spec.dropouts } : {}),
    seed: spec.seed,
  });
}
