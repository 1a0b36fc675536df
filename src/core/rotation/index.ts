/**
 * Rotations as unit quaternions [w, x, y, z]: construction and conversion (axis–angle, Euler
 * angles in three.js's six orders, rotation matrices, two directions), the algebra, rotating
 * vectors, and the interpolations of the lecture's "Interpolation of quaternion rotations":
 * lerp, nlerp, slerp (shortest or long path), chains of slerps, squad and the quaternion Bézier,
 * with exact angular velocities and a reparametrization to constant angular speed.
 *
 * Degenerate-input policy (see the core README): NaN or ±Infinity raises a RangeError at every
 * exported routine; geometric degeneracies (a zero axis, opposite vectors, the identity's axis,
 * antipodal slerp ends) get the fallback documented on the routine; "no solution" (the inverse
 * or logarithm of 0) is `null`.
 */
export {
  IDENTITY,
  add,
  conjugate,
  dot,
  inverse,
  isFiniteQuaternion,
  maxAbsDifference,
  multiply,
  negate,
  norm,
  normSquared,
  normalize,
  normalizeQuaternionOr,
  quaternion,
  requireFiniteQuaternion,
  rotationDifference,
  scale,
  subtract,
  type Quaternion,
} from './quaternion';
export { fromAxisAngle, toAxisAngle, type AxisAngle } from './axis-angle';
export { EULER_ORDERS, fromEuler, toEuler, type EulerAngles, type EulerOrder } from './euler';
export {
  IDENTITY_MATRIX,
  fromRotationMatrix,
  toRotationMatrix,
  type RotationMatrix,
} from './rotation-matrix';
export { fromUnitVectors } from './unit-vectors';
export { rotateVector } from './rotate-vector';
export { facingRotation } from './facing-rotation';
export { angleFrom, rotationVector } from './rotation-vector';
export { angleBetween } from './angle-between';
export { exp, expPure, log, logUnit, power } from './exp-log';
export { angularVelocity } from './angular-velocity';
export { alignForPath, type PathOptions } from './shortest-path';
export { fixKeySigns } from './key-signs';
export { lerp } from './lerp';
export { nlerp } from './nlerp';
export { slerp, slerpAngularVelocity } from './slerp';
export { squad, squadIntermediate } from './squad';
export { quaternionBezier } from './quaternion-bezier';
export type { OrientationCurve, Side } from './orientation-curve';
export { angleTable, timeAtAngle, withConstantAngularSpeed } from './constant-angular-speed';
export {
  INTERPOLATION_METHODS,
  angularVelocityOfKeys,
  createKeyInterpolator,
  interpolateKeys,
  rotationOfKeys,
  type InterpolationMethod,
  type InterpolationOptions,
  type KeyInterpolator,
  type QuaternionKey,
} from './interpolate-keys';
