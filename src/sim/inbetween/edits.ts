/**
 * Edits of the key shapes, pure Scene → Scene (tested in Node): the Keyframes view calls these
 * and commits the result through the store, so every change is undoable and travels in the link.
 * An edit that would break a cap returns the scene unchanged (the view says why from `limits.ts`).
 */
import { measureShape, pointAtFraction } from '../../core/inbetween';
import type { Scene } from '../scene';
import { KEYFRAME_LIMITS as K } from './limits';
import { toKeyShape } from './evaluate';
import type {
  InbetweenMode,
  KeyframesSpec,
  KeyPoint,
  KeyShapeSpec,
  MovingPointSpec,
} from './types';

export const DEFAULT_KEYFRAMES: KeyframesSpec = {
  keys: [],
  mode: 'resampled',
  alignment: null,
  movingPoints: [],
  samples: 100,
  onion: { count: 4, faintness: 0.6 },
};

export const keyframesOf = (scene: Scene): KeyframesSpec => scene.keyframes ?? DEFAULT_KEYFRAMES;

const withKeyframes = (scene: Scene, keyframes: KeyframesSpec): Scene => ({ ...scene, keyframes });

const totalPoints = (keys: readonly KeyShapeSpec[]): number =>
  keys.reduce((sum, key) => sum + key.points.length, 0);

/**
 * A key shape at `frame` (a copy of the nearest earlier key's shape, or `shape`, or empty when
 * there is none). Moving points of the interval it splits are dropped (their pair no longer
 * exists); later pairs are renumbered. A frame that already has a key: unchanged.
 */
export function addKeyShape(
  scene: Scene,
  frame: number,
  shape?: Omit<KeyShapeSpec, 'frame'>,
): Scene {
  const spec = keyframesOf(scene);
  if (spec.keys.some((key) => key.frame === frame) || spec.keys.length >= K.keys) return scene;
  const index = spec.keys.filter((key) => key.frame < frame).length;
  const source = shape ?? spec.keys[Math.max(0, index - 1)] ?? null;
  const key: KeyShapeSpec = {
    frame,
    kind: source?.kind ?? 'polyline',
    points: source?.points ?? [],
    closed: source?.closed ?? false,
  };
  const keys = [...spec.keys.slice(0, index), key, ...spec.keys.slice(index)];
  if (totalPoints(keys) > K.totalKeyPoints) return scene;
  const movingPoints = spec.movingPoints
    .filter((m) => m.pair !== index - 1)
    .map((m) => (m.pair >= index ? { ...m, pair: m.pair + 1 } : m));
  return withKeyframes(scene, { ...spec, keys, movingPoints });
}

/** Remove key `index`; moving points of the pairs it bounded go with it. */
export function removeKeyShape(scene: Scene, index: number): Scene {
  const spec = keyframesOf(scene);
  if (index < 0 || index >= spec.keys.length) return scene;
  const keys = spec.keys.filter((_, i) => i !== index);
  const movingPoints = spec.movingPoints
    .filter((m) => m.pair !== index && m.pair !== index - 1)
    .map((m) => (m.pair > index ? { ...m, pair: m.pair - 1 } : m));
  return withKeyframes(scene, { ...spec, keys, movingPoints });
}

function updateKey(
  scene: Scene,
  index: number,
  change: (key: KeyShapeSpec) => KeyShapeSpec,
): Scene {
  const spec = keyframesOf(scene);
  const key = spec.keys[index];
  if (key === undefined) return scene;
  const keys = spec.keys.map((k, i) => (i === index ? change(k) : k));
  if (totalPoints(keys) > K.totalKeyPoints || keys[index]!.points.length > K.pointsPerKey) {
    return scene;
  }
  return withKeyframes(scene, { ...spec, keys });
}

export const addKeyPoint = (scene: Scene, index: number, point: KeyPoint): Scene =>
  updateKey(scene, index, (key) => ({ ...key, points: [...key.points, point] }));

export const moveKeyPoint = (
  scene: Scene,
  index: number,
  pointIndex: number,
  point: KeyPoint,
): Scene =>
  updateKey(scene, index, (key) =>
    pointIndex < 0 || pointIndex >= key.points.length
      ? key
      : { ...key, points: key.points.map((p, i) => (i === pointIndex ? point : p)) },
  );

export const setKeyClosed = (scene: Scene, index: number, closed: boolean): Scene =>
  updateKey(scene, index, (key) => ({ ...key, closed }));

/** Move key `index` to another frame (kept between its neighbours). */
export function setKeyFrame(scene: Scene, index: number, frame: number): Scene {
  const spec = keyframesOf(scene);
  const before = spec.keys[index - 1]?.frame ?? -Infinity;
  const after = spec.keys[index + 1]?.frame ?? Infinity;
  if (!(frame > before && frame < after)) return scene;
  return updateKey(scene, index, (key) => ({ ...key, frame }));
}

export const setInbetweenMode = (scene: Scene, mode: InbetweenMode): Scene =>
  withKeyframes(scene, { ...keyframesOf(scene), mode });

export const setAlignment = (
  scene: Scene,
  alignment: { readonly offset: number; readonly reversed: boolean } | null,
): Scene => withKeyframes(scene, { ...keyframesOf(scene), alignment });

export const setOnion = (scene: Scene, onion: KeyframesSpec['onion']): Scene =>
  withKeyframes(scene, { ...keyframesOf(scene), onion });

export const setSamples = (scene: Scene, samples: number): Scene =>
  withKeyframes(scene, { ...keyframesOf(scene), samples });

/** A moving point between keys `pair` and `pair + 1` (straight path, constant speed). */
export function addMovingPoint(scene: Scene, pair: number, onA: number, onB: number): Scene {
  const spec = keyframesOf(scene);
  if (pair < 0 || pair + 1 >= spec.keys.length || spec.movingPoints.length >= K.movingPoints) {
    return scene;
  }
  const point: MovingPointSpec = { pair, onA, onB, via: [], timing: { kind: 'constant' } };
  return withKeyframes(scene, { ...spec, movingPoints: [...spec.movingPoints, point] });
}

export function updateMovingPoint(
  scene: Scene,
  index: number,
  change: Partial<Omit<MovingPointSpec, 'pair'>>,
): Scene {
  const spec = keyframesOf(scene);
  if (spec.movingPoints[index] === undefined) return scene;
  if (change.via !== undefined && change.via.length > K.viaPoints) return scene;
  const movingPoints = spec.movingPoints.map((m, i) => (i === index ? { ...m, ...change } : m));
  return withKeyframes(scene, { ...spec, movingPoints });
}

export function removeMovingPoint(scene: Scene, index: number): Scene {
  const spec = keyframesOf(scene);
  const movingPoints = spec.movingPoints.filter((_, i) => i !== index);
  return withKeyframes(scene, { ...spec, movingPoints });
}

/** Fractions sampled to find the nearest point of a shape (1/512 of its length apart). */
const NEAREST_SAMPLES = 512;

/**
 * The arc-length fraction of the point of key `index` nearest to `point` (to 1/512 of the shape's
 * length), and that point; null for a key without points.
 */
export function nearestFraction(
  key: KeyShapeSpec,
  point: KeyPoint,
): { fraction: number; point: KeyPoint; distance: number } | null {
  if (key.points.length === 0) return null;
  const measured = measureShape(toKeyShape(key));
  let best = { fraction: 0, point: pointAtFraction(measured, 0), distance: Infinity };
  for (let k = 0; k <= NEAREST_SAMPLES; k++) {
    const fraction = k / NEAREST_SAMPLES;
    const p = pointAtFraction(measured, fraction);
    const distance = Math.hypot(p[0] - point[0], p[1] - point[1]);
    if (distance < best.distance)
      best = { fraction: key.closed && k === NEAREST_SAMPLES ? 0 : fraction, point: p, distance };
  }
  return best;
}
