/**
 * From the scene's descriptions to the core's objects: the Curve of a CurveSpec, its arc-length
 * parametrization, and the distance–time function of a SpeedSpec. The scene's types match the
 * core's descriptions (SplineDescription, SpeedFunctionSpec) field by field, so they pass straight
 * in. Scenes are immutable, so each
 * result is cached per description object in a WeakMap: an unchanged curve costs nothing per
 * frame, an edited one (a new object) is rebuilt once, and dropped ones are collected.
 */
import {
  createArcLengthParametrization,
  type ArcLengthParametrization,
} from '../core/arc-length/parametrization';
import { createSpline, type SplineCurve } from '../core/curves/spline';
import type { DistanceTime } from '../core/speed/distance-time';
import { createDistanceTime } from '../core/speed/speed-function';
import type { CurveSpec, SpeedSpec } from './scene';

const curves = new WeakMap<CurveSpec, SplineCurve>();
const parametrizations = new WeakMap<CurveSpec, ArcLengthParametrization>();
const speeds = new WeakMap<SpeedSpec, DistanceTime>();

/**
 * The Curve a spec describes (core `createSpline`, cached per spec object). Short point lists
 * never throw: 0 points give the constant curve at the origin, 1 point the constant curve there,
 * too few for the family the nearest drawable curve; `fallback` on the result says what was
 * changed, for the editor to show. Non-finite numbers (only possible in an unvalidated scene)
 * raise a RangeError.
 */
export function curveOf(spec: CurveSpec): SplineCurve {
  let curve = curves.get(spec);
  if (curve === undefined) {
    curve = createSpline(spec);
    curves.set(spec, curve);
  }
  return curve;
}

/**
 * The arc-length parametrization of a spec's curve (core `createArcLengthParametrization` with
 * its default tolerance: |u(s) − exact| ≲ 1e-11, length to ~1e-15 relative), cached per spec
 * object, so the view and every object on the curve share one table. Pieces where the curve
 * stands still (a repeated point) get no cell in the core's table (s(u) stands still there).
 */
export function parametrizationOf(spec: CurveSpec): ArcLengthParametrization {
  let parametrization = parametrizations.get(spec);
  if (parametrization === undefined) {
    parametrization = createArcLengthParametrization(curveOf(spec));
    parametrizations.set(spec, parametrization);
  }
  return parametrization;
}

/**
 * The distance–time function s(t) a speed spec describes (core `createDistanceTime`, cached per
 * spec object): constant, sine, sine with a cruise, parabolic, keys (Fritsch–Carlson fixed when
 * `monotone`), or CSS cubic-bezier.
 */
export function distanceTimeOf(spec: SpeedSpec): DistanceTime {
  let speed = speeds.get(spec);
  if (speed === undefined) {
    speed = createDistanceTime(spec);
    speeds.set(spec, speed);
  }
  return speed;
}
