/**
 * The inbetween of a scene's key shapes at a frame (core/inbetween), with its diagnostics: what
 * the Keyframes view draws and the tests check. Everything costly (resampling, alignment, a
 * Reeves network) is built once per key pair of a `KeyframesSpec` value and cached with it, so a
 * scrub only samples.
 *
 * Between keys i and i + 1 (frames fᵢ < fᵢ₊₁) the pair's local time is v = (f − fᵢ)/(fᵢ₊₁ − fᵢ).
 * Before the first key the first shape is shown, after the last the last. The modes:
 * - 'linear' and 'control-points': `interpolateKeyShapes` over all keys (same point count; linear
 *   in time, or a Catmull-Rom in time through each point's keyed positions);
 * - 'resampled': `resamplePair` (arc length, least-squares alignment unless overridden) and
 *   `interpolateResampled`;
 * - 'reeves': `createReevesNetwork` with the pair's moving points.
 * A mode that cannot interpolate the keys (different counts for 'linear') gives the nearest
 * earlier key and the core's message, never a NaN.
 */
import {
  createReevesNetwork,
  interpolateKeyShapes,
  interpolateResampled,
  measureShape,
  resampleByArcLength,
  resamplePair,
  selfIntersections,
  type KeyShape,
  type Point2,
  type ReevesNetwork,
  type ResampledPair,
  type SelfIntersection,
} from '../../core/inbetween';
import { distanceTimeOf } from '../build-curve';
import type { KeyframesSpec, KeyShapeSpec } from './types';

export interface MovingPointPath {
  /** Index into the spec's moving points. */
  readonly index: number;
  /** The path sampled from the pair's first key to its second. */
  readonly path: readonly Point2[];
  /** Where it is at the frame. */
  readonly at: Point2;
  readonly length: number;
}

export interface InbetweenAtFrame {
  /** The inbetween as a polyline (a Bézier inbetween sampled), empty without keys. */
  readonly points: readonly Point2[];
  readonly closed: boolean;
  /** The key pair and local time, or null outside the keys' span. */
  readonly pair: number | null;
  readonly v: number;
  /** Why the mode could not interpolate (the core's message), else null. */
  readonly failure: string | null;
  readonly crossings: readonly SelfIntersection[];
  /** Moving points of the pair (Reeves mode). */
  readonly movingPoints: readonly MovingPointPath[];
  /** The alignment used (resampled and Reeves modes on closed shapes). */
  readonly alignment: { readonly offset: number; readonly reversed: boolean } | null;
}

/** Samples per cubic of a Bézier shape drawn as a polyline. */
const BEZIER_DRAW_SAMPLES = 24;
const PATH_SAMPLES = 32;

export const toKeyShape = (key: KeyShapeSpec): KeyShape => ({
  kind: key.kind,
  points: key.points,
  closed: key.closed,
});

/** The shape's outline as polyline vertices (a Bézier path sampled by arc length). */
export function outlineOf(shape: KeyShape): readonly Point2[] {
  if (shape.kind === 'polyline' || shape.points.length < 4) return shape.points;
  const cubics = Math.floor(shape.points.length / 3);
  return resampleByArcLength(measureShape(shape), Math.max(4, cubics * BEZIER_DRAW_SAMPLES));
}

type Built =
  | { readonly ok: true; readonly pair: ResampledPair; readonly network: ReevesNetwork | null }
  | { readonly ok: false; readonly message: string };

const built = new WeakMap<KeyframesSpec, Map<number, Built>>();

function buildPair(spec: KeyframesSpec, pair: number): Built {
  let cache = built.get(spec);
  if (cache === undefined) {
    cache = new Map();
    built.set(spec, cache);
  }
  const known = cache.get(pair);
  if (known !== undefined) return known;
  const a = toKeyShape(spec.keys[pair]!);
  const b = toKeyShape(spec.keys[pair + 1]!);
  let result: Built;
  const resampled = resamplePair(a, b, {
    count: spec.samples,
    ...(spec.alignment ? { alignment: spec.alignment } : {}),
  });
  if (!resampled.ok) result = { ok: false, message: resampled.message };
  else if (spec.mode !== 'reeves') result = { ok: true, pair: resampled, network: null };
  else {
    const network = createReevesNetwork(a, b, {
      samples: spec.samples,
      movingPoints: spec.movingPoints
        .filter((m) => m.pair === pair)
        .map((m) => ({ onA: m.onA, onB: m.onB, via: m.via, timing: distanceTimeOf(m.timing) })),
      ...(spec.alignment && a.closed
        ? {
            alignment: {
              startOnB: spec.alignment.reversed
                ? ((spec.samples - spec.alignment.offset) % spec.samples) / spec.samples
                : spec.alignment.offset / spec.samples,
              reversed: spec.alignment.reversed,
            },
          }
        : {}),
    });
    result = network.ok
      ? { ok: true, pair: resampled, network }
      : { ok: false, message: network.message };
  }
  cache.set(pair, result);
  return result;
}

/** Which key pair holds `frame`, and the local time there. */
export function pairAt(spec: KeyframesSpec, frame: number): { pair: number | null; v: number } {
  const keys = spec.keys;
  if (keys.length < 2 || frame <= keys[0]!.frame) return { pair: null, v: 0 };
  for (let i = 0; i + 1 < keys.length; i++) {
    const a = keys[i]!.frame;
    const b = keys[i + 1]!.frame;
    if (frame <= b) return { pair: i, v: (frame - a) / (b - a) };
  }
  return { pair: null, v: 1 };
}

function nearestKey(spec: KeyframesSpec, frame: number): KeyShapeSpec {
  let key = spec.keys[0]!;
  for (const k of spec.keys) if (k.frame <= frame) key = k;
  return key;
}

const EMPTY: InbetweenAtFrame = {
  points: [],
  closed: false,
  pair: null,
  v: 0,
  failure: null,
  crossings: [],
  movingPoints: [],
  alignment: null,
};

function finish(
  shape: KeyShape,
  rest: Omit<InbetweenAtFrame, 'points' | 'closed' | 'crossings'>,
): InbetweenAtFrame {
  const points = outlineOf(shape);
  return {
    ...rest,
    points,
    closed: shape.closed,
    crossings: selfIntersections(points, shape.closed),
  };
}

/** The inbetween at a frame (see the module comment). */
export function inbetweenAt(spec: KeyframesSpec, frame: number): InbetweenAtFrame {
  if (spec.keys.length === 0) return EMPTY;
  const { pair, v } = pairAt(spec, frame);
  const base = { pair, v, failure: null, movingPoints: [], alignment: null };
  if (spec.mode === 'linear' || spec.mode === 'control-points') {
    const result = interpolateKeyShapes(
      spec.keys.map((key) => ({ time: key.frame, shape: toKeyShape(key) })),
      frame,
      { method: spec.mode === 'linear' ? 'linear' : 'catmull-rom' },
    );
    if (result.ok) return finish(result.shape, base);
    return finish(toKeyShape(nearestKey(spec, frame)), { ...base, failure: result.message });
  }
  if (pair === null) return finish(toKeyShape(nearestKey(spec, frame)), base);
  const made = buildPair(spec, pair);
  if (!made.ok) {
    return finish(toKeyShape(nearestKey(spec, frame)), { ...base, failure: made.message });
  }
  const alignment = made.pair.closed ? made.pair.alignment : null;
  if (made.network === null) {
    return finish(interpolateResampled(made.pair, v).shape, { ...base, alignment });
  }
  const network = made.network;
  const users = spec.movingPoints
    .map((m, index) => ({ m, index }))
    .filter(({ m }) => m.pair === pair);
  const movingPoints = network.movingPoints
    .filter((m) => !m.implicit)
    .map((m) => ({
      // The network orders its moving points along A; name each by the user's nearest onA.
      index: users.reduce((best, u) =>
        Math.abs(u.m.onA - m.onA) < Math.abs(best.m.onA - m.onA) ? u : best,
      ).index,
      path: Array.from({ length: PATH_SAMPLES + 1 }, (_, k) => m.position(k / PATH_SAMPLES)),
      at: m.position(v),
      length: m.pathLength,
    }));
  return finish(network.inbetween(v), {
    ...base,
    alignment: {
      offset: Math.round(network.alignment.startOnB * spec.samples),
      reversed: network.alignment.reversed,
    },
    movingPoints,
  });
}

/**
 * The onion skins: `count` evenly spaced inbetweens inside every key interval (the inbetweens an
 * assistant would draw), each with its frame.
 */
export function onionFrames(spec: KeyframesSpec): number[] {
  const frames: number[] = [];
  const count = spec.onion.count;
  for (let i = 0; i + 1 < spec.keys.length; i++) {
    const a = spec.keys[i]!.frame;
    const b = spec.keys[i + 1]!.frame;
    for (let j = 1; j <= count; j++) frames.push(a + ((b - a) * j) / (count + 1));
  }
  return frames;
}
