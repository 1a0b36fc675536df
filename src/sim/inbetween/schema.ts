/**
 * The schema of the keyframes part of a scene (`KeyframesSpec`, types.ts), added to the scene
 * schema as one optional field (schema.ts): a link without key shapes opens as before. Points are
 * finite and in the coordinate range; key frames strictly increase and lie on the timeline's
 * range of frames; a moving point names an existing pair of keys. The speed schema is passed in
 * (it lives in schema.ts, which imports this file).
 */
import * as v from 'valibot';
import { SCENE_LIMITS } from '../limits';
import { KEYFRAME_LIMITS as K } from './limits';

const finite = v.pipe(v.number('must be a number'), v.finite('must be a finite number'));
const numberIn = (min: number, max: number) =>
  v.pipe(
    finite,
    v.minValue(min, `must be at least ${min}`),
    v.maxValue(max, `must be at most ${max}`),
  );
const integerIn = (min: number, max: number) =>
  v.pipe(numberIn(min, max), v.integer('must be a whole number'));
const coordinate = numberIn(-SCENE_LIMITS.coordinate, SCENE_LIMITS.coordinate);
const point = v.pipe(
  v.strictTuple([coordinate, coordinate], 'must be a list of two numbers [x, y]'),
  v.readonly(),
);
const points = (max: number) =>
  v.pipe(
    v.array(point, 'must be a list'),
    v.maxLength(max, `must have at most ${max} points`),
    v.readonly(),
  );

const KeyShapeSchema = v.pipe(
  v.object({
    frame: numberIn(0, SCENE_LIMITS.framesMax),
    kind: v.picklist(['polyline', 'bezier'], "must be 'polyline' or 'bezier'"),
    points: points(K.pointsPerKey),
    closed: v.boolean('must be true or false'),
  }),
  v.readonly(),
);

export function keyframesSchema<S extends v.GenericSchema>(speed: S) {
  const movingPoint = v.pipe(
    v.object({
      pair: integerIn(0, K.keys - 2),
      onA: numberIn(0, 1),
      onB: numberIn(0, 1),
      via: points(K.viaPoints),
      timing: speed,
    }),
    v.readonly(),
  );
  return v.pipe(
    v.object({
      keys: v.pipe(
        v.array(KeyShapeSchema, 'must be a list'),
        v.maxLength(K.keys, `must have at most ${K.keys} key shapes`),
        v.check(
          (keys) => keys.every((key, i) => i === 0 || key.frame > keys[i - 1]!.frame),
          'must be in strictly increasing frame order (one key shape per frame)',
        ),
        v.check(
          (keys) => keys.reduce((sum, key) => sum + key.points.length, 0) <= K.totalKeyPoints,
          `must have at most ${K.totalKeyPoints} points in all`,
        ),
        v.readonly(),
      ),
      mode: v.picklist(
        ['linear', 'control-points', 'resampled', 'reeves'],
        "must be 'linear', 'control-points', 'resampled' or 'reeves'",
      ),
      alignment: v.nullable(
        v.pipe(
          v.object({
            offset: integerIn(0, K.samples.max - 1),
            reversed: v.boolean('must be true or false'),
          }),
          v.readonly(),
        ),
      ),
      movingPoints: v.pipe(
        v.array(movingPoint, 'must be a list'),
        v.maxLength(K.movingPoints, `must have at most ${K.movingPoints} moving points`),
        v.readonly(),
      ),
      samples: integerIn(K.samples.min, K.samples.max),
      onion: v.pipe(
        v.object({ count: integerIn(0, K.onionSkins), faintness: numberIn(0, 1) }),
        v.readonly(),
      ),
    }),
    v.check(
      (spec) =>
        (spec.movingPoints as readonly { readonly pair: number }[]).every(
          (m) => m.pair < spec.keys.length - 1,
        ),
      'has a moving point between key shapes that do not exist (pair must be below keys − 1)',
    ),
    v.readonly(),
  );
}
