/**
 * Euler angles with three.js's conventions (`Euler`, `Quaternion.setFromEuler`,
 * `Euler.setFromRotationMatrix`): angles x, y, z (radians) about the fixed X, Y, Z axes, and an order
 * naming the intrinsic sequence — 'XYZ' means the matrix Rx·Ry·Rz, i.e. rotate about X, then about
 * the new Y, then about the newer Z (equivalently about Z, then Y, then X of the fixed frame).
 * The angles are always stored as x, y, z whatever the order.
 */
import { requireFinite } from '../errors';
import { EULER_GIMBAL_LOCK_SINE } from '../tolerance';
import { radians, type Radians } from '../units';
import { requireFiniteQuaternion, type Quaternion } from './quaternion';
import { toRotationMatrix } from './rotation-matrix';

export type EulerOrder = 'XYZ' | 'YXZ' | 'ZXY' | 'ZYX' | 'YZX' | 'XZY';
export const EULER_ORDERS: readonly EulerOrder[] = ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'];

export interface EulerAngles {
  readonly x: Radians;
  readonly y: Radians;
  readonly z: Radians;
  readonly order: EulerOrder;
}

/**
 * The unit quaternion of the Euler angles: the product of the three half-angle quaternions in the
 * order's sequence, expanded (three.js `setFromEuler`, the same expressions term by term, so the two
 * agree to the ulp). Any finite angles; exact up to a few ulps.
 */
export function fromEuler(euler: EulerAngles): Quaternion {
  requireFinite(euler.x, 'euler.x');
  requireFinite(euler.y, 'euler.y');
  requireFinite(euler.z, 'euler.z');
  const c1 = Math.cos(euler.x / 2);
  const c2 = Math.cos(euler.y / 2);
  const c3 = Math.cos(euler.z / 2);
  const s1 = Math.sin(euler.x / 2);
  const s2 = Math.sin(euler.y / 2);
  const s3 = Math.sin(euler.z / 2);
  // Components of q_first · q_second · q_third without the signs that depend on the order.
  const wBase = c1 * c2 * c3;
  const wCross = s1 * s2 * s3;
  const xBase = s1 * c2 * c3;
  const xCross = c1 * s2 * s3;
  const yBase = c1 * s2 * c3;
  const yCross = s1 * c2 * s3;
  const zBase = c1 * c2 * s3;
  const zCross = s1 * s2 * c3;
  switch (euler.order) {
    case 'XYZ':
      return [wBase - wCross, xBase + xCross, yBase - yCross, zBase + zCross];
    case 'YXZ':
      return [wBase + wCross, xBase + xCross, yBase - yCross, zBase - zCross];
    case 'ZXY':
      return [wBase - wCross, xBase - xCross, yBase + yCross, zBase + zCross];
    case 'ZYX':
      return [wBase + wCross, xBase - xCross, yBase + yCross, zBase - zCross];
    case 'YZX':
      return [wBase - wCross, xBase + xCross, yBase + yCross, zBase - zCross];
    case 'XZY':
      return [wBase + wCross, xBase - xCross, yBase - yCross, zBase + zCross];
    default:
      throw new RangeError(`unknown Euler order ${String(euler.order)}`);
  }
}

const clampUnitInterval = (value: number): number => (value < -1 ? -1 : value > 1 ? 1 : value);

/**
 * Euler angles of the rotation q in the given order, by three.js's decomposition of the rotation
 * matrix (`Euler.setFromRotationMatrix`): the middle angle from asin of one entry (range
 * [−π/2, π/2]), the outer two from atan2 of entry pairs (range (−π, π]). At gimbal lock (|sin| of
 * the middle angle ≥ 1 − 1e-7) the outer pair is not unique; as in three.js the last angle of the
 * order is set to 0 (z for XYZ and YXZ, y for ZXY and XZY, x for ZYX and YZX) and the first one
 * absorbs the whole rotation about the two aligned axes.
 * q must be a unit quaternion; q and −q give the same angles.
 *
 * Accuracy: the round trip fromEuler(toEuler(q)) reproduces ±q to ≈1e-15/|cos| of the middle
 * angle (the outer angles come from entries that shrink like that cosine); within gimbal lock
 * (|cos| ≤ 4.5e-4) the decomposition takes cos = 0 and misplaces q by up to |cos| (three.js alike).
 */
export function toEuler(q: Quaternion, order: EulerOrder): EulerAngles {
  requireFiniteQuaternion(q, 'q');
  const [m11, m12, m13, m21, m22, m23, m31, m32, m33] = toRotationMatrix(q);
  const angles = (x: number, y: number, z: number): EulerAngles => ({
    x: radians(x),
    y: radians(y),
    z: radians(z),
    order,
  });
  switch (order) {
    case 'XYZ': {
      const y = Math.asin(clampUnitInterval(m13));
      return Math.abs(m13) < EULER_GIMBAL_LOCK_SINE
        ? angles(Math.atan2(-m23, m33), y, Math.atan2(-m12, m11))
        : angles(Math.atan2(m32, m22), y, 0);
    }
    case 'YXZ': {
      const x = Math.asin(-clampUnitInterval(m23));
      return Math.abs(m23) < EULER_GIMBAL_LOCK_SINE
        ? angles(x, Math.atan2(m13, m33), Math.atan2(m21, m22))
        : angles(x, Math.atan2(-m31, m11), 0);
    }
    case 'ZXY': {
      const x = Math.asin(clampUnitInterval(m32));
      return Math.abs(m32) < EULER_GIMBAL_LOCK_SINE
        ? angles(x, Math.atan2(-m31, m33), Math.atan2(-m12, m22))
        : angles(x, 0, Math.atan2(m21, m11));
    }
    case 'ZYX': {
      const y = Math.asin(-clampUnitInterval(m31));
      return Math.abs(m31) < EULER_GIMBAL_LOCK_SINE
        ? angles(Math.atan2(m32, m33), y, Math.atan2(m21, m11))
        : angles(0, y, Math.atan2(-m12, m22));
    }
    case 'YZX': {
      const z = Math.asin(clampUnitInterval(m21));
      return Math.abs(m21) < EULER_GIMBAL_LOCK_SINE
        ? angles(Math.atan2(-m23, m22), Math.atan2(-m31, m11), z)
        : angles(0, Math.atan2(m13, m33), z);
    }
    case 'XZY': {
      const z = Math.asin(-clampUnitInterval(m12));
      return Math.abs(m12) < EULER_GIMBAL_LOCK_SINE
        ? angles(Math.atan2(m32, m22), Math.atan2(m13, m11), z)
        : angles(Math.atan2(-m23, m33), 0, z);
    }
    default:
      throw new RangeError(`unknown Euler order ${String(order)}`);
  }
}
