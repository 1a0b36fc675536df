/**
 * Rotation matrices as row-major 3×3 readonly tuples [m11, m12, m13, m21, …, m33], so that
 * v′ = M v with v a column vector (three.js `Matrix4.set` and `Matrix3.set` take the same order).
 */
import {
  IDENTITY,
  normalizeQuaternionOr,
  requireFiniteQuaternion,
  type Quaternion,
} from './quaternion';

export type RotationMatrix = readonly [
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
];

/** Rows [1 0 0], [0 1 0], [0 0 1]. */
export const IDENTITY_MATRIX: RotationMatrix = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/**
 * The rotation matrix of a unit quaternion q = [w, x, y, z] (Shoemake 1985, §6), written as in
 * three.js `Matrix4.compose` (m11 = 1 − 2(y² + z²), m12 = 2(xy − wz), …) so both agree to the ulp.
 * q is not normalized here: for |q| ≠ 1 the result is not orthogonal. q and −q give the same
 * matrix exactly (every entry is a product of two components).
 */
export function toRotationMatrix(q: Quaternion): RotationMatrix {
  requireFiniteQuaternion(q, 'q');
  const [w, x, y, z] = q;
  const x2 = x + x;
  const y2 = y + y;
  const z2 = z + z;
  const xx = x * x2;
  const xy = x * y2;
  const xz = x * z2;
  const yy = y * y2;
  const yz = y * z2;
  const zz = z * z2;
  const wx = w * x2;
  const wy = w * y2;
  const wz = w * z2;
  return [
    1 - (yy + zz),
    xy - wz,
    xz + wy,
    xy + wz,
    1 - (xx + zz),
    yz - wx,
    xz - wy,
    yz + wx,
    1 - (xx + yy),
  ];
}

/**
 * The unit quaternion of a rotation matrix by Shepperd's method (S. W. Shepperd, "Quaternion from
 * rotation matrix", J. Guidance and Control 1(3), 1978): of 4w² = 1 + tr M, 4x² = 1 + m11 − m22 −
 * m33, 4y², 4z², the largest is found from the diagonal, its component taken by a square root (so
 * it is ≥ 1/2 and positive) and the other three from the off-diagonal sums and differences divided
 * by it. Dividing by the largest component keeps the relative error a few ulps for every rotation,
 * where the trace-only formula loses all digits near 180°.
 *
 * Domain: a proper rotation matrix (orthonormal, det +1). For a slightly non-orthogonal matrix
 * (accumulated round-off) the result is normalized, which is the nearest-rotation answer to first
 * order. Of the two quaternions ±q, the one whose largest component is positive is returned.
 * Non-finite entries raise a RangeError.
 */
export function fromRotationMatrix(m: RotationMatrix): Quaternion {
  if (m.length !== 9 || !m.every((entry) => Number.isFinite(entry))) {
    throw new RangeError(`m must be nine finite numbers (row-major 3×3), got [${m.join(', ')}]`);
  }
  const [m11, m12, m13, m21, m22, m23, m31, m32, m33] = m;
  const trace = m11 + m22 + m33;
  let q: [number, number, number, number];
  if (trace >= m11 && trace >= m22 && trace >= m33) {
    const w = Math.sqrt(Math.max(0, 1 + trace)) / 2;
    const k = 1 / (4 * w);
    q = [w, (m32 - m23) * k, (m13 - m31) * k, (m21 - m12) * k];
  } else if (m11 >= m22 && m11 >= m33) {
    const x = Math.sqrt(Math.max(0, 1 + m11 - m22 - m33)) / 2;
    const k = 1 / (4 * x);
    q = [(m32 - m23) * k, x, (m12 + m21) * k, (m13 + m31) * k];
  } else if (m22 >= m33) {
    const y = Math.sqrt(Math.max(0, 1 - m11 + m22 - m33)) / 2;
    const k = 1 / (4 * y);
    q = [(m13 - m31) * k, (m12 + m21) * k, y, (m23 + m32) * k];
  } else {
    const z = Math.sqrt(Math.max(0, 1 - m11 - m22 + m33)) / 2;
    const k = 1 / (4 * z);
    q = [(m21 - m12) * k, (m13 + m31) * k, (m23 + m32) * k, z];
  }
  // The largest of the four candidates is ≥ (1 + tr + 2·max)/4 > 0 for any matrix near a rotation;
  // only a matrix far from every rotation (all zeros, say) could give 0 here: the identity then.
  return normalizeQuaternionOr(q, IDENTITY);
}
