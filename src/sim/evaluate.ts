/**
 * "Where is every object at frame f": a pure function of the scene and the frame. For each moving
 * object the chain is the lecture's: frame → normalized time t = f / frames → distance fraction
 * s(t) from its distance–time function → arc length s · L → curve parameter u = G⁻¹(s · L) →
 * position P(u), tangent P′(u)/|P′(u)|, and an orientation (facing along the path, or
 * interpolated between orientation keys).
 *
 * Also the curve-level pictures of the view: beads at equal Δu and at equal Δs.
 */
import { arcLength, parameter, type ArcLength, type Parameter } from '../core/units';
import { normalize, type Vec3 } from '../core/vector';
import { curveOf, distanceTimeOf, measureOf } from './build-curve';
import type { CurveSpec, MovingObject, Quaternion, Scene, Timeline } from './scene';
import { timelinePosition } from './timeline';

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
  /** Ghost orientations by lerp, nlerp and slerp, when the object asks for ghosts and has keys. */
  readonly ghosts: OrientationGhosts | null;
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
 * The rotation taking the body's forward axis +Z to the direction `forward` with no roll: a
 * pitch about X (tilting +Z up or down to the direction's elevation) followed by a yaw about Y
 * (turning it to the direction's heading). The body's X axis stays horizontal and its Y axis in
 * the vertical plane of the tangent: the lecture's "up vector in the wy plane". For a vertical
 * direction the heading is undefined and yaw 0 is taken (the object faces up or down without
 * turning). Exact up to round-off.
 */
export function facingRotation(forward: Vec3): Quaternion {
  const horizontal = Math.sqrt(forward[0] * forward[0] + forward[2] * forward[2]);
  const pitch = Math.atan2(-forward[1], horizontal);
  const yaw = horizontal > 0 ? Math.atan2(forward[0], forward[2]) : 0;
  // The Hamilton product [cos(y/2), 0, sin(y/2), 0] · [cos(p/2), sin(p/2), 0, 0], multiplied out.
  const cy = Math.cos(yaw / 2);
  const sy = Math.sin(yaw / 2);
  const cp = Math.cos(pitch / 2);
  const sp = Math.sin(pitch / 2);
  return [cy * cp, cy * sp, sy * cp, -sy * sp];
}

/** The curve of an object; a dangling curveId (only possible in unvalidated input) gives null. */
function curveSpecOf(scene: Scene, object: MovingObject): CurveSpec | null {
  return scene.curves.find((curve) => curve.id === object.curveId) ?? null;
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
      orientation: [1, 0, 0, 0],
      ghosts: null,
    };
  }
  const curve = curveOf(spec);
  const measure = measureOf(spec);
  const s = Math.min(measure.length, Math.max(0, distanceFraction * measure.length));
  const u = measure.parameterAt(s);
  const tangent = tangentAt(spec, u);
  const duration = timeline.frames / timeline.fps;
  return {
    id: object.id,
    curveId: object.curveId,
    time,
    distanceFraction,
    s: arcLength(s),
    u: parameter(u),
    position: curve.point(u),
    tangent,
    speed: (ease.velocity(time) * measure.length) / duration,
    orientation: facingRotation(tangent),
    ghosts: null,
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

const beadCache = new WeakMap<CurveSpec, Map<number, Beads>>();

/**
 * The lecture's first picture: `count` beads at equal Δu and `count` at equal Δs, both including
 * the start and (on an open curve) the end. A closed curve's end is its start, so the beads there
 * divide the loop into `count` equal steps instead. Cached per spec object and count.
 */
export function beadsOfCurve(spec: CurveSpec, count: number): Beads {
  let byCount = beadCache.get(spec);
  if (byCount === undefined) {
    byCount = new Map();
    beadCache.set(spec, byCount);
  }
  const cached = byCount.get(count);
  if (cached !== undefined) return cached;
  const curve = curveOf(spec);
  const measure = measureOf(spec);
  const steps = spec.closed ? count : count - 1;
  const equalU: Vec3[] = [];
  const equalS: Vec3[] = [];
  for (let i = 0; i < count; i++) {
    const fraction = steps > 0 ? i / steps : 0;
    equalU.push(curve.point(fraction));
    equalS.push(curve.point(measure.parameterAt(fraction * measure.length)));
  }
  const beads = { equalU, equalS };
  byCount.set(count, beads);
  return beads;
}
