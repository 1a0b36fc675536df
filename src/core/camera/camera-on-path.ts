/**
 * One call for the app's per-frame evaluation of a camera on a path: its position P(s), its COI
 * by mode, its up by mode, tilt, and the previous frame as the fallback. Pure: the previous frame
 * is passed in, nothing is remembered here.
 */
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import { requireFinite } from '../errors';
import { pointAt } from '../frames/samples';
import type { Vec3 } from '../vector';
import {
  cameraFrame,
  upReference,
  type CameraFrame,
  type CameraStatus,
  type UpMode,
} from './camera-frame';
import { centerOfInterest, type CenterOfInterestMode } from './center-of-interest';

export interface CameraOnPathInput {
  readonly path: ArcLengthParametrization;
  /** Arc length of the camera on its path (scene units; clamped to [0, L]). */
  readonly s: number;
  /** Normalized time t ∈ [0, 1] and seconds (see `CameraContext`). */
  readonly time: number;
  readonly seconds: number;
  readonly centerOfInterest: CenterOfInterestMode;
  readonly up?: UpMode;
  readonly tilt?: number;
  readonly closed?: boolean;
  readonly previous?: CameraFrame;
}

export interface CameraOnPath {
  readonly frame: CameraFrame;
  readonly centerOfInterest: Vec3;
  readonly status: CameraStatus;
}

/**
 * The camera frame at s (see `cameraFrame` for the formulas and fallbacks). Status
 * 'zero-length-path' where the COI mode needed the camera's path and it has length 0 (the camera
 * then also sits on its COI; the previous view is kept). The scene size of the degenerate test is
 * the path's length (or 1 for a path of length 0). NaN or ±Infinity in s, time or seconds raises a
 * RangeError.
 */
export function cameraOnPath(input: CameraOnPathInput): CameraOnPath {
  requireFinite(input.s, 's');
  requireFinite(input.time, 'time');
  requireFinite(input.seconds, 'seconds');
  const L = input.path.length as number;
  const s = input.s < 0 ? 0 : input.s > L ? L : input.s;
  const position = pointAt(input.path, s);
  const coi = centerOfInterest(input.centerOfInterest, {
    path: input.path,
    s,
    time: input.time,
    seconds: input.seconds,
    closed: input.closed ?? false,
  });
  const up = upReference(input.up ?? { kind: 'world-y' }, position, L > 0 ? s / L : 0);
  const result = cameraFrame(position, coi.point, {
    up,
    tilt: input.tilt ?? 0,
    ...(input.previous ? { previous: input.previous } : {}),
    sceneSize: L > 0 ? L : 1,
  });
  return {
    frame: result.frame,
    centerOfInterest: coi.point,
    status: coi.zeroLengthPath ? 'zero-length-path' : result.status,
  };
}
