/**
 * "Where is every object at frame f": a pure function of the scene and the frame. For each moving
 * object the chain is the lecture's: frame → normalized time t = f / frames → distance fraction
 * s(t) from its distance–time function → arc length s · L → curve parameter u = G⁻¹(s · L) →
 * position P(u), tangent P′(u)/|P′(u)|, and an orientation (facing along the path, or
 * interpolated between orientation keys at their frames by the object's method).
 *
 * Accuracy: the position is the curve's at u(s), which the arc-length parametrization gives to
 * ≲ 1e-11 in u (build-curve.ts); the distance–time functions are exact to round-off. Everything
 * heavy (curve, parametrization, speed function, key interpolator) is cached per scene value, so
 * a frame costs one u(s) query, one point and one derivative per object.
 *
 * Also the curve-level pictures of the view: beads at equal Δu and at equal Δs.
 */
import { facingRotation } from '../core/rotation/facing-rotation';
import { interpolateKeys } from '../core/rotation/interpolate-keys';
import { arcLength, parameter, type ArcLength, type Parameter } from '../core/units';
import { normalize, type Vec3 } from '../core/vector';
import type { ArcLengthParametrization } from '../core/arc-length/parametrization';
import { curveOf, distanceTimeOf, parametrizationOf } from './build-curve';
import { memoPerValue } from './memo';
import { orientationAt as orientationByMethod, timedKeys } from './orientation/paths';
import type {
  CurveSpec,
  MovingObject,
  OrientationSpec,
  Quaternion,
  Scene,
  Timeline,
} from './scene';
import { surfaceOrientation } from './surface/frame';
import { timelinePosition } from './timeline';
import { framedOrientation } from './frames/evaluate';
import type { FrameModeStatus } from '../core/frames';

export interface OrientationGhosts {
  readonly lerp: Quaternion;
  readonly nlerp: Quaternion;
  readonly slerp: Quaternion;
}

export interface EvaluatedObject {
  readonly id: string;
  readonly curveId: string;
  /** Normalized time t ∈ [0, 1] of the object's distance–time function. */
  readonly time: number;
  /** Distance travelled as a fraction of the path length, s(t) (in [0, 1] for every ease). */
  readonly distanceFraction: number;
  /** Arc length travelled from the start of the curve, in scene units. */
  readonly s: ArcLength;
  /** The curve parameter at that arc length. */
  readonly u: Parameter;
  readonly position: Vec3;
  /** Unit tangent P′(u)/|P′(u)|; at a cusp or on a constant curve, see `tangentAt`. */
  readonly tangent: Vec3;
  /** Speed along the path in scene units per second: v(t) · L / T. */
  readonly speed: number;
  /** Unit quaternion [w, x, y, z] taking the object's body axes (forward +Z, up +Y) to the world. */
  readonly orientation: Quaternion;
  /**
   * Ghost orientations by lerp, nlerp and slerp, when the object asks for ghosts and has keys
   * (lerp's not normalized: it leaves the unit sphere, which is the point of showing it).
   */
  readonly ghosts: OrientationGhosts | null;
  /**
   * With a frame mode (`object.frame`, orientation mode 'tangent'): the core's status there and
   * the bank and tilt in degrees; absent for the original facing and for keys.
   */
  readonly framing?: {
    readonly status: FrameModeStatus;
    readonly bankDegrees: number;
    readonly tiltDegrees: number;
  };
}

export interface EvaluatedScene {
  /** The frame evaluated, after wrapping (looping timeline) or clamping. */
  readonly frame: number;
  /** One entry per scene object, in the order of `scene.objects`. */
  readonly objects: readonly EvaluatedObject[];
}

const FORWARD: Vec3 = [0, 0, 1];

/**
 * Unit tangent at u. Where P′(u) vanishes (a cusp, a repeated point) the direction of P″(u) is
 * the limit of the tangent from the right (P′(u + h) ≈ h P″(u)); if that vanishes too (a constant
 * curve) the body's forward axis +Z is used.
 */
export function tangentAt(spec: CurveSpec, u: number): Vec3 {
  const curve = curveOf(spec);
  return (
    normalize(curve.firstDerivative(u), 0) ?? normalize(curve.secondDerivative(u), 0) ?? FORWARD
  );
}

/**
 * u(s), exact at the ends: s ≤ 0 is u = 0 and s ≥ L is u = 1, so an object at the start or the
 * end of its motion is exactly at the curve's first or last point (the table's inversion is
 * within its ~1e-11 bound there, not bit-exact).
 */
function parameterAt(measure: ArcLengthParametrization, s: number): Parameter {
  if (!(s > 0)) return parameter(0);
  if (s >= measure.length) return parameter(1);
  return measure.parameterAtArcLength(arcLength(s));
}

/** The curve of an object; a dangling curveId (only possible in unvalidated input) gives null. */
function curveSpecOf(scene: Scene, object: MovingObject): CurveSpec | null {
  return scene.curves.find((curve) => curve.id === object.curveId) ?? null;
}

/**
 * The orientation at `frame`: in 'keys' mode with at least one key, the keys interpolated by the
 * spec's method (core `interpolateKeys`; before the first key and after the last the end key
 * holds), otherwise facing along the tangent (core `facingRotation`). Always a unit quaternion:
 * the rotation of sim/orientation/paths.ts `orientationAt`, the one the orientation views draw
 * (lerp's chord, which leaves the unit sphere, normalized, with the core's one fallback where it
 * passes through 0); the raw chord is in the ghosts, where the lecture's point is shown.
 */
function orientationAt(spec: OrientationSpec, frame: number, tangent: Vec3): Quaternion {
  const keyed = spec.mode === 'keys' ? orientationByMethod(spec, frame, spec.method) : null;
  return keyed === null ? facingRotation(tangent) : keyed.rotation;
}

function ghostsAt(spec: OrientationSpec, frame: number): OrientationGhosts | null {
  if (!spec.ghosts || spec.mode !== 'keys' || spec.keys.length === 0) return null;
  const keys = timedKeys(spec);
  const options = { longPath: spec.longPath };
  return {
    lerp: interpolateKeys(keys, frame, 'lerp', options),
    nlerp: interpolateKeys(keys, frame, 'nlerp', options),
    slerp: interpolateKeys(keys, frame, 'slerp', options),
  };
}

/**
 * One object at a frame of the timeline (the frame is wrapped or clamped like `evaluateScene`).
 * The scene is expected to be valid (schema.ts); an object whose curve is missing stands still
 * at the origin.
 */
export function evaluateObject(scene: Scene, object: MovingObject, frame: number): EvaluatedObject {
  const at = timelinePosition(scene.timeline, frame);
  return evaluateAt(scene, object, at, scene.timeline);
}

function evaluateAt(
  scene: Scene,
  object: MovingObject,
  frame: number,
  timeline: Timeline,
): EvaluatedObject {
  const time = frame / timeline.frames;
  const spec = curveSpecOf(scene, object);
  const ease = distanceTimeOf(object.speed);
  const distanceFraction = ease.position(time);
  if (spec === null) {
    return {
      id: object.id,
      curveId: object.curveId,
      time,
      distanceFraction,
      s: arcLength(0),
      u: parameter(0),
      position: [0, 0, 0],
      tangent: FORWARD,
      speed: 0,
      orientation: orientationAt(object.orientation, frame, FORWARD),
      ghosts: ghostsAt(object.orientation, frame),
    };
  }
  const curve = curveOf(spec);
  const measure = parametrizationOf(spec);
  // s(t) of a keyed curve may leave [0, 1] between keys (an overshoot); the path ends there.
  const s = Math.min(measure.length, Math.max(0, distanceFraction * measure.length));
  const u = parameterAt(measure, s);
  const tangent = tangentAt(spec, u);
  const duration = timeline.frames / timeline.fps;
  const speed = (ease.velocity(time) * measure.length) / duration;
  const framed =
    object.frame !== undefined && object.orientation.mode === 'tangent'
      ? framedOrientation(spec, object.frame, s, speed, frame)
      : null;
  const position = curve.point(u);
  // On the surface's path curve (issue 11) the up vector is the surface normal (sim/surface).
  const onSurface =
    framed === null && object.orientation.mode === 'tangent'
      ? surfaceOrientation(scene, spec.id, position, tangent)
      : null;
  return {
    id: object.id,
    curveId: object.curveId,
    time,
    distanceFraction,
    s: arcLength(s),
    u,
    position,
    tangent,
    speed,
    orientation:
      framed?.orientation ?? onSurface ?? orientationAt(object.orientation, frame, tangent),
    ghosts: ghostsAt(object.orientation, frame),
    ...(framed === null
      ? {}
      : {
          framing: {
            status: framed.status,
            bankDegrees: framed.bankDegrees,
            tiltDegrees: framed.tiltDegrees,
          },
        }),
  };
}

/**
 * Every object of the scene at `frame` (fractional frames are fine: playback runs between
 * frames). A looping timeline wraps frames beyond the end, a non-looping one clamps them
 * (timeline.ts `timelinePosition`).
 */
export function evaluateScene(scene: Scene, frame: number): EvaluatedScene {
  const at = timelinePosition(scene.timeline, frame);
  return {
    frame: at,
    objects: scene.objects.map((object) => evaluateAt(scene, object, at, scene.timeline)),
  };
}

export interface Beads {
  /** Points at equal steps of the curve parameter, Δu = 1/(n − 1) (1/n on a closed curve). */
  readonly equalU: readonly Vec3[];
  /** Points at equal steps of arc length, Δs = L/(n − 1) (L/n on a closed curve). */
  readonly equalS: readonly Vec3[];
}

const beadsByCount = memoPerValue((_spec: CurveSpec) => new Map<number, Beads>());

/**
 * The lecture's first picture: `count` beads at equal Δu and `count` at equal Δs, both including
 * the start and (on an open curve) the end. A closed curve's end is its start, so the beads there
 * divide the loop into `count` equal steps instead. Cached per spec object and count.
 */
export function beadsOfCurve(spec: CurveSpec, count: number): Beads {
  const byCount = beadsByCount(spec);
  const cached = byCount.get(count);
  if (cached !== undefined) return cached;
  const curve = curveOf(spec);
  const measure = parametrizationOf(spec);
  const steps = spec.closed ? count : count - 1;
  const equalU: Vec3[] = [];
  const equalS: Vec3[] = [];
  for (let i = 0; i < count; i++) {
    const fraction = steps > 0 ? i / steps : 0;
    equalU.push(curve.point(fraction));
    equalS.push(curve.point(parameterAt(measure, fraction * measure.length)));
  }
  const beads = { equalU, equalS };
  byCount.set(count, beads);
  return beads;
}
