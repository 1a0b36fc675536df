import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Matrix4, Quaternion as ThreeQuaternion } from 'three';
import { fromAxisAngle } from '../../../src/core/rotation/axis-angle';
import { negate, rotationDifference } from '../../../src/core/rotation/quaternion';
import {
  fromRotationMatrix,
  IDENTITY_MATRIX,
  toRotationMatrix,
  type RotationMatrix,
} from '../../../src/core/rotation/rotation-matrix';
import { radians } from '../../../src/core/units';
import { DEGREE, fromThree, SAMPLE_QUATERNIONS, toThree, unitQuaternion } from './reference';

/** three.js's column-major 4×4 elements as our row-major 3×3. */
const rowMajor = (m: Matrix4): RotationMatrix => {
  const e = m.elements;
  return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
};
const fromRowMajor = (m: RotationMatrix): Matrix4 =>
  new Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
const maxEntryDifference = (a: RotationMatrix, b: RotationMatrix): number =>
  Math.max(...a.map((entry, i) => Math.abs(entry - b[i]!)));

describe('toRotationMatrix', () => {
  it('agrees with three.js Matrix4.makeRotationFromQuaternion to 1e-15 (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const peer = rowMajor(new Matrix4().makeRotationFromQuaternion(toThree(q)));
        return maxEntryDifference(toRotationMatrix(q), peer) < 1e-15;
      }),
    );
  });

  it('where q and −q are given, returns exactly the same matrix (double cover)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) =>
        toRotationMatrix(q).every((entry, i) => entry === toRotationMatrix(negate(q))[i]),
      ),
    );
  });

  it('where q is 90° about z, maps x to y: rows [0 −1 0], [1 0 0], [0 0 1]', () => {
    const m = toRotationMatrix(fromAxisAngle([0, 0, 1], radians(90 * DEGREE)));
    expect(maxEntryDifference(m, [0, -1, 0, 1, 0, 0, 0, 0, 1])).toBeLessThan(3e-16);
  });

  it('where q is the identity, returns the identity matrix exactly', () => {
    expect(toRotationMatrix([1, 0, 0, 0])).toEqual(IDENTITY_MATRIX);
  });

  it('returns an orthonormal matrix with determinant 1 within 2e-15 (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const [a, b, c, d, e, f, g, h, i] = toRotationMatrix(q);
        const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
        const rowDot = a * d + b * e + c * f;
        return Math.abs(det - 1) < 2e-15 && Math.abs(rowDot) < 1e-15;
      }),
    );
  });
});

describe('fromRotationMatrix (Shepperd)', () => {
  it('agrees with three.js Quaternion.setFromRotationMatrix up to sign, to 1e-15 (property)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const m = toRotationMatrix(q);
        const peer = fromThree(new ThreeQuaternion().setFromRotationMatrix(fromRowMajor(m)));
        return rotationDifference(fromRotationMatrix(m), peer) < 1e-15;
      }),
    );
  });

  it('round trip fromRotationMatrix(toRotationMatrix(q)) = ±q within 1e-15 (property)', () => {
    fc.assert(
      fc.property(
        unitQuaternion,
        (q) => rotationDifference(fromRotationMatrix(toRotationMatrix(q)), q) < 1e-15,
      ),
    );
  });

  it("where the rotation is 180° about x, y, z or a diagonal (each of Shepperd's four branches), recovers it", () => {
    const halfTurns = [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [1, 1, 0],
      [0, 1, 1],
      [1, 0, 1],
    ] as const;
    for (const axis of halfTurns) {
      const q = fromAxisAngle(axis, radians(Math.PI));
      expect(rotationDifference(fromRotationMatrix(toRotationMatrix(q)), q)).toBeLessThan(3e-16);
    }
    expect(fromRotationMatrix(IDENTITY_MATRIX)).toEqual([1, 0, 0, 0]);
  });

  it('where the rotation is within 1e-9 rad of 180°, keeps full accuracy (the trace-only formula would not)', () => {
    const q = fromAxisAngle([0.3, -0.5, 0.8], radians(Math.PI - 1e-9));
    expect(rotationDifference(fromRotationMatrix(toRotationMatrix(q)), q)).toBeLessThan(5e-16);
  });

  it('returns the quaternion whose largest component is positive', () => {
    for (const q of SAMPLE_QUATERNIONS) {
      const found = fromRotationMatrix(toRotationMatrix(q));
      const largest = found.reduce((best, c) => (Math.abs(c) > Math.abs(best) ? c : best), 0);
      expect(largest).toBeGreaterThan(0);
    }
  });

  it('where the matrix is slightly non-orthogonal (1e-9 noise), returns a unit quaternion near the rotation', () => {
    const q = SAMPLE_QUATERNIONS[7]!;
    const noisy = toRotationMatrix(q).map(
      (entry, i) => entry + 1e-9 * Math.sin(i + 1),
    ) as unknown as RotationMatrix;
    const found = fromRotationMatrix(noisy);
    const length = Math.hypot(...found);
    expect(Math.abs(length - 1)).toBeLessThan(3e-16);
    expect(rotationDifference(found, q)).toBeLessThan(2e-9);
  });

  it('where an entry is NaN or the tuple is short, raises a RangeError', () => {
    expect(() => fromRotationMatrix([1, 0, 0, 0, 1, 0, 0, 0, Number.NaN])).toThrow(RangeError);
    expect(() => fromRotationMatrix([1, 0, 0] as unknown as RotationMatrix)).toThrow(RangeError);
  });
});
