/**
 * "Use as path": a list of points (a smoothed capture, a path on a surface) as a curve of the
 * scene. The points are resampled at equal steps of the polyline's length to a count a curve
 * carries well (PATH_CURVE_POINTS: a Catmull-Rom of 64 points builds its arc-length table in a
 * few milliseconds, and 64 points follow a 2,000-sample capture to well under its noise), then
 * joined by a centripetal Catmull-Rom (the capture: smooth, through the points) or a polyline (a
 * surface path: it must not leave the surface between points, and a Catmull-Rom would overshoot
 * the greedy path's corners).
 */
import type { Vec3 } from '../../core/vector';
import { createCurveSpec, createObject } from '../default-scene';
import type { CurveSpec, Scene } from '../scene';

export const PATH_CURVE_POINTS = 64;

/**
 * `count` points at equal polyline length along `points` (first and last kept exactly). Repeated
 * points (zero-length edges) are skipped; fewer than two distinct points give the input back.
 */
export function resampleAlong(points: readonly Vec3[], count = PATH_CURVE_POINTS): Vec3[] {
  const cumulative: number[] = [0];
  for (let i = 1; i < points.length; i++) {
    const p = points[i - 1]!;
    const q = points[i]!;
    cumulative.push(cumulative[i - 1]! + Math.hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]));
  }
  const total = cumulative[cumulative.length - 1] ?? 0;
  if (points.length < 2 || !(total > 0) || count < 2) return points.slice();
  const out: Vec3[] = [];
  let edge = 1;
  for (let k = 0; k < count; k++) {
    const s = (total * k) / (count - 1);
    while (edge < points.length - 1 && cumulative[edge]! < s) edge++;
    const s0 = cumulative[edge - 1]!;
    const span = cumulative[edge]! - s0;
    const f = span > 0 ? Math.min(1, Math.max(0, (s - s0) / span)) : 0;
    const p = points[edge - 1]!;
    const q = points[edge]!;
    out.push([p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]), p[2] + f * (q[2] - p[2])]);
  }
  out[0] = points[0]!;
  out[count - 1] = points[points.length - 1]!;
  return out;
}

export interface PathCurveResult {
  readonly scene: Scene;
  readonly curveId: string;
  readonly objectId: string;
}

/**
 * Adds the points as a new curve and puts an object on it: `objectId`'s object when given and
 * present, else the scene's first object, else a new one. The object keeps its speed control.
 */
export function addPathCurve(
  scene: Scene,
  points: readonly Vec3[],
  options: {
    readonly name: string;
    readonly type: CurveSpec['type'];
    readonly objectId?: string | null;
  },
): PathCurveResult {
  const curve = createCurveSpec(
    { name: options.name, type: options.type, points: resampleAlong(points) },
    scene.curves.map((c) => c.id),
  );
  const target = scene.objects.find((o) => o.id === options.objectId) ?? scene.objects[0] ?? null;
  const object =
    target === null
      ? createObject(
          curve.id,
          {},
          scene.objects.map((o) => o.id),
        )
      : { ...target, curveId: curve.id };
  const objects =
    target === null
      ? [...scene.objects, object]
      : scene.objects.map((o) => (o.id === target.id ? object : o));
  return {
    scene: { ...scene, curves: [...scene.curves, curve], objects },
    curveId: curve.id,
    objectId: object.id,
  };
}
