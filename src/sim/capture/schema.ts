/**
 * The schema of the scene's capture (`CaptureSpec`), an optional field of the scene schema
 * (schema.ts): a link without it opens as before. The generator's numbers are finite and in range
 * (a rate and duration whose sample count exceeds SCENE_LIMITS.generatedSamples are refused);
 * kept samples are at most SCENE_LIMITS.captureSamples, times strictly increasing, as many
 * points as times. Smoothers are core/smoothing's specs with the ranges its functions accept.
 */
import * as v from 'valibot';
import { SCENE_LIMITS as L } from '../limits';

const finite = v.pipe(v.number('must be a number'), v.finite('must be a finite number'));
const numberIn = (min: number, max: number) =>
  v.pipe(
    finite,
    v.minValue(min, `must be at least ${min}`),
    v.maxValue(max, `must be at most ${max}`),
  );
const positiveUpTo = (max: number) =>
  v.pipe(finite, v.gtValue(0, 'must be positive'), v.maxValue(max, `must be at most ${max}`));
const integerIn = (min: number, max: number) =>
  v.pipe(numberIn(min, max), v.integer('must be a whole number'));
const coordinate = numberIn(-L.coordinate, L.coordinate);
const point = v.pipe(
  v.strictTuple([coordinate, coordinate, coordinate], 'must be a list of three numbers [x, y, z]'),
  v.readonly(),
);
const object = <T extends v.ObjectEntries>(entries: T) =>
  v.pipe(v.object(entries, 'must be an object'), v.readonly());
const probability = numberIn(0, 1);

const PathSchema = v.variant(
  'kind',
  [
    object({
      kind: v.literal('circle'),
      radius: positiveUpTo(L.coordinate),
      period: positiveUpTo(3600),
      height: v.optional(coordinate),
    }),
    object({
      kind: v.literal('lissajous'),
      size: positiveUpTo(L.coordinate),
      period: positiveUpTo(3600),
    }),
  ],
  "kind must be 'circle' or 'lissajous'",
);

export const CaptureGeneratorSchema = v.pipe(
  object({
    path: PathSchema,
    rate: positiveUpTo(1000),
    duration: numberIn(0, 3600),
    noiseSigma: numberIn(0, L.coordinate),
    spikes: v.optional(object({ probability, magnitude: numberIn(0, L.coordinate) })),
    dropouts: v.optional(
      object({
        probability,
        maxLength: integerIn(1, 100),
        mode: v.picklist(['hold', 'remove'], "must be 'hold' or 'remove'"),
      }),
    ),
    seed: integerIn(0, 2 ** 32 - 1),
  }),
  v.check(
    (g) => Math.floor(g.duration * g.rate + 1e-9) + 1 <= L.generatedSamples,
    `rate × duration must give at most ${L.generatedSamples} samples`,
  ),
);

const SamplesSchema = v.pipe(
  object({
    kind: v.literal('samples'),
    name: v.pipe(v.string('must be text'), v.maxLength(200, 'must be at most 200 characters')),
    times: v.pipe(
      v.array(finite, 'must be a list'),
      v.maxLength(L.captureSamples, `must have at most ${L.captureSamples} samples`),
      v.check(
        (times) => times.every((t, i) => i === 0 || t > times[i - 1]!),
        'must be strictly increasing',
      ),
      v.readonly(),
    ),
    points: v.pipe(
      v.array(point, 'must be a list'),
      v.maxLength(L.captureSamples, `must have at most ${L.captureSamples} samples`),
      v.readonly(),
    ),
  }),
  v.check((s) => s.times.length === s.points.length, 'must have one point per time'),
);

const kernelSampling = v.optional(
  v.picklist(['continuous', 'discrete'], "must be 'continuous' or 'discrete'"),
);
const KernelSchema = v.variant(
  'shape',
  [
    object({ shape: v.literal('box'), halfWidth: positiveUpTo(50), sampling: kernelSampling }),
    object({ shape: v.literal('tent'), halfWidth: positiveUpTo(50), sampling: kernelSampling }),
    object({
      shape: v.literal('gaussian'),
      sigma: positiveUpTo(20),
      truncation: v.optional(positiveUpTo(6)),
      sampling: kernelSampling,
    }),
  ],
  "shape must be 'box', 'tent' or 'gaussian'",
);
const endMode = ['mirror', 'nearest', 'constant', 'wrap', 'shrink', 'fixed'] as const;
const oddWindow = v.pipe(
  integerIn(3, 101),
  v.check((w) => w % 2 === 1, 'must be odd'),
);

const SmootherSchema = v.variant(
  'method',
  [
    object({
      method: v.literal('three-point'),
      passes: v.optional(integerIn(1, 50)),
      ends: v.optional(v.picklist(endMode, 'must be an end mode')),
    }),
    object({
      method: v.literal('five-point-cubic'),
      ends: v.optional(
        v.picklist(['lecture', 'lecture-averaged', ...endMode], 'must be an end mode'),
      ),
    }),
    v.pipe(
      object({
        method: v.literal('savitzky-golay'),
        window: oddWindow,
        order: integerIn(0, 10),
        mode: v.optional(
          v.picklist(['interp', 'mirror', 'nearest', 'constant', 'wrap'], 'must be an end mode'),
        ),
      }),
      v.check((s) => s.order < s.window, 'order must be less than the window'),
    ),
    object({
      method: v.literal('convolution'),
      kernel: KernelSchema,
      ends: v.optional(v.picklist(['lecture', ...endMode], 'must be an end mode')),
    }),
    object({
      method: v.literal('bspline'),
      controlPoints: integerIn(2, 200),
      order: v.optional(integerIn(2, 6)),
    }),
    object({
      method: v.literal('one-euro'),
      minCutoff: positiveUpTo(1000),
      beta: numberIn(0, 1000),
      derivativeCutoff: v.optional(positiveUpTo(1000)),
      derivativeOf: v.optional(v.picklist(['filtered', 'raw'], "must be 'filtered' or 'raw'")),
    }),
  ],
  'method must be a smoother of the Capture panel',
);

export const CaptureSpecSchema = object({
  source: v.variant(
    'kind',
    [object({ kind: v.literal('generator'), generator: CaptureGeneratorSchema }), SamplesSchema],
    "kind must be 'generator' or 'samples'",
  ),
  smoothers: v.pipe(
    v.array(
      object({
        id: v.pipe(
          v.string('must be text'),
          v.regex(/^[A-Za-z][A-Za-z0-9_-]{0,63}$/, 'must be an id'),
        ),
        color: v.pipe(v.string('must be text'), v.regex(/^#[0-9a-fA-F]{6}$/, "must be '#rrggbb'")),
        smoother: SmootherSchema,
      }),
      'must be a list',
    ),
    v.minLength(1, 'must have at least one smoother'),
    v.maxLength(L.smoothers, `must have at most ${L.smoothers} smoothers`),
    v.readonly(),
  ),
});
