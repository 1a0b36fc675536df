/**
 * The schema of a scene (valibot): every field's type, range and length, checked whenever a scene
 * comes from outside the running app (a link, localStorage, a lesson file). The checks are the
 * contract of `scene.ts` made executable; nothing from outside reaches the view without passing
 * here, so the view may trust every number it is given (finite, in range, arrays capped).
 *
 * What is checked beyond types: finite numbers only (JSON's `1e999` parses to Infinity), the
 * ranges and caps in `SCENE_LIMITS`, safe ids, '#rrggbb' colours, unique ids, every object's
 * `curveId` naming a curve of the scene, speed keys strictly
 * increasing in t within [0, 1], orientation keys strictly increasing in frame, and unit
 * quaternions (a norm within `QUATERNION_NORM_TOLERANCE` of 1 is renormalized, anything else is
 * rejected). Unknown fields are dropped, so a hand-edited extra key is harmless.
 *
 * `validateScene` returns a typed result whose message names the field in the form a reader of
 * the link can follow: "curves[0].points[3][1] must be a finite number".
 */
import * as v from 'valibot';
import type { Scene } from './scene';
import { SCENE_VERSION } from './scene';
import { canBeSingleBezier, SCENE_LIMITS } from './limits';
import { keyframesSchema } from './inbetween/schema';
import { ScriptSpecSchema } from './script/schema';
import { FrameLabSpecSchema, FrameSpecSchema } from './frames/schema';
import { cameraReferenceIssues, cameraSpecSchema } from './camera/schema';
import { CaptureSpecSchema } from './capture/schema';
import { SurfaceSceneSchema } from './surface/schema';

/** Caps of every count and range in a scene, with their reasons: limits.ts. */
export { SCENE_LIMITS } from './limits';

/**
 * A quaternion whose norm is within this of 1 is renormalized on load; beyond it the key is
 * rejected. 1e-6 accepts quaternions typed with six decimals or produced by float32 code (three.js
 * buffers, other tools), and rejects anything that is not meant as a rotation.
 */
export const QUATERNION_NORM_TOLERANCE = 1e-6;

/**
 * A norm this close to 1 (a few ulps) counts as unit and the quaternion is kept bit for bit, so
 * encode → decode is the identity and renormalizing twice changes nothing.
 */
const UNIT_NORM_SLACK = 8 * Number.EPSILON;

/** Ids: a letter, then letters, digits, '-' or '_', at most 64 in all (safe in CSS, URLs, DOM). */
export const ID_PATTERN = /^[A-Za-z][A-Za-z0-9_-]{0,63}$/;
export const COLOR_PATTERN = /^#[0-9a-fA-F]{6}$/;

const L = SCENE_LIMITS;

// ---- building blocks -----------------------------------------------------------------------

const finiteNumber = v.pipe(v.number('must be a number'), v.finite('must be a finite number'));

const numberIn = (min: number, max: number) =>
  v.pipe(
    finiteNumber,
    v.minValue(min, `must be at least ${min}`),
    v.maxValue(max, `must be at most ${max}`),
  );

const integerIn = (min: number, max: number) =>
  v.pipe(numberIn(min, max), v.integer('must be a whole number'));

const coordinate = v.pipe(
  finiteNumber,
  v.check(
    (x) => Math.abs(x) <= L.coordinate,
    `must be between -${L.coordinate} and ${L.coordinate}`,
  ),
);

const vector = v.pipe(
  v.strictTuple([coordinate, coordinate, coordinate], 'must be a list of three numbers [x, y, z]'),
  v.readonly(),
);

const boolean = v.boolean('must be true or false');

const text = (max: number) =>
  v.pipe(v.string('must be text'), v.maxLength(max, `must be at most ${max} characters long`));

const id = v.pipe(
  v.string('must be text'),
  v.regex(ID_PATTERN, 'must be an id: a letter, then letters, digits, - or _ (at most 64)'),
);

const color = v.pipe(
  v.string('must be text'),
  v.regex(COLOR_PATTERN, "must be a colour written '#rrggbb'"),
);

const oneOf = <const T extends readonly [string, ...string[]]>(options: T) =>
  v.picklist(options, `must be one of ${options.map((o) => `'${o}'`).join(', ')}`);

const list = <T extends v.GenericSchema>(item: T, max: number, what: string) =>
  v.pipe(
    v.array(item, 'must be a list'),
    v.maxLength(max, `must have at most ${max} ${what}`),
    v.readonly(),
  );

const object = <T extends v.ObjectEntries>(entries: T) => v.object(entries, 'must be an object');

type PathItem = v.IssuePathItem;
const arrayItem = (input: readonly unknown[], key: number): PathItem => ({
  type: 'array',
  origin: 'value',
  input: input as unknown[],
  key,
  value: input[key],
});
const objectItem = (input: object, key: string): PathItem => ({
  type: 'object',
  origin: 'value',
  input: input as Record<string, unknown>,
  key,
  value: (input as Record<string, unknown>)[key],
});

// ---- curves --------------------------------------------------------------------------------

export const CurveSpecSchema = v.pipe(
  object({
    id,
    name: text(L.nameCharacters),
    type: oneOf(['polyline', 'bezier', 'hermite', 'catmull-rom', 'bspline']),
    points: list(vector, L.pointsPerCurve, 'points'),
    // Any count: while points are added and deleted the editor may hold fewer tangents than
    // points (createSpline derives the missing ones) or more (ignored).
    tangents: list(vector, L.pointsPerCurve, 'tangents'),
    closed: boolean,
    catmullRom: v.pipe(
      object({
        parametrization: oneOf(['uniform', 'centripetal', 'chordal']),
        tension: numberIn(0, 1),
      }),
      v.readonly(),
    ),
    bspline: v.pipe(
      object({ order: integerIn(L.orderMin, L.orderMax), clamped: boolean }),
      v.readonly(),
    ),
    bezier: v.pipe(object({ mode: oneOf(['single', 'piecewise-cubic']) }), v.readonly()),
  }),
  v.rawCheck(({ dataset, addIssue }) => {
    if (!dataset.typed) return;
    const curve = dataset.value;
    if (curve.type === 'bezier' && curve.bezier.mode === 'single' && !canBeSingleBezier(curve)) {
      addIssue({
        message:
          `must be 'piecewise-cubic' for a curve of ${curve.points.length} points (one Bézier ` +
          `curve may have at most ${L.singleBezierPoints} points, degree ` +
          `${L.singleBezierPoints - 1})`,
        path: [objectItem(curve, 'bezier'), objectItem(curve.bezier, 'mode')],
      });
    }
  }),
  v.readonly(),
);

// ---- speed ---------------------------------------------------------------------------------

const splitTimes = <K extends string>(kind: K) =>
  v.pipe(
    object({ kind: v.literal(kind), t1: numberIn(0, 1), t2: numberIn(0, 1) }),
    v.rawCheck(({ dataset, addIssue }) => {
      if (dataset.typed && dataset.value.t1 > dataset.value.t2) {
        addIssue({
          message: 'must not be less than t1 (the ease-in ends before the ease-out starts)',
          path: [objectItem(dataset.value, 't2')],
        });
      }
    }),
    v.readonly(),
  );

const SpeedKeySchema = v.pipe(
  object({
    t: numberIn(0, 1),
    s: numberIn(0, 1),
    v: v.nullable(numberIn(-L.speedKeyVelocity, L.speedKeyVelocity)),
  }),
  v.readonly(),
);

const speedKeys = v.pipe(
  list(SpeedKeySchema, L.speedKeys, 'keys'),
  v.minLength(2, 'must have at least 2 keys (a start and an end)'),
  v.rawCheck(({ dataset, addIssue }) => {
    if (!dataset.typed) return;
    const keys = dataset.value;
    for (let i = 1; i < keys.length; i++) {
      const key = keys[i]!;
      if (!(key.t > keys[i - 1]!.t)) {
        addIssue({
          message: `must be greater than keys[${i - 1}].t (keys are in time order)`,
          path: [arrayItem(keys, i), objectItem(key, 't')],
        });
        return;
      }
    }
  }),
);

export const SpeedSpecSchema = v.variant(
  'kind',
  [
    v.pipe(object({ kind: v.literal('constant') }), v.readonly()),
    v.pipe(object({ kind: v.literal('sine') }), v.readonly()),
    splitTimes('sine-cruise'),
    splitTimes('parabolic'),
    v.pipe(object({ kind: v.literal('keys'), keys: speedKeys, monotone: boolean }), v.readonly()),
    v.pipe(
      object({
        kind: v.literal('css'),
        x1: numberIn(0, 1),
        y1: numberIn(-L.cssBezierY, L.cssBezierY),
        x2: numberIn(0, 1),
        y2: numberIn(-L.cssBezierY, L.cssBezierY),
      }),
      v.readonly(),
    ),
  ],
  "must be a speed with kind 'constant', 'sine', 'sine-cruise', 'parabolic', 'keys' or 'css'",
);

// ---- orientation ---------------------------------------------------------------------------

const quaternion = v.pipe(
  v.strictTuple(
    [numberIn(-2, 2), numberIn(-2, 2), numberIn(-2, 2), numberIn(-2, 2)],
    'must be a quaternion [w, x, y, z]',
  ),
  v.check(
    ([w, x, y, z]) =>
      Math.abs(Math.sqrt(w * w + x * x + y * y + z * z) - 1) <= QUATERNION_NORM_TOLERANCE,
    'must be a unit quaternion (w² + x² + y² + z² = 1)',
  ),
  v.transform((q): readonly [number, number, number, number] => {
    const norm = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (Math.abs(norm - 1) <= UNIT_NORM_SLACK) return q;
    return [q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm];
  }),
  v.readonly(),
);

const OrientationKeySchema = v.pipe(
  object({ frame: numberIn(0, L.framesMax), q: quaternion }),
  v.readonly(),
);

export const OrientationSpecSchema = v.pipe(
  object({
    mode: oneOf(['keys', 'tangent']),
    method: oneOf(['lerp', 'nlerp', 'slerp', 'squad', 'bezier']),
    longPath: boolean,
    keys: v.pipe(
      list(OrientationKeySchema, L.orientationKeys, 'keys'),
      v.rawCheck(({ dataset, addIssue }) => {
        if (!dataset.typed) return;
        const keys = dataset.value;
        for (let i = 1; i < keys.length; i++) {
          const key = keys[i]!;
          if (!(key.frame > keys[i - 1]!.frame)) {
            addIssue({
              message: `must be greater than keys[${i - 1}].frame (keys are in frame order)`,
              path: [arrayItem(keys, i), objectItem(key, 'frame')],
            });
            return;
          }
        }
      }),
    ),
    ghosts: boolean,
  }),
  v.readonly(),
);

// ---- objects, fit, view, timeline ----------------------------------------------------------

export const MovingObjectSchema = v.pipe(
  object({
    id,
    name: text(L.nameCharacters),
    curveId: id,
    shape: oneOf(['arrow', 'box', 'plane']),
    color,
    speed: SpeedSpecSchema,
    orientation: OrientationSpecSchema,
    trail: boolean,
    frame: v.optional(FrameSpecSchema),
  }),
  v.readonly(),
);

export const FitSpecSchema = v.pipe(
  object({
    samples: list(
      v.pipe(object({ t: numberIn(-L.framesMax, L.framesMax), p: vector }), v.readonly()),
      L.fitSamples,
      'samples',
    ),
    order: integerIn(L.orderMin, L.orderMax),
    controlPoints: integerIn(L.orderMin, L.fitControlPoints),
    solver: oneOf(['normal-equations', 'qr']),
  }),
  v.rawCheck(({ dataset, addIssue }) => {
    if (!dataset.typed) return;
    const fit = dataset.value;
    if (fit.samples.length * fit.controlPoints ** 2 > L.fitWork) {
      addIssue({
        message:
          `must be at most ${Math.floor(Math.sqrt(L.fitWork / Math.max(1, fit.samples.length)))} ` +
          `for ${fit.samples.length} samples (samples × control points² at most ${L.fitWork})`,
        path: [objectItem(fit, 'controlPoints')],
      });
    }
  }),
  v.readonly(),
);

export const ViewSpecSchema = v.pipe(
  object({
    workPlane: oneOf(['xz', 'xy', 'yz']),
    beads: v.pipe(
      object({ count: integerIn(0, L.beads), equalU: boolean, equalS: boolean }),
      v.readonly(),
    ),
    controlPolygon: boolean,
    grid: boolean,
    axes: boolean,
    camera: v.pipe(
      object({ position: vector, target: vector }),
      v.rawCheck(({ dataset, addIssue }) => {
        if (!dataset.typed) return;
        const { position, target } = dataset.value;
        if (position[0] === target[0] && position[1] === target[1] && position[2] === target[2]) {
          addIssue({
            message: 'must differ from camera.target (the camera needs a direction to look)',
            path: [objectItem(dataset.value, 'position')],
          });
        }
      }),
      v.readonly(),
    ),
  }),
  v.readonly(),
);

export const TimelineSchema = v.pipe(
  object({
    frames: integerIn(L.framesMin, L.framesMax),
    fps: numberIn(L.fpsMin, L.fpsMax),
    loop: boolean,
    frame: numberIn(0, L.framesMax),
  }),
  v.rawCheck(({ dataset, addIssue }) => {
    if (dataset.typed && dataset.value.frame > dataset.value.frames) {
      addIssue({
        message: `must be at most timeline.frames (${dataset.value.frames})`,
        path: [objectItem(dataset.value, 'frame')],
      });
    }
  }),
  v.readonly(),
);

// ---- the scene -----------------------------------------------------------------------------

/**
 * `schema` that skips values it has accepted before (by identity, kept in `accepted`): such a
 * value passes as it is. Only for immutable values the app itself made (the store's scenes,
 * where an edit shares every unchanged curve and object with the scene before it).
 */
function remembering<T extends v.GenericSchema>(schema: T, accepted: WeakSet<object>): T {
  return {
    ...schema,
    '~run'(dataset, config) {
      const input = dataset.value;
      const isObject = typeof input === 'object' && input !== null;
      if (isObject && accepted.has(input)) {
        return { typed: true, value: input } as ReturnType<T['~run']>;
      }
      const result = schema['~run'](dataset, config);
      if (isObject && result.typed && result.issues === undefined) accepted.add(input);
      return result as ReturnType<T['~run']>;
    },
  };
}

const sceneSchemaOf = (
  curve: typeof CurveSpecSchema,
  movingObject: typeof MovingObjectSchema,
  fit: typeof FitSpecSchema,
) =>
  v.pipe(
    object({
      version: v.literal(SCENE_VERSION, `must be ${SCENE_VERSION}`),
      title: text(L.titleCharacters),
      notes: text(L.notesCharacters),
      curves: list(curve, L.curves, 'curves'),
      objects: list(movingObject, L.objects, 'objects'),
      timeline: TimelineSchema,
      view: ViewSpecSchema,
      fit: v.nullable(fit),
      keyframes: v.optional(v.nullable(keyframesSchema(SpeedSpecSchema))),
      script: v.optional(v.nullable(ScriptSpecSchema)),
      cameras: v.optional(list(cameraSpecSchema(SpeedSpecSchema), L.cameras, 'cameras')),
      frameLab: v.optional(v.nullable(FrameLabSpecSchema)),
      capture: v.optional(v.nullable(CaptureSpecSchema)),
      surface: v.optional(v.nullable(SurfaceSceneSchema)),
    }),
    v.rawCheck(({ dataset, addIssue }) => {
      if (!dataset.typed) return;
      const scene = dataset.value;
      const curveIds = new Set<string>();
      scene.curves.forEach((curve, i) => {
        if (curveIds.has(curve.id)) {
          addIssue({
            message: `'${curve.id}' is used by two curves (ids must be unique)`,
            path: [
              objectItem(scene, 'curves'),
              arrayItem(scene.curves, i),
              objectItem(curve, 'id'),
            ],
          });
        }
        curveIds.add(curve.id);
      });
      const objectIds = new Set<string>();
      scene.objects.forEach((object, i) => {
        const at = [objectItem(scene, 'objects'), arrayItem(scene.objects, i)] as const;
        if (objectIds.has(object.id)) {
          addIssue({
            message: `'${object.id}' is used by two objects (ids must be unique)`,
            path: [...at, objectItem(object, 'id')],
          });
        }
        objectIds.add(object.id);
        if (!curveIds.has(object.curveId)) {
          addIssue({
            message: `'${object.curveId}' names no curve of this scene`,
            path: [...at, objectItem(object, 'curveId')],
          });
        }
      });
      for (const issue of cameraReferenceIssues(scene)) {
        let node: unknown = scene;
        const path = issue.keys.map((key) => {
          const item =
            typeof key === 'number'
              ? arrayItem(node as readonly unknown[], key)
              : objectItem(node as object, key);
          node = item.value;
          return item;
        });
        addIssue({ message: issue.message, path: path as [PathItem, ...PathItem[]] });
      }
    }),
    v.readonly(),
  );

export const SceneSchema = sceneSchemaOf(CurveSpecSchema, MovingObjectSchema, FitSpecSchema);

export type SceneSchemaOutput = v.InferOutput<typeof SceneSchema>;

// ---- results and messages ------------------------------------------------------------------

export interface ValidationIssue {
  /** Where, in the notation of the scene text: "curves[0].points[3][1]" ('' for the scene). */
  readonly path: string;
  /** The whole sentence, for the user: "curves[0].points[3][1] must be a finite number". */
  readonly message: string;
}

export type ValidationResult =
  | { readonly ok: true; readonly scene: Scene }
  | { readonly ok: false; readonly issues: readonly [ValidationIssue, ...ValidationIssue[]] };

/** "curves[0].points[3][1]": keys joined by dots, indices in brackets. */
export function formatPath(path: readonly PathItem[] | undefined): string {
  let text = '';
  for (const item of path ?? []) {
    const key = item.key;
    if (typeof key === 'number') text += `[${key}]`;
    else text += text === '' ? String(key) : `.${String(key)}`;
  }
  return text;
}

function describeIssue(issue: v.BaseIssue<unknown>): ValidationIssue {
  // An extra item of a fixed-length list is reported at the item; the list is what is wrong.
  const extraItem = issue.type === 'strict_tuple' && issue.expected === 'never';
  const path = formatPath(extraItem ? issue.path?.slice(0, -1) : issue.path);
  const last = issue.path?.[issue.path.length - 1];
  const missing =
    last !== undefined &&
    last.type === 'object' &&
    issue.type === 'object' &&
    issue.received === 'undefined' &&
    !Object.prototype.hasOwnProperty.call(last.input, last.key as string);
  const sentence = missing ? 'is missing' : issue.message;
  return { path, message: path === '' ? `The scene ${sentence}` : `${path} ${sentence}` };
}

const lengthOf = (value: unknown): number => (Array.isArray(value) ? value.length : 0);
const field = (value: unknown, key: string): unknown =>
  typeof value === 'object' && value !== null && !Array.isArray(value)
    ? (value as Record<string, unknown>)[key]
    : undefined;

/**
 * The caps on counts, checked on the raw value before any item is validated or copied: each list
 * is refused by its length alone, totals by one pass over the (already capped) outer lists. Cost
 * O(curves + objects), whatever the lists hold. Non-lists are left for the schema to name.
 * Runs first in `validateScene` and `readScene` (before migration copies anything).
 */
export function precheckCounts(value: unknown): ValidationIssue | null {
  const over = (path: string, max: number, what: string): ValidationIssue => ({
    path,
    message: `${path} must have at most ${max} ${what}`,
  });
  const curves = field(value, 'curves');
  if (lengthOf(curves) > L.curves) return over('curves', L.curves, 'curves');
  let points = 0;
  let tangents = 0;
  if (Array.isArray(curves)) {
    for (let i = 0; i < curves.length; i++) {
      const curve: unknown = curves[i];
      const count = lengthOf(field(curve, 'points'));
      if (count > L.pointsPerCurve) {
        return over(`curves[${i}].points`, L.pointsPerCurve, 'points');
      }
      const tangentCount = lengthOf(field(curve, 'tangents'));
      if (tangentCount > L.pointsPerCurve) {
        return over(`curves[${i}].tangents`, L.pointsPerCurve, 'tangents');
      }
      points += count;
      tangents += tangentCount;
    }
  }
  if (points > L.totalPoints) {
    return {
      path: 'curves',
      message:
        `curves must have at most ${L.totalPoints} points in all (they have ${points}; ` +
        'more would take too long to draw)',
    };
  }
  if (tangents > L.totalPoints) {
    return {
      path: 'curves',
      message: `curves must have at most ${L.totalPoints} tangents in all (they have ${tangents})`,
    };
  }
  const objects = field(value, 'objects');
  if (lengthOf(objects) > L.objects) return over('objects', L.objects, 'objects');
  let keys = 0;
  if (Array.isArray(objects)) {
    for (let i = 0; i < objects.length; i++) {
      const object: unknown = objects[i];
      const speedKeys = lengthOf(field(field(object, 'speed'), 'keys'));
      if (speedKeys > L.speedKeys) return over(`objects[${i}].speed.keys`, L.speedKeys, 'keys');
      const orientationKeys = lengthOf(field(field(object, 'orientation'), 'keys'));
      if (orientationKeys > L.orientationKeys) {
        return over(`objects[${i}].orientation.keys`, L.orientationKeys, 'keys');
      }
      keys += speedKeys + orientationKeys;
    }
  }
  if (keys > L.totalKeys) {
    return {
      path: 'objects',
      message:
        `objects must have at most ${L.totalKeys} speed and orientation keys in all (they have ` +
        `${keys}; more would take too long to evaluate)`,
    };
  }
  if (lengthOf(field(value, 'cameras')) > L.cameras) return over('cameras', L.cameras, 'cameras');
  const samples = lengthOf(field(field(value, 'fit'), 'samples'));
  if (samples > L.fitSamples) return over('fit.samples', L.fitSamples, 'samples');
  return null;
}

/**
 * Check a value of the current version against the schema. The first issue is enough to say
 * what is wrong, so validation stops there (a hostile 100 000-item list costs one pass, not
 * 100 000 messages). Versions are the business of `migrate.ts`, which runs first.
 */
export function validateScene(value: unknown): ValidationResult {
  return validateWith(SceneSchema, value);
}

function validateWith(schema: typeof SceneSchema, value: unknown): ValidationResult {
  const counted = precheckCounts(value);
  if (counted !== null) return { ok: false, issues: [counted] };
  const result = v.safeParse(schema, value, { abortEarly: true });
  if (result.success) return { ok: true, scene: result.output };
  const [first, ...rest] = result.issues;
  return { ok: false, issues: [describeIssue(first), ...rest.map(describeIssue)] };
}

/**
 * `validateScene` for a sequence of immutable scenes that share parts (the store's edits): a
 * curve, object or fit accepted once is not checked again while it lives (a WeakSet by
 * identity), so an edit costs the parts it changed plus the scene-wide checks (counts, unique
 * ids, curve references). A 4,000-point, 128-object scene took 50 ms to validate whole; one
 * edit of it, a few. The result for an accepted part is the part itself (not a copy), so use
 * this only for values the app made, never for parsed input.
 */
export function createSceneValidator(): (scene: Scene) => ValidationResult {
  const accepted = new WeakSet<object>();
  const schema = sceneSchemaOf(
    remembering(CurveSpecSchema, accepted),
    remembering(MovingObjectSchema, accepted),
    remembering(FitSpecSchema, accepted),
  );
  return (scene) => validateWith(schema, scene);
}
