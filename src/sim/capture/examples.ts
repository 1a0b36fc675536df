/**
 * The sample scenes of captured motion and surfaces (sim/default-scene.ts lists them): the
 * lecture's noisy path with spikes (3-point vs 5-point cubic vs Gaussian), a capture whose lag
 * matters (the causal One Euro filter vs a wide Gaussian), and a valley between two hills (plane
 * cut vs valley vs geodesic). Each holds only the generator's settings or the surface's, so its
 * link stays short; the samples and paths are computed when it opens.
 */
import type { Scene } from '../scene';
import { DEFAULT_SURFACE, withSurface } from '../surface/defaults';
import { DEFAULT_CAPTURE, smoothersOf, withCapture } from './defaults';

export function noisySpikesScene(base: Scene): Scene {
  return withCapture(
    {
      ...base,
      title: 'A noisy path with spikes',
      notes:
        'The lecture’s smoothing: the 3-point average flattens the spikes but keeps some, the ' +
        '5-point cubic follows the path more closely, a Gaussian (σ = 2 samples) removes more ' +
        'noise. Open the Capture panel.',
    },
    DEFAULT_CAPTURE,
  );
}

export function lagScene(base: Scene): Scene {
  return withCapture(
    {
      ...base,
      title: 'When lag matters',
      notes:
        'A live capture at 60 Hz: the One Euro filter is causal (it sees no future samples) and ' +
        'lags a little; a wide Gaussian lags not at all but cuts the corners. Compare the lag ' +
        'and the RMS in the Capture panel.',
    },
    {
      source: {
        kind: 'generator',
        generator: {
          path: { kind: 'lissajous', size: 2, period: 4 },
          rate: 60,
          duration: 8,
          noiseSigma: 0.03,
          seed: 60,
        },
      },
      smoothers: smoothersOf([
        { method: 'one-euro', minCutoff: 1, beta: 0.7 },
        { method: 'convolution', kernel: { shape: 'gaussian', sigma: 8 }, ends: 'mirror' },
      ]),
    },
  );
}

export function valleyScene(base: Scene): Scene {
  return withSurface(
    {
      ...base,
      title: 'A valley between two hills',
      notes:
        'From A to B across two hills: the lecture’s plane cut, the valley found by steepest ' +
        'descent, and the geodesic (heat method). Their lengths are in the Surface panel; Ride ' +
        'puts the object on one, standing on the surface.',
      view: { ...base.view, camera: { position: [0, 6, 7], target: [0, 0.4, 0] } },
    },
    DEFAULT_SURFACE,
  );
}
