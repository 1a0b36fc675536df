/**
 * The rotation-minimizing frame by double reflection (W. Wang, B. Jüttler, D. Zheng, Y. Liu,
 * "Computation of rotation minimizing frames", ACM Transactions on Graphics 27(1), 2008, Algorithm
 * in §4): from sample i to i + 1 the reference vector rᵢ is reflected in the bisecting plane of
 * xᵢ and xᵢ₊₁ (reflection H₁ along v₁ = xᵢ₊₁ − xᵢ), then in the plane that takes the reflected
 * tangent onto Tᵢ₊₁ (H₂ along v₂ = Tᵢ₊₁ − H₁Tᵢ):
 *
 *   r_L = rᵢ − (2/c₁)(v₁·rᵢ) v₁,  t_L = Tᵢ − (2/c₁)(v₁·Tᵢ) v₁,  c₁ = v₁·v₁
 *   rᵢ₊₁ = r_L − (2/c₂)(v₂·r_L) v₂,  c₂ = v₂·v₂.
 *
 * A rotation-minimizing frame has no angular velocity about the tangent (Bishop 1975): the normal
 * turns only as much as the tangent forces it to. Error: O(h⁴) globally for steps h of arc length
 * with exact tangents (the paper's Theorem; measured ≈ 4.0 on a helix against its closed form,
 * tests/core/frames/convergence.test.ts). Exact on a straight line (both reflections fix r).
 * Each step is a product of two reflections, so it is an exact rotation up to round-off: the
 * frames stay orthonormal (measured drift 9.3e-15 after 10⁴ steps on a helix), and running the samples
 * backwards undoes every step (H₁ is its own inverse and the backward H₂ is H₁H₂H₁).
 */
import { REFLECTION_MIN_SQUARED_LENGTH, TRANSPORTED_NORMAL_ALONG_TANGENT } from '../tolerance';
import { cross, type Vec3 } from '../vector';
import { frameFromTangentAndNormal, type Frame } from './frame';
import { startNormal } from './rotation-method';

/**
 * One double-reflection step: the reference vector at (x₁, T₁) from r₀ at (x₀, T₀). T₀, T₁ unit.
 * Degenerate steps: where x₁ = x₀ (a repeated sample, a stationary stretch) the first reflection
 * is along T₀ instead, the chord's limit direction on a smooth curve; the two reflections are then
 * the smallest rotation taking T₀ to T₁ (the rotation method's step), so the frame stays a proper
 * rotation of the last one. Where T₁ = H₁T₀ the second reflection is skipped (the paper's rule);
 * reflection vectors with v·v ≤ `REFLECTION_MIN_SQUARED_LENGTH` count as zero (2/(v·v) overflows).
 */
export function doubleReflectionStep(
  position0: Vec3,
  tangent0: Vec3,
  reference0: Vec3,
  position1: Vec3,
  tangent1: Vec3,
): Vec3 {
  let v1x = position1[0] - position0[0];
  let v1y = position1[1] - position0[1];
  let v1z = position1[2] - position0[2];
  let c1 = v1x * v1x + v1y * v1y + v1z * v1z;
  if (!(c1 > REFLECTION_MIN_SQUARED_LENGTH)) {
    v1x = tangent0[0];
    v1y = tangent0[1];
    v1z = tangent0[2];
    c1 = v1x * v1x + v1y * v1y + v1z * v1z;
  }
  let rx = reference0[0];
  let ry = reference0[1];
  let rz = reference0[2];
  let tx = tangent0[0];
  let ty = tangent0[1];
  let tz = tangent0[2];
  if (c1 > REFLECTION_MIN_SQUARED_LENGTH) {
    const kr = (2 / c1) * (v1x * rx + v1y * ry + v1z * rz);
    rx -= kr * v1x;
    ry -= kr * v1y;
    rz -= kr * v1z;
    const kt = (2 / c1) * (v1x * tx + v1y * ty + v1z * tz);
    tx -= kt * v1x;
    ty -= kt * v1y;
    tz -= kt * v1z;
  }
  const v2x = tangent1[0] - tx;
  const v2y = tangent1[1] - ty;
  const v2z = tangent1[2] - tz;
  const c2 = v2x * v2x + v2y * v2y + v2z * v2z;
  if (c2 > REFLECTION_MIN_SQUARED_LENGTH) {
    const k = (2 / c2) * (v2x * rx + v2y * ry + v2z * rz);
    rx -= k * v2x;
    ry -= k * v2y;
    rz -= k * v2z;
  }
  return [rx, ry, rz];
}

/**
 * Rotation-minimizing frames by double reflection at the samples (`positions[i]`, unit
 * `tangents[i]`), in path order. The first normal is `initialNormal` made perpendicular to T₀
 * (default `perpendicularNormal(T₀)`, the same start as three.js and the rotation method).
 * Binormal Bᵢ = Tᵢ × rᵢ. A normal left with a component along its tangent above
 * `TRANSPORTED_NORMAL_ALONG_TANGENT` (only at a cusp sampled from both sides) is made
 * perpendicular again. Both lists must have the same length (RangeError otherwise).
 */
export function doubleReflectionFrames(
  positions: readonly Vec3[],
  tangents: readonly Vec3[],
  initialNormal?: Vec3,
): Frame[] {
  if (positions.length !== tangents.length) {
    throw new RangeError(
      `positions and tangents differ in length (${positions.length} and ${tangents.length})`,
    );
  }
  if (tangents.length === 0) return [];
  const first = tangents[0] as Vec3;
  let reference = startNormal(first, initialNormal);
  const frames: Frame[] = [
    { tangent: first, normal: reference, binormal: cross(first, reference) },
  ];
  for (let i = 1; i < tangents.length; i++) {
    const tangent = tangents[i] as Vec3;
    reference = doubleReflectionStep(
      positions[i - 1] as Vec3,
      tangents[i - 1] as Vec3,
      reference,
      positions[i] as Vec3,
      tangent,
    );
    const along = reference[0] * tangent[0] + reference[1] * tangent[1] + reference[2] * tangent[2];
    if (Math.abs(along) > TRANSPORTED_NORMAL_ALONG_TANGENT) {
      const repaired = frameFromTangentAndNormal(tangent, reference);
      reference = repaired ? repaired.normal : startNormal(tangent);
    }
    frames.push({ tangent, normal: reference, binormal: cross(tangent, reference) });
  }
  return frames;
}
