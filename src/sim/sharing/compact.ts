/**
 * The compact wire form of a scene: fields equal to their default are left out of the link and
 * put back, identical, when it is read. Most scenes keep most settings at their defaults (curve
 * options, orientation, view, timeline), so this removes most of the text before compression.
 *
 * The defaults here are part of the link format of SCENE_VERSION 1 and are written out as
 * literals on purpose: changing `defaultScene` or `createCurveSpec` must not change what an old
 * link means. So:
 * - a new field (with a default, `v.optional(…, default)` in schema.ts) may be added to this
 *   template with the same default: old links lack it and get exactly that default;
 * - an existing default here never changes; a version that wants other defaults adds its own
 *   template next to this one (see migrate.ts), and version 1 links keep this one.
 *
 * Only whole fields equal to the default (deep equality, −0 ≠ 0) are dropped, so expand(compact(x))
 * deep-equals x for every value, valid or not.
 */

/** What may be left out of an object, and how its nested objects and lists of objects compact. */
export interface CompactTemplate {
  /** Field → default value: the field is dropped when its value deep-equals the default. */
  readonly defaults: Readonly<Record<string, unknown>>;
  /** Field → template of a nested object compacted field by field when not wholly default. */
  readonly objects?: Readonly<Record<string, CompactTemplate>>;
  /** Field → template of every item of a list of objects. */
  readonly lists?: Readonly<Record<string, CompactTemplate>>;
}

const version1Curve: CompactTemplate = {
  defaults: {
    type: 'catmull-rom',
    tangents: [],
    closed: false,
    catmullRom: { parametrization: 'centripetal', tension: 0.5 },
    bspline: { order: 4, clamped: true },
    bezier: { mode: 'piecewise-cubic' },
  },
  objects: {
    catmullRom: { defaults: { parametrization: 'centripetal', tension: 0.5 } },
    bspline: { defaults: { order: 4, clamped: true } },
  },
};

const version1Orientation = {
  mode: 'tangent',
  method: 'slerp',
  longPath: false,
  keys: [],
  ghosts: false,
};

const version1Object: CompactTemplate = {
  defaults: {
    shape: 'arrow',
    speed: { kind: 'constant' },
    orientation: version1Orientation,
    trail: false,
  },
  objects: { orientation: { defaults: version1Orientation } },
};

const version1Timeline = { frames: 120, fps: 30, loop: true, frame: 0 };
const version1Beads = { count: 20, equalU: true, equalS: true };
const version1Camera = { position: [0, 7.5, 9], target: [0, 0, 0] };
const version1View = {
  workPlane: 'xz',
  beads: version1Beads,
  controlPolygon: true,
  grid: true,
  axes: true,
  camera: version1Camera,
};

/** The compact form of a version 1 scene. */
export const VERSION_1_TEMPLATE: CompactTemplate = {
  defaults: { notes: '', timeline: version1Timeline, view: version1View, fit: null },
  objects: {
    timeline: { defaults: version1Timeline },
    view: {
      defaults: version1View,
      objects: { beads: { defaults: version1Beads }, camera: { defaults: version1Camera } },
    },
  },
  lists: { curves: version1Curve, objects: version1Object },
};

const isPlainObject = (value: unknown): value is Record<string, unknown> =>
  typeof value === 'object' && value !== null && !Array.isArray(value);

/** Deep equality of JSON-like values, with Object.is on numbers (−0 is not 0). */
export function deepEqual(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true;
  if (Array.isArray(a)) {
    return Array.isArray(b) && a.length === b.length && a.every((item, i) => deepEqual(item, b[i]));
  }
  if (!isPlainObject(a) || !isPlainObject(b)) return false;
  const keys = Object.keys(a);
  if (keys.length !== Object.keys(b).length) return false;
  return keys.every(
    (key) => Object.prototype.hasOwnProperty.call(b, key) && deepEqual(a[key], b[key]),
  );
}

/** `value` with every field equal to its default left out (recursively, per the template). */
export function compact(value: unknown, template: CompactTemplate): unknown {
  if (!isPlainObject(value)) return value;
  // Entries, then Object.fromEntries: a key named "__proto__" stays a plain field.
  const entries: [string, unknown][] = [];
  for (const [key, item] of Object.entries(value)) {
    if (Object.prototype.hasOwnProperty.call(template.defaults, key)) {
      if (deepEqual(item, template.defaults[key])) continue;
    }
    const nested = template.objects?.[key];
    const list = template.lists?.[key];
    if (nested !== undefined) entries.push([key, compact(item, nested)]);
    else if (list !== undefined && Array.isArray(item)) {
      entries.push([key, item.map((entry: unknown) => compact(entry, list))]);
    } else entries.push([key, item]);
  }
  return Object.fromEntries(entries);
}

/**
 * The inverse of `compact`: every missing field with a default gets it back. Values of the wrong
 * type are passed through untouched for the schema to report.
 */
export function expand(value: unknown, template: CompactTemplate): unknown {
  if (!isPlainObject(value)) return value;
  const result: Record<string, unknown> = { ...value };
  for (const [key, fallback] of Object.entries(template.defaults)) {
    if (!Object.prototype.hasOwnProperty.call(result, key)) result[key] = fallback;
  }
  for (const [key, nested] of Object.entries(template.objects ?? {})) {
    result[key] = expand(result[key], nested);
  }
  for (const [key, list] of Object.entries(template.lists ?? {})) {
    const item = result[key];
    if (Array.isArray(item)) result[key] = item.map((entry: unknown) => expand(entry, list));
  }
  return result;
}
