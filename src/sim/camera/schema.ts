/**
 * The schema of a camera (`CameraSpec`), added to the scene schema as an optional list
 * (schema.ts): a link without cameras opens as before. The speed schemas are passed in (they
 * live in schema.ts, which imports this file). References to curves and objects are checked
 * against the scene by `cameraReferenceIssues`.
 */
import * as v from 'valibot';
import { SCENE_LIMITS as L } from '../limits';
import type { Scene } from '../scene';
import { directionSchema } from '../frames/schema';

const finite = v.pipe(v.number('must be a number'), v.finite('must be a finite number'));
const numberIn = (min: number, max: number) =>
  v.pipe(
    finite,
    v.minValue(min, `must be at least ${min}`),
    v.maxValue(max, `must be at most ${max}`),
  );
const coordinate = numberIn(-L.coordinate, L.coordinate);
const point = v.pipe(
  v.strictTuple([coordinate, coordinate, coordinate], 'must be a list of three numbers [x, y, z]'),
  v.readonly(),
);
const text = v.pipe(v.string('must be text'), v.maxLength(L.nameCharacters, 'is too long'));

export function cameraSpecSchema<S extends v.GenericSchema>(speed: S) {
  const centerOfInterest = v.variant(
    'kind',
    [
      v.pipe(v.object({ kind: v.literal('fixed'), point }), v.readonly()),
      v.pipe(v.object({ kind: v.literal('object'), objectId: text }), v.readonly()),
      v.pipe(
        v.object({ kind: v.literal('ahead'), lookAhead: numberIn(-L.coordinate, L.coordinate) }),
        v.readonly(),
      ),
      v.pipe(
        v.object({
          kind: v.literal('barycenter'),
          spacing: numberIn(-L.coordinate, L.coordinate),
          count: v.pipe(numberIn(1, L.barycenterPoints), v.integer('must be a whole number')),
        }),
        v.readonly(),
      ),
      v.pipe(v.object({ kind: v.literal('path'), curveId: text, speed }), v.readonly()),
    ],
    "must be a center of interest with kind 'fixed', 'object', 'ahead', 'barycenter' or 'path'",
  );
  const up = v.variant(
    'kind',
    [
      v.pipe(v.object({ kind: v.literal('world-y') }), v.readonly()),
      v.pipe(v.object({ kind: v.literal('vector'), up: directionSchema }), v.readonly()),
      v.pipe(v.object({ kind: v.literal('path'), curveId: text }), v.readonly()),
    ],
    "must be an up mode with kind 'world-y', 'vector' or 'path'",
  );
  return v.pipe(
    v.object(
      {
        id: v.pipe(
          v.string('must be text'),
          v.regex(
            /^[A-Za-z][A-Za-z0-9_-]{0,63}$/,
            'must be an id: a letter, then letters, digits, - or _',
          ),
        ),
        name: text,
        curveId: text,
        speed,
        centerOfInterest,
        up,
        tiltDegrees: numberIn(-3600, 3600),
        damping: numberIn(0, L.dampingMax),
        fovDegrees: numberIn(L.fovMin, L.fovMax),
        view: v.picklist(['off', 'inset', 'main'], "must be one of 'off', 'inset', 'main'"),
      },
      'must be an object',
    ),
    v.readonly(),
  );
}

/** A reference to check: the message and the keys from the scene to the field. */
export interface ReferenceIssue {
  readonly message: string;
  readonly keys: readonly (string | number)[];
}

/**
 * Every dangling reference of the cameras and the frame lab: a camera's curve, its COI path or
 * object, its up path, the frame lab's curve; and duplicate camera ids.
 */
export function cameraReferenceIssues(scene: Scene): ReferenceIssue[] {
  const curves = new Set(scene.curves.map((curve) => curve.id));
  const objects = new Set(scene.objects.map((object) => object.id));
  const issues: ReferenceIssue[] = [];
  const ids = new Set<string>();
  (scene.cameras ?? []).forEach((camera, i) => {
    const at = ['cameras', i];
    if (ids.has(camera.id)) {
      issues.push({
        message: `'${camera.id}' is used by two cameras (ids must be unique)`,
        keys: [...at, 'id'],
      });
    }
    ids.add(camera.id);
    if (!curves.has(camera.curveId)) {
      issues.push({
        message: `'${camera.curveId}' names no curve of this scene`,
        keys: [...at, 'curveId'],
      });
    }
    const coi = camera.centerOfInterest;
    if (coi.kind === 'path' && !curves.has(coi.curveId)) {
      issues.push({
        message: `'${coi.curveId}' names no curve of this scene`,
        keys: [...at, 'centerOfInterest', 'curveId'],
      });
    }
    if (coi.kind === 'object' && !objects.has(coi.objectId)) {
      issues.push({
        message: `'${coi.objectId}' names no object of this scene`,
        keys: [...at, 'centerOfInterest', 'objectId'],
      });
    }
    if (camera.up.kind === 'path' && !curves.has(camera.up.curveId)) {
      issues.push({
        message: `'${camera.up.curveId}' names no curve of this scene`,
        keys: [...at, 'up', 'curveId'],
      });
    }
  });
  const lab = scene.frameLab;
  if (lab && !curves.has(lab.curveId)) {
    issues.push({
      message: `'${lab.curveId}' names no curve of this scene`,
      keys: ['frameLab', 'curveId'],
    });
  }
  return issues;
}
