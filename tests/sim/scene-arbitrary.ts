// fast-check arbitraries of valid scenes: every field anywhere in its range (including −0,
// subnormals and the ends of each range), unique ids, objects referencing existing curves,
// sorted keys and unit quaternions. Used by the codec and persistence properties.
import fc from 'fast-check';
import type {
  CurveSpec,
  FitSpec,
  MovingObject,
  OrientationSpec,
  Quaternion,
  Scene,
  SpeedSpec,
  ViewSpec,
} from '../../src/sim/scene';
import { SCENE_LIMITS } from '../../src/sim/schema';
import type { Vec3 } from '../../src/core/vector';

const L = SCENE_LIMITS;

export const coordinate = fc.double({ min: -L.coordinate, max: L.coordinate, noNaN: true });
export const vector: fc.Arbitrary<Vec3> = fc.tuple(coordinate, coordinate, coordinate);
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const text = (maxLength: number) =>
  fc.oneof(fc.string({ maxLength }), fc.string({ maxLength, unit: 'binary' }));
const idTail = fc.stringMatching(/^[A-Za-z0-9_-]{0,12}$/);

const quaternion: fc.Arbitrary<Quaternion> = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([w, x, y, z]) => w * w + x * x + y * y + z * z > 0.01)
  .map(([w, x, y, z]): Quaternion => {
    const n = Math.sqrt(w * w + x * x + y * y + z * z);
    return [w / n, x / n, y / n, z / n];
  });

/** Strictly increasing values in [min, max]. */
const increasing = (min: number, max: number, maxLength: number) =>
  fc
    .uniqueArray(fc.double({ min, max, noNaN: true }), {
      maxLength,
      comparator: (a, b) => a === b,
    })
    .map((values) => [...values].sort((a, b) => a - b));

const speed: fc.Arbitrary<SpeedSpec> = fc.oneof(
  fc.constant({ kind: 'constant' as const }),
  fc.constant({ kind: 'sine' as const }),
  fc
    .tuple(unit, unit, fc.constantFrom('sine-cruise' as const, 'parabolic' as const))
    .map(([a, b, kind]) => ({ kind, t1: Math.min(a, b), t2: Math.max(a, b) })),
  fc
    .record({
      times: increasing(0, 1, 6).filter((times) => times.length >= 2),
      monotone: fc.boolean(),
    })
    .chain(({ times, monotone }) =>
      fc
        .tuple(
          ...times.map(() =>
            fc.record({
              s: unit,
              v: fc.option(fc.double({ min: -1e3, max: 1e3, noNaN: true }), { nil: null }),
            }),
          ),
        )
        .map((values) => ({
          kind: 'keys' as const,
          monotone,
          keys: values.map((value, i) => ({ t: times[i]!, s: value.s, v: value.v })),
        })),
    ),
  fc.record({
    kind: fc.constant('css' as const),
    x1: unit,
    y1: fc.double({ min: -10, max: 10, noNaN: true }),
    x2: unit,
    y2: fc.double({ min: -10, max: 10, noNaN: true }),
  }),
);

const orientation: fc.Arbitrary<OrientationSpec> = fc.record({
  mode: fc.constantFrom('keys' as const, 'tangent' as const),
  method: fc.constantFrom(
    'lerp' as const,
    'nlerp' as const,
    'slerp' as const,
    'squad' as const,
    'bezier' as const,
  ),
  longPath: fc.boolean(),
  keys: increasing(0, 500, 5).chain((frames) =>
    fc
      .tuple(...frames.map(() => quaternion))
      .map((qs) => qs.map((q, i) => ({ frame: frames[i]!, q }))),
  ),
  ghosts: fc.boolean(),
});

const curve = (id: string): fc.Arbitrary<CurveSpec> =>
  fc
    .record({
      name: text(30),
      type: fc.constantFrom(
        'polyline' as const,
        'bezier' as const,
        'hermite' as const,
        'catmull-rom' as const,
        'bspline' as const,
      ),
      points: fc.array(vector, { maxLength: 8 }),
      withTangents: fc.boolean(),
      closed: fc.boolean(),
      catmullRom: fc.oneof(
        fc.constant({ parametrization: 'centripetal' as const, tension: 0.5 }),
        fc.record({
          parametrization: fc.constantFrom(
            'uniform' as const,
            'centripetal' as const,
            'chordal' as const,
          ),
          tension: unit,
        }),
      ),
      bspline: fc.record({ order: fc.integer({ min: 2, max: 10 }), clamped: fc.boolean() }),
      bezier: fc.record({ mode: fc.constantFrom('single' as const, 'piecewise-cubic' as const) }),
    })
    .chain(({ withTangents, points, ...rest }) =>
      (withTangents
        ? fc.array(vector, { minLength: points.length, maxLength: points.length })
        : fc.constant([])
      ).map((tangents): CurveSpec => ({ id, points, tangents, ...rest })),
    );

const object = (id: string, curveIds: readonly string[]): fc.Arbitrary<MovingObject> =>
  fc.record({
    id: fc.constant(id),
    name: text(30),
    curveId: fc.constantFrom(...curveIds),
    shape: fc.constantFrom('arrow' as const, 'box' as const, 'plane' as const),
    color: fc.tuple(fc.integer({ min: 0, max: 0xffffff }), fc.boolean()).map(([n, upper]) => {
      const hex = `#${n.toString(16).padStart(6, '0')}`;
      return upper ? hex.toUpperCase() : hex;
    }),
    speed,
    orientation,
    trail: fc.boolean(),
  });

const fit: fc.Arbitrary<FitSpec | null> = fc.option(
  fc.record({
    samples: fc.array(
      fc.record({ t: fc.double({ min: -1e3, max: 1e3, noNaN: true }), p: vector }),
      { maxLength: 6 },
    ),
    order: fc.integer({ min: 2, max: 10 }),
    controlPoints: fc.integer({ min: 2, max: 50 }),
    solver: fc.constantFrom('normal-equations' as const, 'qr' as const),
  }),
  { nil: null },
);

const view: fc.Arbitrary<ViewSpec> = fc.record({
  workPlane: fc.constantFrom('xz' as const, 'xy' as const, 'yz' as const),
  beads: fc.record({
    count: fc.integer({ min: 0, max: L.beads }),
    equalU: fc.boolean(),
    equalS: fc.boolean(),
  }),
  controlPolygon: fc.boolean(),
  grid: fc.boolean(),
  axes: fc.boolean(),
  camera: fc
    .record({ position: vector, target: vector })
    .filter(({ position, target }) => position.some((x, i) => x !== target[i])),
});

export const sceneArbitrary: fc.Arbitrary<Scene> = fc
  .record({
    curveTails: fc.uniqueArray(idTail, { minLength: 1, maxLength: 4 }),
    objectCount: fc.integer({ min: 0, max: 4 }),
  })
  .chain(({ curveTails, objectCount }) => {
    const curveIds = curveTails.map((tail) => `c${tail}`);
    return fc.record({
      version: fc.constant(1 as const),
      title: text(L.titleCharacters),
      notes: text(200),
      curves: fc.tuple(...curveIds.map(curve)),
      objects:
        objectCount === 0
          ? fc.constant([])
          : fc.tuple(...Array.from({ length: objectCount }, (_, i) => object(`o${i}`, curveIds))),
      timeline: fc
        .record({
          frames: fc.integer({ min: 1, max: L.framesMax }),
          fps: fc.double({ min: L.fpsMin, max: L.fpsMax, noNaN: true }),
          loop: fc.boolean(),
          position: unit,
        })
        .map(({ position, ...rest }) => ({ ...rest, frame: position * rest.frames })),
      view,
      fit,
    });
  });
