/**
 * The schema of the scene's surface (`SurfaceSceneSpec`), an optional field of the scene schema
 * (schema.ts): a link without it opens as before. A formula is text of at most
 * SCENE_LIMITS.expressionCharacters; whether it parses is the panel's business (a formula with a
 * syntax error is kept, so the user's text is never lost, and shown with its error). A and B lie
 * in the surface's bounds.
 */
import * as v from 'valibot';
import { DEFAULT_BOUNDS } from '../../core/surface/height-field';
import { SCENE_LIMITS as L } from '../limits';

const finite = v.pipe(v.number('must be a number'), v.finite('must be a finite number'));
const numberIn = (min: number, max: number) =>
  v.pipe(
    finite,
    v.minValue(min, `must be at least ${min}`),
    v.maxValue(max, `must be at most ${max}`),
  );
const ground = numberIn(-L.surfaceExtent, L.surfaceExtent);
const object = <T extends v.ObjectEntries>(entries: T) =>
  v.pipe(v.object(entries, 'must be an object'), v.readonly());
const amount = numberIn(-100, 100);
const positive = v.pipe(
  finite,
  v.gtValue(0, 'must be positive'),
  v.maxValue(100, 'must be at most 100'),
);

const BoundsSchema = v.pipe(
  object({ minX: ground, maxX: ground, minZ: ground, maxZ: ground }),
  v.check((b) => b.maxX > b.minX && b.maxZ > b.minZ, 'must have maxX > minX and maxZ > minZ'),
);
const bounds = v.optional(BoundsSchema);

const SurfaceSchema = v.variant(
  'kind',
  [
    object({
      kind: v.literal('expression'),
      text: v.pipe(
        v.string('must be text'),
        v.maxLength(L.expressionCharacters, `must be at most ${L.expressionCharacters} characters`),
      ),
      bounds,
    }),
    v.variant(
      'preset',
      [
        object({
          kind: v.literal('preset'),
          preset: v.literal('hills'),
          hills: v.pipe(
            v.array(
              object({ x: ground, z: ground, height: amount, width: positive }),
              'must be a list',
            ),
            v.minLength(1, 'must have at least one hill'),
            v.maxLength(L.hills, `must have at most ${L.hills} hills`),
            v.readonly(),
          ),
          bounds,
        }),
        object({
          kind: v.literal('preset'),
          preset: v.literal('saddle'),
          curvature: amount,
          bounds,
        }),
        object({
          kind: v.literal('preset'),
          preset: v.literal('paraboloid'),
          curvature: amount,
          bounds,
        }),
        object({
          kind: v.literal('preset'),
          preset: v.literal('terrain'),
          amplitude: amount,
          frequencyX: amount,
          frequencyZ: amount,
          bounds,
        }),
      ],
      "preset must be 'hills', 'saddle', 'paraboloid' or 'terrain'",
    ),
  ],
  "kind must be 'preset' or 'expression'",
);

const groundPoint = v.pipe(v.strictTuple([ground, ground], 'must be [x, z]'), v.readonly());

export const SurfaceSceneSchema = v.pipe(
  object({
    surface: SurfaceSchema,
    a: groundPoint,
    b: groundPoint,
    paths: v.pipe(
      v.array(
        v.picklist(['planeCut', 'valley', 'greedy', 'geodesic'], 'must be a path kind'),
        'must be a list',
      ),
      v.maxLength(4, 'must have at most 4 paths'),
      v.readonly(),
    ),
    pathCurveId: v.nullable(
      v.pipe(v.string('must be text'), v.regex(/^[A-Za-z][A-Za-z0-9_-]{0,63}$/, 'must be an id')),
    ),
  }),
  v.check((spec) => {
    const box = spec.surface.bounds ?? DEFAULT_BOUNDS;
    const inside = ([x, z]: readonly [number, number]) =>
      x >= box.minX && x <= box.maxX && z >= box.minZ && z <= box.maxZ;
    return inside(spec.a) && inside(spec.b);
  }, 'A and B must lie in the surface bounds'),
);
