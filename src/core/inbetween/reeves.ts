/**
 * Reeves's moving point constraints (W. T. Reeves, "Inbetweening for computer animation
 * utilizing moving point constraints", SIGGRAPH 1981; the lecture's "Reeves proposed a method
 * based on surface patch technology ... sample points are taken on the patch to define the
 * intermediate curves").
 *
 * Two key shapes A (time v = 0) and B (v = 1). The user pairs points across them — a moving point
 * at arc-length fraction `onA` of A and `onB` of B — and gives each pair a path through the
 * inbetweens (a curve in the plane from A(onA) through optional `via` points to B(onB): a
 * centripetal Catmull-Rom, or the straight segment without via points) and a timing (a
 * distance–time function τ from `core/speed`: at time v the point is at arc length τ(v)·L of its
 * path). Consecutive moving points (along A) cut both key curves into pieces; each piece of A,
 * the matching piece of B and the two moving points' paths bound one patch, a bilinearly blended
 * Coons patch (`coons-patch.ts`) over (u, v) ∈ [0, 1]², u the arc-length fraction along the
 * pieces. The inbetween at time v is the polyline of the patches' points at fixed u samples.
 *
 * Network: closed shapes wrap around (k moving points give k patches; with none, one implicit
 * moving point pairs A's start with B's aligned start point). Open shapes get implicit moving
 * points at both ends (start with start, end with end) unless the user put one there. Implicit
 * moving points have straight paths at constant speed. With no user moving points the network
 * is therefore one patch whose side paths are linear in time, and S reduces exactly to the
 * resampled linear inbetween (1 − v)aᵢ + v bᵢ (tested).
 *
 * B's winding: `alignment.reversed` walks B backwards (its points reversed, fractions f ↦ 1 − f);
 * the default for closed shapes is the least-squares alignment of the resampled shapes
 * (`align.ts`), whose start point also seeds the implicit moving point. The chosen alignment is
 * returned (shown) and `alignment` overrides it.
 *
 * Samples: `samples` points per inbetween (default 100), shared among the patches in proportion to
 * the mean length of their two key pieces (largest remainders, at least one each); u = j/nₚ.
 * Velocities are exact: ∂S/∂v with D′(v) = T(s) · L · τ′(v) (T the path's unit tangent).
 *
 * Failures are typed: moving points out of order along B (their paths would cross), two at one
 * place on A, an open shape's end paired with an inner point, a closed shape against an open one.
 * Fractions are clamped to [0, 1] (open) or wrapped (closed); NaN raises RangeError.
 */
import {
  createArcLengthParametrization,
  type ArcLengthParametrization,
} from '../arc-length/parametrization';
import { createCatmullRom } from '../curves/catmull-rom';
import { createPolyline } from '../curves/polyline';
import { constantSpeed } from '../speed/constant-speed';
import type { DistanceTime } from '../speed/distance-time';
import { MOVING_POINT_FRACTION_TOLERANCE } from '../tolerance';
import { arcLength } from '../units';
import type { Vec3 } from '../vector';
import { alignClosedShapes } from './align';
import { blend, type CoonsBoundaries } from './coons-patch';
import {
  measureShape,
  pointAtFraction,
  requireSampleCount,
  resampleByArcLength,
  type MeasuredShape,
} from './resample';
import { DEFAULT_RESAMPLE_COUNT } from './resampled';
import { checkShape, failure, type InbetweenFailure, type KeyShape, type Point2 } from './shape';

export interface MovingPoint {
  /** Arc-length fraction on A (from A's start). */
  readonly onA: number;
  /** Arc-length fraction on B (from B's own start, in B's own direction). */
  readonly onB: number;
  /** Points the path passes through between A(onA) and B(onB). */
  readonly via?: readonly Point2[];
  /** Fraction of the path travelled at time fraction v (default constant speed). */
  readonly timing?: DistanceTime;
}

export interface ReevesAlignment {
  /** Fraction of B (own direction) paired with A's start when there are no moving points. */
  readonly startOnB: number;
  /** Walk B backwards. */
  readonly reversed: boolean;
}

export interface ReevesOptions {
  readonly movingPoints?: readonly MovingPoint[];
  readonly alignment?: ReevesAlignment;
  readonly samples?: number;
}

/** One moving point of the network as built (user or implicit). */
export interface NetworkMovingPoint {
  readonly onA: number;
  /** Fraction on B in B's own direction. */
  readonly onB: number;
  readonly implicit: boolean;
  /** Position at time v ∈ [0, 1] (clamped). */
  position(v: number): Point2;
  /** Exact velocity d/dv of the position. */
  velocity(v: number): Point2;
  /** Length of its path in scene units. */
  readonly pathLength: number;
}

export interface ReevesPatch extends CoonsBoundaries {
  /** Indices into `movingPoints` of its left (u = 0) and right (u = 1) sides. */
  readonly leftPoint: number;
  readonly rightPoint: number;
  /** The u samples of this patch in an inbetween. */
  readonly samples: readonly number[];
}

export interface ReevesNetwork {
  readonly ok: true;
  readonly closed: boolean;
  readonly alignment: ReevesAlignment;
  readonly movingPoints: readonly NetworkMovingPoint[];
  readonly patches: readonly ReevesPatch[];
  /** Points per inbetween. */
  readonly sampleCount: number;
  /** S(u, v) of one patch. */
  patchPoint(patch: number, u: number, v: number): Point2;
  /** The inbetween at time fraction v ∈ [0, 1] (clamped), a polyline. */
  inbetween(v: number): KeyShape;
  /** ∂S/∂v at every sample of the inbetween at v (exact). */
  velocities(v: number): Point2[];
}

const checkFraction = (value: number, name: string): number => {
  if (!Number.isFinite(value))
    throw new RangeError(`${name} must be a finite number, got ${String(value)}`);
  return value;
};

/** B with its direction reversed: same start point, fraction f ↦ 1 − f (mod 1 when closed). */
function reverseShape(shape: KeyShape): KeyShape {
  const points = shape.points;
  if (!shape.closed) return { ...shape, points: [...points].reverse() };
  return { ...shape, points: [points[0]!, ...points.slice(1).reverse()] };
}

const wrap = (f: number): number => f - Math.floor(f);
const clampUnit = (f: number): number => (f < 0 ? 0 : f > 1 ? 1 : f);

function movingPointPath(
  start: Point2,
  end: Point2,
  via: readonly Point2[],
  timing: DistanceTime,
  onA: number,
  onB: number,
  implicit: boolean,
): NetworkMovingPoint {
  via.forEach((p, i) => {
    if (!(Number.isFinite(p[0]) && Number.isFinite(p[1])))
      throw new RangeError(`via[${i}] is not finite`);
  });
  const points: Vec3[] = [start, ...via, end].map((p) => [p[0], p[1], 0] as Vec3);
  const curve =
    via.length === 0
      ? createPolyline(points)
      : createCatmullRom(points, { parametrization: 'centripetal' });
  const parametrization: ArcLengthParametrization = createArcLengthParametrization(curve);
  const length = parametrization.length;
  return {
    onA,
    onB,
    implicit,
    pathLength: length,
    position(v: number): Point2 {
      const s = timing.position(clampUnit(v));
      // The ends exactly, so patches meet the key curves to the last bit.
      if (s <= 0) return start;
      if (s >= 1) return end;
      const p = parametrization.pointAtArcLength(arcLength(s * length));
      return [p[0], p[1]];
    },
    velocity(v: number): Point2 {
      const t = clampUnit(v);
      const rate = timing.velocity(t) * length;
      if (rate === 0) return [0, 0];
      const u = parametrization.parameterAtArcLength(
        arcLength(clampUnit(timing.position(t)) * length),
      );
      const d = curve.firstDerivative(u);
      const speed = Math.sqrt(d[0] * d[0] + d[1] * d[1]);
      // At a stationary point of the path (|P′| = 0) the direction is undefined: no velocity.
      if (!(speed > 0)) return [0, 0];
      return [(d[0] / speed) * rate, (d[1] / speed) * rate];
    },
  };
}

/** Split `total` samples among weights: largest remainders, at least one each. */
function allocate(total: number, weights: readonly number[]): number[] {
  const count = weights.length;
  const sum = weights.reduce((a, b) => a + b, 0);
  const share = weights.map((w) => (sum > 0 ? w / sum : 1 / count));
  const spare = Math.max(total - count, 0);
  const exact = share.map((s) => s * spare);
  const out = exact.map((e) => 1 + Math.floor(e));
  let left = Math.max(total, count) - out.reduce((a, b) => a + b, 0);
  const order = exact
    .map((e, i) => ({ i, r: e - Math.floor(e) }))
    .sort((x, y) => y.r - x.r || x.i - y.i);
  for (let k = 0; left > 0; k = (k + 1) % count, left--) out[order[k]!.i]! += 1;
  return out;
}

export function createReevesNetwork(
  a: KeyShape,
  b: KeyShape,
  options: ReevesOptions = {},
): ReevesNetwork | InbetweenFailure {
  const bad = checkShape(a, 'a') ?? checkShape(b, 'b');
  if (bad) return bad;
  if (a.closed !== b.closed)
    return failure('closedness-mismatch', 'one key shape is closed, the other open');
  const closed = a.closed;
  const sampleCount = options.samples ?? DEFAULT_RESAMPLE_COUNT;
  requireSampleCount(sampleCount, 'samples');
  const user = (options.movingPoints ?? []).map((m, i) => ({
    ...m,
    onA: checkFraction(m.onA, `movingPoints[${i}].onA`),
    onB: checkFraction(m.onB, `movingPoints[${i}].onB`),
  }));
  const measuredA = measureShape(a);
  const measuredOriginalB = measureShape(b);

  // Winding and start of B.
  let alignment: ReevesAlignment;
  if (options.alignment) {
    alignment = {
      startOnB: checkFraction(options.alignment.startOnB, 'alignment.startOnB'),
      reversed: options.alignment.reversed,
    };
  } else if (closed) {
    const search = alignClosedShapes(
      resampleByArcLength(measuredA, sampleCount),
      resampleByArcLength(measuredOriginalB, sampleCount),
    );
    alignment = { startOnB: search.offset / sampleCount, reversed: search.reversed };
  } else {
    alignment = { startOnB: 0, reversed: false };
  }
  const reversed = alignment.reversed;
  const measuredB: MeasuredShape = reversed ? measureShape(reverseShape(b)) : measuredOriginalB;
  // Fraction on the walked B of a fraction on B's own parametrization.
  const walked = (f: number): number => (reversed ? (closed ? wrap(1 - f) : 1 - f) : f);
  const own = walked; // the map is its own inverse

  interface Pair {
    onA: number;
    onB: number; // on walked B
    via: readonly Point2[];
    timing: DistanceTime;
    implicit: boolean;
  }
  const tolerance = MOVING_POINT_FRACTION_TOLERANCE;
  const pairs: Pair[] = user.map((m) => ({
    onA: closed ? wrap(m.onA) : clampUnit(m.onA),
    onB: walked(closed ? wrap(m.onB) : clampUnit(m.onB)),
    via: m.via ?? [],
    timing: m.timing ?? constantSpeed,
    implicit: false,
  }));
  pairs.sort((p, q) => p.onA - q.onA);
  for (let i = 1; i < pairs.length; i++) {
    if (pairs[i]!.onA - pairs[i - 1]!.onA <= tolerance) {
      return failure(
        'moving-point-order',
        `two moving points sit at one place of A (fraction ${pairs[i]!.onA})`,
      );
    }
  }
  if (closed) {
    if (pairs.length === 0) {
      pairs.push({
        onA: 0,
        onB: walked(wrap(alignment.startOnB)),
        via: [],
        timing: constantSpeed,
        implicit: true,
      });
    }
    const first = pairs[0]!.onB;
    let previous = 0;
    for (let i = 1; i < pairs.length; i++) {
      const d = wrap(pairs[i]!.onB - first);
      if (!(d > previous + tolerance) || d >= 1 - tolerance) {
        return failure(
          'moving-point-order',
          `moving points meet B in another order than A (point ${i} along A): their paths would cross`,
        );
      }
      previous = d;
    }
  } else {
    const startPair = pairs.length > 0 && pairs[0]!.onA <= tolerance ? pairs[0]! : null;
    const endPair =
      pairs.length > 0 && pairs[pairs.length - 1]!.onA >= 1 - tolerance
        ? pairs[pairs.length - 1]!
        : null;
    if (startPair && startPair.onB > tolerance) {
      return failure('unpaired-end', 'a moving point at the start of A must be at the start of B');
    }
    if (endPair && endPair.onB < 1 - tolerance) {
      return failure('unpaired-end', 'a moving point at the end of A must be at the end of B');
    }
    if (!startPair)
      pairs.unshift({ onA: 0, onB: 0, via: [], timing: constantSpeed, implicit: true });
    if (!endPair) pairs.push({ onA: 1, onB: 1, via: [], timing: constantSpeed, implicit: true });
    if (startPair) startPair.onA = 0;
    if (startPair) startPair.onB = 0;
    if (endPair) endPair.onA = 1;
    if (endPair) endPair.onB = 1;
    for (let i = 1; i < pairs.length; i++) {
      if (!(pairs[i]!.onB > pairs[i - 1]!.onB + tolerance)) {
        return failure(
          'moving-point-order',
          `moving points meet B in another order than A (point ${i} along A): their paths would cross`,
        );
      }
    }
  }

  const movingPoints = pairs.map((p) =>
    movingPointPath(
      pointAtFraction(measuredA, p.onA),
      pointAtFraction(measuredB, p.onB),
      p.via,
      p.timing,
      p.onA,
      own(p.onB),
      p.implicit,
    ),
  );

  // Patches between consecutive moving points (wrapping when closed).
  const patchCount = closed ? pairs.length : pairs.length - 1;
  const spans: { a0: number; spanA: number; b0: number; spanB: number }[] = [];
  for (let i = 0; i < patchCount; i++) {
    const p = pairs[i]!;
    const q = pairs[(i + 1) % pairs.length]!;
    const spanA = closed ? (patchCount === 1 ? 1 : wrap(q.onA - p.onA)) : q.onA - p.onA;
    const spanB = closed ? (patchCount === 1 ? 1 : wrap(q.onB - p.onB)) : q.onB - p.onB;
    spans.push({ a0: p.onA, spanA, b0: p.onB, spanB });
  }
  const counts = allocate(
    closed ? sampleCount : Math.max(sampleCount - 1, 1),
    spans.map((s) => s.spanA * measuredA.length + s.spanB * measuredB.length),
  );

  const patches: ReevesPatch[] = spans.map((span, i) => {
    const left = movingPoints[i]!;
    const right = movingPoints[(i + 1) % movingPoints.length]!;
    const n = counts[i]!;
    const samples: number[] = [];
    for (let j = 0; j < n; j++) samples.push(j / n);
    if (!closed && i === patchCount - 1 && sampleCount > 1) samples.push(1);
    // Piece ends exactly at the moving points' corners, so S meets D₀, D₁ to the last bit.
    const startA = left.position(0);
    const endA = right.position(0);
    const startB = left.position(1);
    const endB = right.position(1);
    return {
      leftPoint: i,
      rightPoint: (i + 1) % movingPoints.length,
      samples,
      bottom: (u: number) =>
        u <= 0 ? startA : u >= 1 ? endA : pointAtFraction(measuredA, span.a0 + u * span.spanA),
      top: (u: number) =>
        u <= 0 ? startB : u >= 1 ? endB : pointAtFraction(measuredB, span.b0 + u * span.spanB),
      left: (v: number) => left.position(v),
      right: (v: number) => right.position(v),
    };
  });

  // Time-independent data of every sample: u and both key-curve points.
  const table = patches.map((patch) => ({
    patch,
    u: patch.samples,
    bottom: patch.samples.map((u) => patch.bottom(u)),
    top: patch.samples.map((u) => patch.top(u)),
    c00: patch.bottom(0),
    c01: patch.bottom(1),
    c10: patch.top(0),
    c11: patch.top(1),
  }));
  const total = table.reduce((n, row) => n + row.u.length, 0);

  const checkTime = (v: number): number => {
    if (v !== v) throw new RangeError('time v must be a number, got NaN');
    return clampUnit(v);
  };

  return {
    ok: true,
    closed,
    alignment,
    movingPoints,
    patches,
    sampleCount: total,
    patchPoint(index: number, u: number, v: number): Point2 {
      const patch = patches[index];
      if (!patch) throw new RangeError(`no patch ${index} (the network has ${patches.length})`);
      const row = table[index]!;
      const uu = clampUnit(checkFraction(u, 'u'));
      const vv = checkTime(v);
      return blend(
        uu,
        vv,
        patch.bottom(uu),
        patch.top(uu),
        patch.left(vv),
        patch.right(vv),
        row.c00,
        row.c01,
        row.c10,
        row.c11,
      );
    },
    inbetween(v: number): KeyShape {
      const vv = checkTime(v);
      const sides = movingPoints.map((m) => m.position(vv));
      const points: Point2[] = [];
      for (let k = 0; k < table.length; k++) {
        const row = table[k]!;
        const d0 = sides[row.patch.leftPoint]!;
        const d1 = sides[row.patch.rightPoint]!;
        for (let j = 0; j < row.u.length; j++) {
          points.push(
            blend(
              row.u[j]!,
              vv,
              row.bottom[j]!,
              row.top[j]!,
              d0,
              d1,
              row.c00,
              row.c01,
              row.c10,
              row.c11,
            ),
          );
        }
      }
      return { kind: 'polyline', points, closed };
    },
    velocities(v: number): Point2[] {
      const vv = checkTime(v);
      const rates = movingPoints.map((m) => m.velocity(vv));
      const out: Point2[] = [];
      for (const row of table) {
        const e0 = rates[row.patch.leftPoint]!;
        const e1 = rates[row.patch.rightPoint]!;
        for (let j = 0; j < row.u.length; j++) {
          const u = row.u[j]!;
          const c0 = row.bottom[j]!;
          const c1 = row.top[j]!;
          // ∂S/∂v = C₁ − C₀ + (1 − u) D₀′ + u D₁′ − [(1 − u)(C₁(0) − C₀(0)) + u (C₁(1) − C₀(1))]
          out.push([
            c1[0] -
              c0[0] +
              (1 - u) * e0[0] +
              u * e1[0] -
              ((1 - u) * (row.c10[0] - row.c00[0]) + u * (row.c11[0] - row.c01[0])),
            c1[1] -
              c0[1] +
              (1 - u) * e0[1] +
              u * e1[1] -
              ((1 - u) * (row.c10[1] - row.c00[1]) + u * (row.c11[1] - row.c01[1])),
          ]);
        }
      }
      return out;
    },
  };
}
