/**
 * The Keyframes view's model (plain TypeScript, tested in Node): the drawing plane's transform
 * between scene units and canvas pixels, hit testing of key points and moving-point handles, and
 * the list of strokes the canvas draws for a scene at a frame (keys, onion skins, the inbetween,
 * moving-point paths, crossings). The DOM part (panel.ts) only paints these strokes and turns
 * pointer events into the edits of sim/inbetween/edits.ts.
 */
import type { Point2, SelfIntersection } from '../../core/inbetween';
import { inbetweenAt, onionFrames } from '../../sim/inbetween/evaluate';
import type { KeyframesSpec } from '../../sim/inbetween/types';

/** Half the width of the plane shown, in scene units: x and y in [−6, 6]. */
export const PLANE_HALF_WIDTH = 6;
/** How close (CSS px) a pointer must be to grab a point. */
export const GRAB_RADIUS = 10;

export interface PlaneTransform {
  readonly size: number;
  toCanvas(p: Point2): Point2;
  toPlane(p: Point2): Point2;
}

export function planeTransform(size: number): PlaneTransform {
  const scale = size / (2 * PLANE_HALF_WIDTH);
  return {
    size,
    toCanvas: (p) => [(p[0] + PLANE_HALF_WIDTH) * scale, (PLANE_HALF_WIDTH - p[1]) * scale],
    toPlane: (p) => [p[0] / scale - PLANE_HALF_WIDTH, PLANE_HALF_WIDTH - p[1] / scale],
  };
}

export type StrokeRole = 'key' | 'active-key' | 'onion' | 'inbetween' | 'moving-path';

export interface Stroke {
  readonly role: StrokeRole;
  readonly points: readonly Point2[];
  readonly closed: boolean;
  /** 0 … 1. */
  readonly alpha: number;
}

export interface KeyframesPicture {
  readonly strokes: readonly Stroke[];
  /** Key points of the active key (drawn as handles). */
  readonly handles: readonly Point2[];
  /** Via handles of moving points (one per via point) and where each moving point is now. */
  readonly viaHandles: readonly { readonly movingPoint: number; readonly point: Point2 }[];
  readonly movingDots: readonly Point2[];
  readonly crossings: readonly SelfIntersection[];
  /** The sentence under the canvas. */
  readonly status: string;
}

/** The key the editor works on at `frame`: the key at that frame, else the nearest earlier one. */
export function activeKeyIndex(spec: KeyframesSpec, frame: number): number | null {
  let index: number | null = null;
  spec.keys.forEach((key, i) => {
    if (key.frame <= frame + 1e-9) index = i;
  });
  return index ?? (spec.keys.length > 0 ? 0 : null);
}

const round2 = (x: number): string => (Math.round(x * 100) / 100).toString();

/** What the canvas shows for the keyframes at `frame` (onion skins fade by `faintness`). */
export function keyframesPicture(spec: KeyframesSpec, frame: number): KeyframesPicture {
  const strokes: Stroke[] = [];
  const active = activeKeyIndex(spec, frame);
  const onKey = active !== null && Math.abs(spec.keys[active]!.frame - frame) < 1e-9;
  for (const f of onionFrames(spec)) {
    const skin = inbetweenAt(spec, f);
    strokes.push({
      role: 'onion',
      points: skin.points,
      closed: skin.closed,
      alpha: 1 - spec.onion.faintness,
    });
  }
  spec.keys.forEach((key, i) => {
    strokes.push({
      role: i === active && onKey ? 'active-key' : 'key',
      points: key.points,
      closed: key.closed,
      alpha: 1,
    });
  });
  const now = inbetweenAt(spec, frame);
  for (const m of now.movingPoints) {
    strokes.push({ role: 'moving-path', points: m.path, closed: false, alpha: 1 });
  }
  strokes.push({ role: 'inbetween', points: now.points, closed: now.closed, alpha: 1 });
  const viaHandles = spec.movingPoints.flatMap((m, index) =>
    m.pair === now.pair || (now.pair === null && m.pair === 0)
      ? m.via.map((point) => ({ movingPoint: index, point }))
      : [],
  );
  const parts: string[] = [];
  if (spec.keys.length === 0) parts.push('No key shapes yet: add a key, then click the plane.');
  else if (now.pair === null) parts.push(`Frame ${round2(frame)}: outside the keys.`);
  else
    parts.push(
      `Frame ${round2(frame)}: inbetween ${round2(now.v * 100)}% of pair ${now.pair + 1}.`,
    );
  if (now.failure !== null) parts.push(now.failure);
  if (now.alignment !== null) {
    parts.push(
      `Alignment: start offset ${now.alignment.offset}${now.alignment.reversed ? ', reversed' : ''}` +
        (spec.alignment === null ? ' (least squares).' : ' (yours).'),
    );
  }
  for (const m of now.movingPoints) {
    parts.push(`Moving point ${m.index + 1}: path ${round2(m.length)} units.`);
  }
  for (const c of now.crossings.slice(0, 3)) {
    parts.push(`Crosses itself at (${round2(c.point[0])}, ${round2(c.point[1])}).`);
  }
  return {
    strokes,
    handles: active !== null && onKey ? spec.keys[active]!.points : [],
    viaHandles,
    movingDots: now.movingPoints.map((m) => m.at),
    crossings: now.crossings,
    status: parts.join(' '),
  };
}

/** The nearest point within `radius` (canvas px) of `pointer` (canvas px), or null. */
export function hitTest(
  points: readonly Point2[],
  pointer: Point2,
  transform: PlaneTransform,
  radius = GRAB_RADIUS,
): number | null {
  let best: number | null = null;
  let bestDistance = radius * radius;
  points.forEach((p, i) => {
    const c = transform.toCanvas(p);
    const d = (c[0] - pointer[0]) ** 2 + (c[1] - pointer[1]) ** 2;
    if (d <= bestDistance) {
      best = i;
      bestDistance = d;
    }
  });
  return best;
}

/** A point snapped to 0.01 scene units (short links, readable numbers). */
export const snap = (p: Point2): Point2 => [
  Math.round(p[0] * 100) / 100,
  Math.round(p[1] * 100) / 100,
];
