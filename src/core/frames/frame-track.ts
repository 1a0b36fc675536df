/**
 * A frame method laid along a whole path once, then asked for the frame at any arc length s:
 * what the app evaluates per animation frame, and the frames at equal arc-length steps it draws
 * as ribbons or axis ticks (`frames`). One entry point for every method of this folder that
 * depends on the path's history (Frenet with its fix, the rotation method, the rotation-minimizing
 * frame with its seam spread on a closed path) and for the up-vector frame.
 */
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import { fromUnitVectors } from '../rotation/unit-vectors';
import { rotateVectorUnchecked } from '../rotation/rotate-vector';
import { slerp } from '../rotation/slerp';
import { requireFinite } from '../errors';
import type { Radians } from '../units';
import type { Vec3 } from '../vector';
import { closeFrames } from './closed';
import { doubleReflectionFrames, doubleReflectionStep } from './double-reflection';
import {
  frameFromTangentAndNormal,
  frameOrientation,
  rollFrame,
  type Frame,
  type FrameSample,
} from './frame';
import {
  curvatureJumps,
  frenetFrame,
  frenetFrames,
  type CurvatureJump,
  type FrenetFrames,
} from './frenet';
import { rotationMethodFrames } from './rotation-method';
import { samplePath, samplePathAt, type PathSample } from './samples';
import { upVectorFrame, upVectorFrames } from './up-vector';

export type FrameMethod = 'frenet' | 'rotation-method' | 'rotation-minimizing' | 'up-vector';
export const FRAME_METHODS: readonly FrameMethod[] = [
  'frenet',
  'rotation-method',
  'rotation-minimizing',
  'up-vector',
];

export interface FrameTrackOptions {
  readonly method: FrameMethod;
  /** Equal arc-length steps of the table (integer ≥ 1, default 256). */
  readonly steps?: number;
  /** The path is closed: the rotation-minimizing frame's seam is spread (see `closeFrames`). */
  readonly closed?: boolean;
  /** Extra full turns spread with the seam (integer, default 0). */
  readonly extraTurns?: number;
  /** First normal of the transported methods (default `perpendicularNormal(T₀)`). */
  readonly initialNormal?: Vec3;
  /** Up vector of the 'up-vector' method (default world y). */
  readonly up?: Vec3;
}

export interface FrameTrack {
  readonly method: FrameMethod;
  readonly samples: readonly PathSample[];
  /** The frames at the samples (s_i = i·L/steps), closed where asked: for ribbons and ticks. */
  readonly frames: readonly FrameSample[];
  /** Seam angle of the rotation-minimizing frame before spreading, on a closed path; else null. */
  readonly seamAngle: Radians | null;
  /** Frenet's report (undefined runs, flips), for the 'frenet' method; else null. */
  readonly frenet: FrenetFrames | null;
  /** The curvature-vector jumps at the curve's joints (every method: they are the path's). */
  readonly curvatureJumps: readonly CurvatureJump[];
  /** The frame at arc length s (clamped to [0, L]; NaN raises RangeError). */
  frameAt(s: number): FrameSample;
}

/**
 * Lay a frame method along the path (cost: `steps` + 1 evaluations of P, P′, P″).
 *
 * `frameAt(s)` between samples sᵢ ≤ s < sᵢ₊₁ continues from sample i with the exact P, T at s:
 * - 'rotation-minimizing': one double-reflection step (local error O(h⁵)), plus the seam roll
 *   α(s) on a closed path, so frameAt(sᵢ) equals frames[i] and the motion is as accurate as the
 *   table (order 4);
 * - 'rotation-method': one rotation step from Tᵢ to T(s);
 * - 'frenet': the exact Frenet frame where it is defined at s and at both neighbouring samples;
 *   inside or beside an undefined run, the slerp of the two neighbouring frames turned onto T(s);
 * - 'up-vector': exact at s (the previous sample's frame is the fallback).
 */
export function createFrameTrack(
  path: ArcLengthParametrization,
  options: FrameTrackOptions,
): FrameTrack {
  const steps = options.steps ?? 256;
  const samples = samplePath(path, steps);
  const L = path.length as number;
  const h = L / steps;
  const positions = samples.map((p) => p.position);
  const tangents = samples.map((p) => p.tangent);
  const up = options.up ?? [0, 1, 0];
  const jumps = curvatureJumps(path);
  const place = (p: PathSample, f: Frame): FrameSample => ({
    s: p.s,
    u: p.u,
    position: p.position,
    tangent: f.tangent,
    normal: f.normal,
    binormal: f.binormal,
  });
  const indexOf = (s: number): number => {
    if (!(h > 0)) return 0;
    const i = Math.floor(s / h);
    return i < 0 ? 0 : i >= steps ? steps - 1 : i;
  };
  const clampS = (s: number): number => {
    requireFinite(s, 's');
    return s < 0 ? 0 : s > L ? L : s;
  };

  if (options.method === 'rotation-minimizing') {
    const raw = doubleReflectionFrames(positions, tangents, options.initialNormal);
    const open = samples.map((p, i) => place(p, raw[i] as Frame));
    const closed = options.closed
      ? closeFrames(open, { extraTurns: options.extraTurns ?? 0 })
      : null;
    const spreadRate = closed && L > 0 ? closed.spreadAngle / L : 0;
    return {
      method: 'rotation-minimizing',
      samples,
      frames: closed ? closed.frames : open,
      seamAngle: closed ? closed.seamAngle : null,
      frenet: null,
      curvatureJumps: jumps,
      frameAt(s) {
        const at = samplePathAt(path, clampS(s));
        const i = indexOf(at.s);
        const from = samples[i] as PathSample;
        const reference = doubleReflectionStep(
          from.position,
          from.tangent,
          (raw[i] as Frame).normal,
          at.position,
          at.tangent,
        );
        const frame = frameFromTangentAndNormal(at.tangent, reference) ?? (raw[i] as Frame);
        return place(at, spreadRate === 0 ? frame : rollFrame(frame, spreadRate * at.s));
      },
    };
  }

  if (options.method === 'rotation-method') {
    const raw = rotationMethodFrames(tangents, options.initialNormal);
    return {
      method: 'rotation-method',
      samples,
      frames: samples.map((p, i) => place(p, raw[i] as Frame)),
      seamAngle: null,
      frenet: null,
      curvatureJumps: jumps,
      frameAt(s) {
        const at = samplePathAt(path, clampS(s));
        const i = indexOf(at.s);
        const from = raw[i] as Frame;
        const turned = rotationMethodFrames([from.tangent, at.tangent], from.normal)[1] as Frame;
        return place(at, turned);
      },
    };
  }

  if (options.method === 'up-vector') {
    const raw = upVectorFrames(tangents, up);
    return {
      method: 'up-vector',
      samples,
      frames: samples.map((p, i) => place(p, (raw[i] as { frame: Frame }).frame)),
      seamAngle: null,
      frenet: null,
      curvatureJumps: jumps,
      frameAt(s) {
        const at = samplePathAt(path, clampS(s));
        const previous = (raw[indexOf(at.s)] as { frame: Frame }).frame;
        return place(at, upVectorFrame(at.tangent, up, previous).frame);
      },
    };
  }

  const report = frenetFrames(samples, L);
  return {
    method: 'frenet',
    samples,
    frames: report.frames,
    seamAngle: null,
    frenet: report,
    curvatureJumps: jumps,
    frameAt(s) {
      const at = samplePathAt(path, clampS(s));
      const i = indexOf(at.s);
      const exact = frenetFrame(at.firstDerivative, at.secondDerivative, L);
      if (exact && report.defined[i] && report.defined[i + 1]) return place(at, exact);
      const a = report.frames[i] as FrameSample;
      const b = report.frames[Math.min(i + 1, steps)] as FrameSample;
      const fraction = b.s > a.s ? (at.s - a.s) / (b.s - a.s) : 0;
      const q = slerp(frameOrientation(a), frameOrientation(b), fraction);
      const tangent = rotateVectorUnchecked(q, [1, 0, 0]);
      const normal = rotateVectorUnchecked(q, [0, 1, 0]);
      const onto = rotateVectorUnchecked(fromUnitVectors(tangent, at.tangent), normal);
      return place(at, frameFromTangentAndNormal(at.tangent, onto) ?? a);
    },
  };
}
