/**
 * The schema of an object's frame mode (`FrameSpec`) and of the frame lab (`FrameLabSpec`),
 * added to the scene schema as optional fields (schema.ts): a link without them opens as before.
 * Numbers are finite and in range; the up vector must not be zero (it is a direction).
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
const integerIn = (min: number, max: number) =>
  v.pipe(numberIn(min, max), v.integer('must be a whole number'));
const coordinate = numberIn(-L.coordinate, L.coordinate);

/** A direction [x, y, z]: finite, in the coordinate range, not the zero vector. */
export const directionSchema = v.pipe(
  v.strictTuple([coordinate, coordinate, coordinate], 'must be a list of three numbers [x, y, z]'),
  v.check(
    ([x, y, z]) => x !== 0 || y !== 0 || z !== 0,
    'must not be [0, 0, 0] (it is a direction)',
  ),
  v.readonly(),
);

const TiltKeySchema = v.pipe(
  v.object(
    { frame: numberIn(0, L.framesMax), degrees: numberIn(-3600, 3600) },
    'must be an object',
  ),
  v.readonly(),
);

export const FrameSpecSchema = v.pipe(
  v.object(
    {
      mode: v.picklist(
        ['frenet', 'rotation-method', 'rotation-minimizing', 'up-vector', 'banked', 'anticipating'],
        "must be one of 'frenet', 'rotation-method', 'rotation-minimizing', 'up-vector', 'banked', 'anticipating'",
      ),
      up: directionSchema,
      tilt: v.pipe(
        v.array(TiltKeySchema, 'must be a list'),
        v.maxLength(L.tiltKeys, `must have at most ${L.tiltKeys} keys`),
        v.check(
          (keys) => keys.every((key, i) => i === 0 || key.frame > keys[i - 1]!.frame),
          'must be in frame order (each key after the one before)',
        ),
        v.readonly(),
      ),
      bank: v.pipe(
        v.object(
          {
            scale: numberIn(-100, 100),
            limitDegrees: numberIn(0, 90),
            direction: v.picklist(['inward', 'outward'], "must be one of 'inward', 'outward'"),
            lookAhead: numberIn(-L.coordinate, L.coordinate),
          },
          'must be an object',
        ),
        v.readonly(),
      ),
      lookAhead: numberIn(-L.coordinate, L.coordinate),
      extraTurns: integerIn(-100, 100),
    },
    'must be an object',
  ),
  v.readonly(),
);

export const FrameLabSpecSchema = v.pipe(
  v.object(
    {
      curveId: v.string('must be text'),
      methods: v.pipe(
        v.array(
          v.picklist(
            ['frenet', 'rotation-method', 'rotation-minimizing', 'up-vector'],
            "must be one of 'frenet', 'rotation-method', 'rotation-minimizing', 'up-vector'",
          ),
          'must be a list',
        ),
        v.maxLength(4, 'must have at most 4 methods'),
        v.readonly(),
      ),
      display: v.picklist(['ribbons', 'ticks'], "must be one of 'ribbons', 'ticks'"),
      steps: integerIn(1, L.frameLabSteps),
    },
    'must be an object',
  ),
  v.readonly(),
);
