/**
 * Cameras at a frame of the timeline (issue 10): the camera's arc length from its own
 * distance–time function, its center of interest by its mode (an object of the scene is evaluated
 * at the same frame), its up reference and tilt, through core/camera `cameraOnPath`.
 *
 * Damping (optional) filters the COI: from frame 0 (where it starts on its target) it is advanced
 * one timeline frame at a time by core `dampTowards` (frame-rate independent), the damped COIs at
 * whole frames cached per scene value; a fractional frame takes one more partial step. A looping
 * timeline starts the damping again at frame 0.
 *
 * Degenerate cases take the core's fallbacks with the frame one timeline frame earlier as
 * `previous` ("keep the previous roll"), and report the status for the panel.
 */
import {
  cameraOnPath,
  cameraOrientation,
  dampTowards,
  sampledAngularSpeed,
  type CameraFrame,
  type CameraStatus,
  type CenterOfInterestMode,
  type UpMode,
} from '../../core/camera';
import type { Vec3 } from '../../core/vector';
import { distanceTimeOf, parametrizationOf } from '../build-curve';
import { evaluateObject } from '../evaluate';
import { memoPerValue } from '../memo';
import type { CameraSpec, Quaternion, Scene } from '../scene';
import { timelinePosition } from '../timeline';

const RADIANS_PER_DEGREE = Math.PI / 180;

export interface EvaluatedCamera {
  readonly id: string;
  readonly position: Vec3;
  readonly centerOfInterest: Vec3;
  readonly frame: CameraFrame;
  /** three.js camera orientation [w, x, y, z] (x right, y up, looking along −z). */
  readonly orientation: Quaternion;
  readonly status: CameraStatus;
  readonly fovDegrees: number;
  readonly view: CameraSpec['view'];
}

/** What the panel says for each status (the core's fallbacks in words). */
export const CAMERA_STATUS_TEXT: Readonly<Record<CameraStatus, string>> = {
  ok: 'ok',
  'center-of-interest-at-camera': 'center of interest at the camera — keeping the previous view',
  'view-parallel-to-up': 'view along up — keeping the previous roll',
  'zero-length-path': 'the path has zero length — looking at its one point',
};

function centerOfInterestMode(scene: Scene, camera: CameraSpec): CenterOfInterestMode {
  const coi = camera.centerOfInterest;
  switch (coi.kind) {
    case 'fixed':
    case 'ahead':
    case 'barycenter':
      return coi.kind === 'ahead'
        ? { kind: 'ahead', lookAhead: coi.lookAhead }
        : coi.kind === 'fixed'
          ? { kind: 'fixed', point: coi.point }
          : { kind: 'barycenter', spacing: coi.spacing, count: coi.count };
    case 'object': {
      const object = scene.objects.find((o) => o.id === coi.objectId);
      if (object === undefined) return { kind: 'fixed', point: [0, 0, 0] };
      return {
        kind: 'object',
        position: (seconds) => evaluateObject(scene, object, seconds * scene.timeline.fps).position,
      };
    }
    case 'path': {
      const curve = scene.curves.find((c) => c.id === coi.curveId);
      if (curve === undefined) return { kind: 'fixed', point: [0, 0, 0] };
      return {
        kind: 'path',
        path: parametrizationOf(curve),
        distanceTime: distanceTimeOf(coi.speed),
      };
    }
  }
}

function upMode(scene: Scene, camera: CameraSpec): UpMode {
  const up = camera.up;
  if (up.kind === 'world-y') return { kind: 'world-y' };
  if (up.kind === 'vector') return { kind: 'vector', up: up.up };
  const curve = scene.curves.find((c) => c.id === up.curveId);
  return curve === undefined
    ? { kind: 'world-y' }
    : { kind: 'path', path: parametrizationOf(curve) };
}

interface Placement {
  readonly spec: CameraSpec;
  readonly time: number;
  readonly seconds: number;
  readonly s: number;
}

function placement(scene: Scene, camera: CameraSpec, frame: number): Placement | null {
  const curve = scene.curves.find((c) => c.id === camera.curveId);
  if (curve === undefined) return null;
  const path = parametrizationOf(curve);
  const time = frame / scene.timeline.frames;
  const fraction = distanceTimeOf(camera.speed).position(time);
  const s = Math.min(path.length, Math.max(0, fraction * path.length));
  return { spec: camera, time, seconds: frame / scene.timeline.fps, s };
}

/** The undamped COI of a camera at a frame (already wrapped or clamped). */
function targetAt(scene: Scene, camera: CameraSpec, frame: number): Vec3 {
  const at = placement(scene, camera, frame);
  if (at === null) return [0, 0, 0];
  const curve = scene.curves.find((c) => c.id === camera.curveId)!;
  return cameraOnPath({
    path: parametrizationOf(curve),
    s: at.s,
    time: at.time,
    seconds: at.seconds,
    centerOfInterest: centerOfInterestMode(scene, camera),
    closed: curve.closed,
  }).centerOfInterest;
}

const dampedTracks = memoPerValue((_scene: Scene) => new Map<string, Vec3[]>());

/** The damped COI at `frame` (see the module comment). */
function dampedTarget(scene: Scene, camera: CameraSpec, frame: number): Vec3 {
  const tracks = dampedTracks(scene);
  let track = tracks.get(camera.id);
  if (track === undefined) {
    track = [targetAt(scene, camera, 0)];
    tracks.set(camera.id, track);
  }
  const dt = 1 / scene.timeline.fps;
  const whole = Math.floor(frame);
  for (let k = track.length; k <= whole; k++) {
    track.push(
      dampTowards(
        track[k - 1]!,
        targetAt(scene, camera, k - 1),
        targetAt(scene, camera, k),
        dt,
        camera.damping,
      ),
    );
  }
  const base = track[whole]!;
  const rest = frame - whole;
  if (rest === 0) return base;
  return dampTowards(
    base,
    targetAt(scene, camera, whole),
    targetAt(scene, camera, frame),
    rest * dt,
    camera.damping,
  );
}

function evaluateAt(
  scene: Scene,
  camera: CameraSpec,
  frame: number,
  previous: CameraFrame | undefined,
): EvaluatedCamera {
  const curve = scene.curves.find((c) => c.id === camera.curveId);
  const at = placement(scene, camera, frame);
  const coiMode: CenterOfInterestMode =
    camera.damping > 0
      ? { kind: 'fixed', point: dampedTarget(scene, camera, frame) }
      : centerOfInterestMode(scene, camera);
  const result =
    curve === undefined || at === null
      ? null
      : cameraOnPath({
          path: parametrizationOf(curve),
          s: at.s,
          time: at.time,
          seconds: at.seconds,
          centerOfInterest: coiMode,
          up: upMode(scene, camera),
          tilt: camera.tiltDegrees * RADIANS_PER_DEGREE,
          closed: curve.closed,
          ...(previous ? { previous } : {}),
        });
  const frameOf: CameraFrame = result?.frame ?? {
    position: [0, 0, 0],
    view: [0, 0, -1],
    up: [0, 1, 0],
    right: [1, 0, 0],
  };
  return {
    id: camera.id,
    position: frameOf.position,
    centerOfInterest: result?.centerOfInterest ?? [0, 0, -1],
    frame: frameOf,
    orientation: cameraOrientation(frameOf),
    status: result?.status ?? 'zero-length-path',
    fovDegrees: camera.fovDegrees,
    view: camera.view,
  };
}

/**
 * One camera at a frame of the timeline (wrapped or clamped like the objects). Where the core
 * falls back (view along up, COI at the camera) the frame one timeline frame earlier is its
 * `previous`.
 */
export function evaluateCamera(scene: Scene, camera: CameraSpec, frame: number): EvaluatedCamera {
  const at = timelinePosition(scene.timeline, frame);
  const first = evaluateAt(scene, camera, at, undefined);
  if (first.status !== 'view-parallel-to-up' && first.status !== 'center-of-interest-at-camera') {
    return first;
  }
  if (at < 1) return first;
  const previous = evaluateAt(scene, camera, at - 1, undefined).frame;
  return evaluateAt(scene, camera, at, previous);
}

/** Every camera of the scene at `frame`, in scene order. */
export function evaluateCameras(scene: Scene, frame: number): EvaluatedCamera[] {
  return (scene.cameras ?? []).map((camera) => evaluateCamera(scene, camera, frame));
}

/** The camera whose view is shown (the first not 'off'), or null. */
export function shownCamera(scene: Scene): CameraSpec | null {
  return (scene.cameras ?? []).find((camera) => camera.view !== 'off') ?? null;
}

/** Samples of the angular-speed plot over the timeline: at most this many intervals. */
export const ANGULAR_SPEED_SAMPLES = 600;

const angularSpeeds = memoPerValue(
  (_scene: Scene) => new Map<string, { time: number; degreesPerSecond: number }[]>(),
);

/**
 * The view's angular speed (°/s) over the timeline (the lecture's fly-near effect): core
 * `sampledAngularSpeed` of the views at every frame (every k-th for long timelines, at most
 * ANGULAR_SPEED_SAMPLES intervals), each at the midpoint of its interval, in seconds.
 */
export function angularSpeedSeries(
  scene: Scene,
  camera: CameraSpec,
): readonly { time: number; degreesPerSecond: number }[] {
  const cache = angularSpeeds(scene);
  const cached = cache.get(camera.id);
  if (cached !== undefined) return cached;
  const frames = scene.timeline.frames;
  const count = Math.min(frames, ANGULAR_SPEED_SAMPLES);
  const views: Vec3[] = [];
  const times: number[] = [];
  for (let i = 0; i <= count; i++) {
    const frame = (i / count) * frames;
    views.push(evaluateAt(scene, camera, frame, undefined).frame.view);
    times.push(frame / scene.timeline.fps);
  }
  const series = sampledAngularSpeed(views, times).map((p) => ({
    time: p.time,
    degreesPerSecond: p.degreesPerSecond as number,
  }));
  cache.set(camera.id, series);
  return series;
}
