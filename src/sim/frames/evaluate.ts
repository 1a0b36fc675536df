/**
 * An object's orientation by its frame mode (issue 10): the core's `createObjectFrames` on the
 * object's curve, laid once per curve value and frame-spec value (memoPerValue), asked at the
 * object's arc length with its real speed (for banking) and its tilt at the frame.
 *
 * The body convention of the scene (evaluate.ts): forward +Z, up +Y. A core frame (T, N, B) maps
 * to it by Z → T, Y → N, X → N × T = −B, so an up-vector frame with world up is the original
 * facing (core `facingRotation`) up to round-off (tested to 1e-12).
 */
import {
  createObjectFrames,
  type FrameMode,
  type ObjectFrame,
  type ObjectFrames,
} from '../../core/frames';
import type { Frame, FrameModeStatus } from '../../core/frames';
import { fromRotationMatrix } from '../../core/rotation/rotation-matrix';
import { parametrizationOf } from '../build-curve';
import { memoPerValue } from '../memo';
import type { CurveSpec, FrameSpec, Quaternion, TiltKey } from '../scene';

/** Equal arc-length steps of the tables behind an object's frame (the core's default). */
export const OBJECT_FRAME_STEPS = 256;

const RADIANS_PER_DEGREE = Math.PI / 180;

/** The core mode of a frame spec (degrees to radians; only the fields the mode uses). */
export function coreFrameMode(spec: FrameSpec): FrameMode {
  switch (spec.mode) {
    case 'frenet':
    case 'rotation-method':
      return { kind: spec.mode };
    case 'rotation-minimizing':
      return { kind: 'rotation-minimizing', extraTurns: spec.extraTurns };
    case 'up-vector':
      return { kind: 'up-vector', up: spec.up };
    case 'banked':
      return {
        kind: 'banked',
        up: spec.up,
        lookAhead: spec.bank.lookAhead,
        scale: spec.bank.scale,
        limit: spec.bank.limitDegrees * RADIANS_PER_DEGREE,
        direction: spec.bank.direction,
      };
    case 'anticipating':
      return { kind: 'anticipating', lookAhead: spec.lookAhead, up: spec.up };
  }
}

const framesOf = memoPerValue((curve: CurveSpec) =>
  memoPerValue((spec: FrameSpec): ObjectFrames =>
    createObjectFrames(parametrizationOf(curve), coreFrameMode(spec), {
      steps: OBJECT_FRAME_STEPS,
      closed: curve.closed,
    }),
  ),
);

/** The object frames of a spec on a curve (cached per value). */
export const objectFramesOf = (curve: CurveSpec, spec: FrameSpec): ObjectFrames =>
  framesOf(curve)(spec);

/**
 * The tilt in degrees at `frame`: 0 without keys, the key's value with one, linear between keys
 * by frame with more (the end keys hold before the first and after the last).
 */
export function tiltAt(keys: readonly TiltKey[], frame: number): number {
  const first = keys[0];
  if (first === undefined) return 0;
  if (frame <= first.frame) return first.degrees;
  for (let i = 1; i < keys.length; i++) {
    const b = keys[i]!;
    if (frame <= b.frame) {
      const a = keys[i - 1]!;
      return a.degrees + ((b.degrees - a.degrees) * (frame - a.frame)) / (b.frame - a.frame);
    }
  }
  return keys[keys.length - 1]!.degrees;
}

/** The body orientation [w, x, y, z] of a core frame: +Z → T, +Y → N, +X → −B. */
export function bodyOrientation(frame: Frame): Quaternion {
  const { tangent: t, normal: n, binormal: b } = frame;
  return fromRotationMatrix([-b[0], n[0], t[0], -b[1], n[1], t[1], -b[2], n[2], t[2]]);
}

export interface FramedOrientation {
  readonly orientation: Quaternion;
  readonly frame: Frame;
  readonly status: FrameModeStatus;
  /** Bank angle in degrees (banked mode), else 0. */
  readonly bankDegrees: number;
  readonly tiltDegrees: number;
}

/**
 * The orientation of an object in frame mode `spec` at arc length s (scene units) on `curve`,
 * moving at `speed` (scene units per second) at timeline frame `frame` (for the tilt keys).
 */
export function framedOrientation(
  curve: CurveSpec,
  spec: FrameSpec,
  s: number,
  speed: number,
  frame: number,
): FramedOrientation {
  const tiltDegrees = tiltAt(spec.tilt, frame);
  const result: ObjectFrame = objectFramesOf(curve, spec).frameAt(s, {
    speed,
    tilt: tiltDegrees * RADIANS_PER_DEGREE,
  });
  return {
    orientation: bodyOrientation(result.frame),
    frame: result.frame,
    status: result.status,
    bankDegrees: result.bank / RADIANS_PER_DEGREE,
    tiltDegrees,
  };
}
