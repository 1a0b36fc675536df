/**
 * The Frenet frame exactly as the lecture writes it ("Following a path"):
 *
 *   w = P′(s),  u = P′(s) × P″(s),  v = w × u   (each normalized),
 *
 * w the tangent, u the binormal, v = w × u, which points away from the centre of curvature (the
 * principal normal is −v; the lecture's words "v in the direction of P″" hold for −v). In this
 * module's `Frame` that is tangent = w, normal = −v = u × w (towards the centre), binormal = u.
 * The derivatives may be taken with respect to u instead of s: the directions are the same.
 *
 * Flaws the lecture names, all reported here: undefined where the curve is straight (P′ × P″ = 0:
 * a straight run, an inflection point), discontinuous where the curvature vector jumps (a circle
 * into a circle), and a flip of the normal by ~180° across an inflection.
 */
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import { fromUnitVectors } from '../rotation/unit-vectors';
import { rotateVectorUnchecked } from '../rotation/rotate-vector';
import { slerp } from '../rotation/slerp';
import {
  BREAKPOINT_LEFT_OFFSET,
  CURVATURE_JUMP_RELATIVE,
  FRENET_RELATIVE_CURVATURE,
} from '../tolerance';
import { arcLength, radians, type ArcLength, type Parameter, type Radians } from '../units';
import { cross, dot, length, sub, type Vec3 } from '../vector';
import { doubleReflectionFrames } from './double-reflection';
import { frameFromTangentAndNormal, frameOrientation, type Frame, type FrameSample } from './frame';
import { rotationMethodFrames } from './rotation-method';
import { curvatureVector, type PathSample } from './samples';

/**
 * The lecture's Frenet frame from exact P′ and P″ (with respect to any parameter), or `null`
 * where it is undefined: |P′| = 0, or κ·L = |P′ × P″|·L/|P′|³ below `FRENET_RELATIVE_CURVATURE`
 * (`pathLength` is L; for L = 0 the frame is always undefined). Exact to round-off; near the
 * threshold the binormal's direction error is ≈ ε/(κL) ≤ 1e-8 rad.
 */
export function frenetFrame(
  firstDerivative: Vec3,
  secondDerivative: Vec3,
  pathLength: number,
): Frame | null {
  // On P′/m and P″/m (m = largest component of P′): κL = |a × b|/|a|³ · L/m, no under/overflow.
  const m = Math.max(
    Math.abs(firstDerivative[0]),
    Math.abs(firstDerivative[1]),
    Math.abs(firstDerivative[2]),
  );
  if (!(m > 0 && m < Infinity)) return null;
  const a: Vec3 = [firstDerivative[0] / m, firstDerivative[1] / m, firstDerivative[2] / m];
  const b: Vec3 = [secondDerivative[0] / m, secondDerivative[1] / m, secondDerivative[2] / m];
  const speed = length(a);
  const binormalDirection = cross(a, b);
  const bendLength = length(binormalDirection);
  const relativeCurvature = ((bendLength / (speed * speed * speed)) * pathLength) / m;
  if (!(bendLength > 0 && relativeCurvature >= FRENET_RELATIVE_CURVATURE)) return null;
  const w: Vec3 = [a[0] / speed, a[1] / speed, a[2] / speed];
  const u: Vec3 = [
    binormalDirection[0] / bendLength,
    binormalDirection[1] / bendLength,
    binormalDirection[2] / bendLength,
  ];
  const v = cross(w, u);
  return { tangent: w, normal: [-v[0], -v[1], -v[2]], binormal: u };
}

/** A stretch of samples where the Frenet frame is undefined, and how it was filled. */
export interface UndefinedRun {
  readonly firstIndex: number;
  readonly lastIndex: number;
  readonly from: ArcLength;
  readonly to: ArcLength;
  /**
   * 'interpolated': the lecture's fix, slerp between the frames at both ends by arc length (then
   * turned onto the exact tangent, a no-op on a straight run where the tangents agree);
   * 'extended': the run touches an end of the path, the one neighbouring frame is carried along by
   * the rotation method; 'rotation-minimizing': no Frenet frame anywhere (a straight path), the
   * double-reflection frame from the default normal.
   */
  readonly fix: 'interpolated' | 'extended' | 'rotation-minimizing';
  /** The twist the fix spreads over the run (angle between its end frames), radians. */
  readonly twist: Radians;
}

/** Neighbouring defined Frenet frames whose normals differ by more than 90°. */
export interface FrenetFlip {
  /** The defined samples on both sides (consecutive, or around an undefined run). */
  readonly beforeIndex: number;
  readonly afterIndex: number;
  /** Midway between them, where to mark it. */
  readonly s: ArcLength;
  /** Angle between the two normals, in (π/2, π]. */
  readonly angle: Radians;
}

export interface FrenetFrames {
  readonly frames: readonly FrameSample[];
  /** Whether the Frenet frame exists at each sample (false where a fix filled it in). */
  readonly defined: readonly boolean[];
  readonly undefinedRuns: readonly UndefinedRun[];
  readonly flips: readonly FrenetFlip[];
}

/**
 * Frenet frames at the samples (from `samplePath`) with the lecture's fix for undefined runs and
 * a report of runs and flips. `pathLength` is L (for the tolerance). Every returned frame is
 * orthonormal and finite, whatever the input (constant and straight curves included).
 */
export function frenetFrames(samples: readonly PathSample[], pathLength: number): FrenetFrames {
  const raw = samples.map((p) => frenetFrame(p.firstDerivative, p.secondDerivative, pathLength));
  const frames: (Frame | null)[] = [...raw];
  const runs: UndefinedRun[] = [];
  let i = 0;
  while (i < samples.length) {
    if (raw[i] !== null) {
      i++;
      continue;
    }
    let last = i;
    while (last + 1 < samples.length && raw[last + 1] === null) last++;
    runs.push(fillRun(samples, raw, frames, i, last));
    i = last + 1;
  }
  const flips: FrenetFlip[] = [];
  let previous = -1;
  raw.forEach((frame, index) => {
    if (frame === null) return;
    if (previous >= 0) {
      const before = raw[previous] as Frame;
      const cosine = dot(before.normal, frame.normal);
      if (cosine < 0) {
        flips.push({
          beforeIndex: previous,
          afterIndex: index,
          s: arcLength(
            0.5 * ((samples[previous] as PathSample).s + (samples[index] as PathSample).s),
          ),
          angle: radians(Math.atan2(length(cross(before.normal, frame.normal)), cosine)),
        });
      }
    }
    previous = index;
  });
  return {
    frames: samples.map((p, k) => ({
      s: p.s,
      u: p.u,
      position: p.position,
      ...(frames[k] as Frame),
    })),
    defined: raw.map((f) => f !== null),
    undefinedRuns: runs,
    flips,
  };
}

function fillRun(
  samples: readonly PathSample[],
  raw: readonly (Frame | null)[],
  frames: (Frame | null)[],
  first: number,
  last: number,
): UndefinedRun {
  const left = first > 0 ? (raw[first - 1] as Frame) : null;
  const right = last + 1 < samples.length ? (raw[last + 1] as Frame) : null;
  const run = samples.slice(first, last + 1);
  const from = (samples[first] as PathSample).s;
  const to = (samples[last] as PathSample).s;
  if (left && right) {
    const q0 = frameOrientation(left);
    const q1 = frameOrientation(right);
    const s0 = (samples[first - 1] as PathSample).s;
    const s1 = (samples[last + 1] as PathSample).s;
    run.forEach((p, k) => {
      const q = slerp(q0, q1, (p.s - s0) / (s1 - s0));
      const normal = rotateVectorUnchecked(q, [0, 1, 0]);
      const tangent = rotateVectorUnchecked(q, [1, 0, 0]);
      // Onto the exact tangent (identity when the tangents at both ends agree).
      const onto = rotateVectorUnchecked(fromUnitVectors(tangent, p.tangent), normal);
      frames[first + k] = frameFromTangentAndNormal(p.tangent, onto) ?? {
        tangent: p.tangent,
        normal,
        binormal: cross(p.tangent, normal),
      };
    });
    return {
      firstIndex: first,
      lastIndex: last,
      from,
      to,
      fix: 'interpolated',
      twist: twistBetween(left, right),
    };
  }
  const anchor = left ?? right;
  if (anchor) {
    // Carry the neighbour along the run by the rotation method, outward from it.
    const ordered = left ? run : [...run].reverse();
    const tangents = [anchor.tangent, ...ordered.map((p) => p.tangent)];
    const carried = rotationMethodFrames(tangents, anchor.normal).slice(1);
    if (!left) carried.reverse();
    carried.forEach((f, k) => (frames[first + k] = f));
    return { firstIndex: first, lastIndex: last, from, to, fix: 'extended', twist: radians(0) };
  }
  const rmf = doubleReflectionFrames(
    run.map((p) => p.position),
    run.map((p) => p.tangent),
  );
  rmf.forEach((f, k) => (frames[first + k] = f));
  return {
    firstIndex: first,
    lastIndex: last,
    from,
    to,
    fix: 'rotation-minimizing',
    twist: radians(0),
  };
}

function twistBetween(a: Frame, b: Frame): Radians {
  return radians(Math.atan2(length(cross(a.normal, b.normal)), dot(a.normal, b.normal)));
}

/** A jump of the curvature vector at a joint of the curve (the lecture's circle into circle). */
export interface CurvatureJump {
  readonly u: Parameter;
  readonly s: ArcLength;
  /** K just before and at the joint (1/scene units). */
  readonly before: Vec3;
  readonly after: Vec3;
  /** |K⁺ − K⁻|. */
  readonly jump: number;
  /** Angle between K⁻ and K⁺ (the turn of the Frenet normal), or null where one is 0. */
  readonly normalTurn: Radians | null;
}

/**
 * The curvature vector K = d²P/ds² on both sides of every inner breakpoint u_b of the path's
 * curve: K⁺ from the right-sided derivatives at u_b, K⁻ at u_b − `BREAKPOINT_LEFT_OFFSET` (error
 * ≈ 1e-9·|dK/du|). A jump is reported where |K⁺ − K⁻|·L > `CURVATURE_JUMP_RELATIVE`: a
 * C¹ joint (Catmull-Rom, Hermite, polyline corners…) usually has one, a C² B-spline never.
 * Only breakpoints are checked: inside a segment every family here is smooth.
 */
export function curvatureJumps(path: ArcLengthParametrization): CurvatureJump[] {
  const curve = path.curve;
  const L = path.length as number;
  const jumps: CurvatureJump[] = [];
  for (const u of curve.breakpoints) {
    if (!(u > 0 && u < 1)) continue;
    const before = curvatureVector(
      curve.firstDerivative(u - BREAKPOINT_LEFT_OFFSET),
      curve.secondDerivative(u - BREAKPOINT_LEFT_OFFSET),
    );
    const after = curvatureVector(curve.firstDerivative(u), curve.secondDerivative(u));
    const jump = length(sub(after, before));
    if (!(jump * L > CURVATURE_JUMP_RELATIVE)) continue;
    const lengths = length(before) * length(after);
    jumps.push({
      u: u as Parameter,
      s: path.arcLengthAt(u as Parameter),
      before,
      after,
      jump,
      normalTurn:
        lengths > 0 ? radians(Math.atan2(length(cross(before, after)), dot(before, after))) : null,
    });
  }
  return jumps;
}
