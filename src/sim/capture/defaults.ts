/**
 * The capture a scene starts from and the smoother palette: a leaf module (no import of
 * default-scene.ts), so the sample scenes can use it while default-scene.ts is being built.
 */
import type { SmootherSpec } from '../../core/smoothing/smoother';
import type { CaptureSmoother, CaptureSpec, Scene, SceneCaptureGenerator } from '../scene';
import { NOISY_SPIKES_EXAMPLE } from './generator-spec';

/** One colour per smoother, in the order they are added (distinct from the object colours). */
export const SMOOTHER_COLORS = ['#d6336c', '#1c7ed6', '#2f9e44', '#f08c00', '#7048e8', '#0c8599'];

export const DEFAULT_GENERATOR = NOISY_SPIKES_EXAMPLE as SceneCaptureGenerator;

/** The lecture's comparison: 3-point average, 5-point cubic, a Gaussian of σ = 2 samples. */
export const LECTURE_SMOOTHERS: readonly SmootherSpec[] = [
  { method: 'three-point', passes: 1 },
  { method: 'five-point-cubic', ends: 'lecture' },
  { method: 'convolution', kernel: { shape: 'gaussian', sigma: 2 }, ends: 'mirror' },
];

export function smoothersOf(specs: readonly SmootherSpec[]): CaptureSmoother[] {
  return specs.map((smoother, i) => ({
    id: `smoother-${i + 1}`,
    color: SMOOTHER_COLORS[i % SMOOTHER_COLORS.length]!,
    smoother,
  }));
}

export const DEFAULT_CAPTURE: CaptureSpec = {
  source: { kind: 'generator', generator: DEFAULT_GENERATOR },
  smoothers: smoothersOf(LECTURE_SMOOTHERS),
};

export const withCapture = (scene: Scene, capture: CaptureSpec | null): Scene => ({
  ...scene,
  capture,
});
