/**
 * From the scene's descriptions to the core's objects: the Curve of a CurveSpec, its arc-length
 * parametrization, and the distance–time function of a SpeedSpec. Scenes are immutable, so each
 * result is cached per description object in a WeakMap: an unchanged curve costs nothing per
 * frame, an edited one (a new object) is rebuilt once, and dropped ones are collected.
 */
import type { Curve } from '../core/curves/curve';
import { createBezier } from '../core/curves/bezier';
import { createPolyline } from '../core/curves/polyline';
import type { DistanceTime } from '../core/speed/distance-time';
import { constantSpeed } from '../core/speed/constant-speed';
import { easeSine } from '../core/speed/ease-sine';
import { easeSineCruise } from '../core/speed/ease-sine-cruise';
import { easeParabolic } from '../core/speed/ease-parabolic';
import { generalDistanceTime } from '../core/speed/general-distance-time';
import { monotoneKeys } from '../core/speed/monotone-fix';
import { distance, type Vec3 } from '../core/vector';
import type { CurveSpec, SpeedSpec } from './scene';

/** What evaluation needs of an arc-length parametrization: s = G(u) and its inverse u = G⁻¹(s). */
export interface PathMeasure {
  /** Total arc length L in scene units. */
  readonly length: number;
  /** s = G(u) in scene units, u ∈ [0, 1] (clamped). */
  arcLengthAt(u: number): number;
  /** u = G⁻¹(s), s ∈ [0, L] (clamped). */
  parameterAt(s: number): number;
}

const ORIGIN: Vec3 = [0, 0, 0];
const curves = new WeakMap<CurveSpec, Curve>();
const measures = new WeakMap<CurveSpec, PathMeasure>();
const speeds = new WeakMap<SpeedSpec, DistanceTime>();

function buildCurve(spec: CurveSpec): Curve {
  const points = spec.points.length === 0 ? [ORIGIN] : spec.points;
  if (spec.type === 'bezier' && spec.bezier.mode === 'single') return createBezier(points);
  return createPolyline(points, spec.closed && points.length > 2);
}

/**
 * The Curve a spec describes (cached per spec object). An empty point list gives the constant
 * curve at the origin, so a freshly created curve can be evaluated before its first click.
 */
export function curveOf(spec: CurveSpec): Curve {
  let curve = curves.get(spec);
  if (curve === undefined) {
    curve = buildCurve(spec);
    curves.set(spec, curve);
  }
  return curve;
}

/** Samples of the chord-length table below. */
const TABLE_SEGMENTS = 512;

function buildMeasure(curve: Curve): PathMeasure {
  const lengths = new Float64Array(TABLE_SEGMENTS + 1);
  let previous = curve.point(0);
  for (let i = 1; i <= TABLE_SEGMENTS; i++) {
    const p = curve.point(i / TABLE_SEGMENTS);
    lengths[i] = lengths[i - 1]! + distance(previous, p);
    previous = p;
  }
  const length = lengths[TABLE_SEGMENTS]!;
  return {
    length,
    arcLengthAt(u) {
      const x = Math.min(1, Math.max(0, u)) * TABLE_SEGMENTS;
      const i = Math.min(TABLE_SEGMENTS - 1, Math.floor(x));
      return lengths[i]! + (lengths[i + 1]! - lengths[i]!) * (x - i);
    },
    parameterAt(s) {
      if (!(length > 0)) return 0;
      const target = Math.min(length, Math.max(0, s));
      let low = 0;
      let high = TABLE_SEGMENTS;
      while (high - low > 1) {
        const middle = (low + high) >> 1;
        if (lengths[middle]! < target) low = middle;
        else high = middle;
      }
      const span = lengths[high]! - lengths[low]!;
      const fraction = span > 0 ? (target - lengths[low]!) / span : 0;
      return (low + fraction) / TABLE_SEGMENTS;
    },
  };
}

/** The arc-length parametrization of a spec's curve (cached per spec object). */
export function measureOf(spec: CurveSpec): PathMeasure {
  let measure = measures.get(spec);
  if (measure === undefined) {
    measure = buildMeasure(curveOf(spec));
    measures.set(spec, measure);
  }
  return measure;
}

function buildSpeed(spec: SpeedSpec): DistanceTime {
  switch (spec.kind) {
    case 'constant':
      return constantSpeed;
    case 'sine':
      return easeSine;
    case 'sine-cruise':
      return easeSineCruise(spec.t1, spec.t2);
    case 'parabolic':
      return easeParabolic(spec.t1, spec.t2);
    case 'keys':
      return generalDistanceTime(spec.monotone ? monotoneKeys(spec.keys) : spec.keys);
    case 'css':
      return constantSpeed;
  }
}

/** The distance–time function s(t) a speed spec describes (cached per spec object). */
export function distanceTimeOf(spec: SpeedSpec): DistanceTime {
  let speed = speeds.get(spec);
  if (speed === undefined) {
    speed = buildSpeed(spec);
    speeds.set(spec, speed);
  }
  return speed;
}
