/**
 * A moving frame along a path: three orthonormal axes attached to the point P(s). One type for
 * every method (Frenet, rotation method, rotation-minimizing, up vector, banked, anticipating),
 * so the app can draw them side by side and compare them.
 *
 * Convention: right-handed, `binormal = tangent × normal`. `normal` is each method's reference
 * direction across the path ("up" for the up-vector and banked frames, the principal normal for
 * Frenet). The lecture's axes (u, v, w) of "Following a path" are (binormal, −normal, tangent):
 * its v = w × u points away from the centre of curvature.
 */
import { fromRotationMatrix, type RotationMatrix } from '../rotation/rotation-matrix';
import type { Quaternion } from '../rotation/quaternion';
import type { ArcLength, Parameter, Radians } from '../units';
import { cross, dot, length, type Vec3 } from '../vector';

export interface Frame {
  /** Unit tangent T (direction of motion). */
  readonly tangent: Vec3;
  /** Unit normal N ⊥ T, the method's reference direction across the path. */
  readonly normal: Vec3;
  /** B = T × N. */
  readonly binormal: Vec3;
}

/** A frame at a sample of the path: where (s, u, P) and how it is oriented. */
export interface FrameSample extends Frame {
  readonly s: ArcLength;
  readonly u: Parameter;
  readonly position: Vec3;
}

/**
 * The unit vector along v, or `null` for v = 0 (or a non-finite v). Divides by the largest
 * component first, so vectors as short as 1e-300 or as long as 1e300 (whose squared length
 * under- or overflows) still give a unit vector to a few ulps.
 */
export function unitVector(v: Vec3): Vec3 | null {
  const m = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  if (!(m > 0 && m < Infinity)) return null;
  const x = v[0] / m;
  const y = v[1] / m;
  const z = v[2] / m;
  const l = Math.sqrt(x * x + y * y + z * z);
  return [x / l, y / l, z / l];
}

/**
 * The frame with tangent T and the part of `normal` across T, normalized (Gram–Schmidt, twice).
 * `tangent` must be unit; `normal` must not be parallel to it (the caller checks: this returns
 * `null` when |normal − (normal·T)T| is 0).
 */
export function frameFromTangentAndNormal(tangent: Vec3, normal: Vec3): Frame | null {
  const once = acrossTangent(tangent, normal);
  if (once === null) return null;
  // A second pass ("twice is enough", Giraud et al. 2005): where normal is nearly along the
  // tangent the first difference cancels and leaves a component along T of ≈ ε/sin; the second
  // removes it, so the frame is orthonormal to a few ulps whatever the angle.
  const unitNormal = acrossTangent(tangent, once) ?? once;
  return { tangent, normal: unitNormal, binormal: cross(tangent, unitNormal) };
}

function acrossTangent(tangent: Vec3, normal: Vec3): Vec3 | null {
  const along = dot(normal, tangent);
  return unitVector([
    normal[0] - along * tangent[0],
    normal[1] - along * tangent[1],
    normal[2] - along * tangent[2],
  ]);
}

/**
 * A unit vector perpendicular to the unit vector `t`, three.js `computeFrenetFrames`' choice of
 * its first normal, computed the same way so both agree: e is the world axis of t's smallest
 * component (ties to the later axis), n = t × (t × e)/|t × e| = −(e − (e·t)t)/|t × e|. Well
 * conditioned for every unit t: |t × e| ≥ √(2/3).
 */
export function perpendicularNormal(t: Vec3): Vec3 {
  const ax = Math.abs(t[0]);
  const ay = Math.abs(t[1]);
  const az = Math.abs(t[2]);
  let axis: Vec3 = [1, 0, 0];
  let smallest = ax;
  if (ay <= smallest) {
    smallest = ay;
    axis = [0, 1, 0];
  }
  if (az <= smallest) axis = [0, 0, 1];
  const side = cross(t, axis);
  const l = length(side);
  const unitSide: Vec3 = [side[0] / l, side[1] / l, side[2] / l];
  return cross(t, unitSide);
}

/**
 * The frame rolled by `angle` (radians, right-handed about the tangent):
 * N′ = cos φ N + sin φ B, B′ = −sin φ N + cos φ B. The lecture's tilt, and the bank.
 */
export function rollFrame(frame: Frame, angle: number): Frame {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const n = frame.normal;
  const b = frame.binormal;
  return {
    tangent: frame.tangent,
    normal: [c * n[0] + s * b[0], c * n[1] + s * b[1], c * n[2] + s * b[2]],
    binormal: [c * b[0] - s * n[0], c * b[1] - s * n[1], c * b[2] - s * n[2]],
  };
}

/** `rollFrame` for a sample, keeping where it is. */
export function rollFrameSample(sample: FrameSample, angle: number): FrameSample {
  return { ...sample, ...rollFrame(sample, angle) };
}

/**
 * The signed angle (radians, in (−π, π]) about the unit `axis` from `from` to `to`, both taken
 * across the axis: atan2((f × t)·a, f·t). Used for seams and twist. 0 when either is parallel to
 * the axis (no angle exists; the caller has a frame there, so this does not occur in use).
 */
export function signedAngleAbout(axis: Vec3, from: Vec3, to: Vec3): Radians {
  return Math.atan2(dot(cross(from, to), axis), dot(from, to)) as Radians;
}

/**
 * Largest deviation of the frame from orthonormality: max over |Tᵢ·Tⱼ − δᵢⱼ| and the
 * right-handedness error |T × N − B|∞. 0 for an exact frame; the benchmark's drift measure.
 */
export function orthonormalityError(frame: Frame): number {
  const { tangent: t, normal: n, binormal: b } = frame;
  const c = cross(t, n);
  return Math.max(
    Math.abs(dot(t, t) - 1),
    Math.abs(dot(n, n) - 1),
    Math.abs(dot(b, b) - 1),
    Math.abs(dot(t, n)),
    Math.abs(dot(t, b)),
    Math.abs(dot(n, b)),
    Math.abs(c[0] - b[0]),
    Math.abs(c[1] - b[1]),
    Math.abs(c[2] - b[2]),
  );
}

/** The rotation matrix whose columns are (T, N, B): local x → tangent, y → normal, z → binormal. */
export function frameMatrix(frame: Frame): RotationMatrix {
  const { tangent: t, normal: n, binormal: b } = frame;
  return [t[0], n[0], b[0], t[1], n[1], b[1], t[2], n[2], b[2]];
}

/**
 * The orientation of a frame as a unit quaternion [w, x, y, z]: the rotation taking the object's
 * local x axis to the tangent, y to the normal and z to the binormal (Shepperd's method through
 * `fromRotationMatrix`, a few ulps). A model that faces +x with +y up rides the path upright.
 */
export function frameOrientation(frame: Frame): Quaternion {
  return fromRotationMatrix(frameMatrix(frame));
}

/** Whether all nine components of the frame are finite numbers (the properties' no-NaN check). */
export const isFiniteFrame = (frame: Frame): boolean =>
  [frame.tangent, frame.normal, frame.binormal].every(
    (v) => Number.isFinite(v[0]) && Number.isFinite(v[1]) && Number.isFinite(v[2]),
  );
