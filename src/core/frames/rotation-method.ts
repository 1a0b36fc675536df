/**
 * The rotation method (Bloomenthal, "Calculation of reference frames along a space curve",
 * Graphics Gems I, 1990; Klok 1986), also called parallel transport, and what three.js
 * `Curve.computeFrenetFrames` computes despite its name: from one sample to the next the normal
 * is turned by the smallest rotation taking the tangent Tᵢ to Tᵢ₊₁ (about Tᵢ × Tᵢ₊₁, by their
 * angle).
 *
 * Error: with exact tangents at steps h of arc length, each step leaves a rotation error of
 * O(h³) against the rotation-minimizing frame, so the frame at a fixed s is off by O(h²): order 2
 * (measured ≈ 2.0 on a helix, tests/core/frames/convergence.test.ts). Orthonormal to round-off
 * (each step is an exact rotation up to a few ulps).
 */
import { MACHINE_EPSILON, PARALLEL_UNIT_VECTORS_SINE } from '../tolerance';
import { cross, dot, length, type Vec3 } from '../vector';
import { perpendicularNormal, unitVector, type Frame } from './frame';

/**
 * Rodrigues' rotation of v about the unit axis k by the angle whose cosine and sine are given:
 * v cos θ + (k × v) sin θ + k (k·v)(1 − cos θ).
 */
function rotateAbout(v: Vec3, k: Vec3, cosine: number, sine: number): Vec3 {
  const kv = cross(k, v);
  const along = dot(k, v) * (1 - cosine);
  return [
    v[0] * cosine + kv[0] * sine + k[0] * along,
    v[1] * cosine + kv[1] * sine + k[1] * along,
    v[2] * cosine + kv[2] * sine + k[2] * along,
  ];
}

/**
 * Frames by the rotation method over unit `tangents` (in path order). The first normal is
 * `initialNormal` made perpendicular to T₀ (default: three.js's choice, `perpendicularNormal`).
 * Where consecutive tangents are parallel (|Tᵢ × Tᵢ₊₁| ≤ ε, three.js's test) the normal is kept;
 * antiparallel tangents (a cusp) have no smallest rotation, so the normal is kept too and the frame
 * is re-orthogonalized against the new tangent. The angle is atan2(|Tᵢ × Tᵢ₊₁|, Tᵢ·Tᵢ₊₁)
 * (three.js: acos of the dot, which loses digits for small angles; the normals agree to 7e-13
 * at 400 steps and 1.1e-11 at 10⁴ steps, measured on a Catmull-Rom curve and a helix).
 */
export function rotationMethodFrames(tangents: readonly Vec3[], initialNormal?: Vec3): Frame[] {
  if (tangents.length === 0) return [];
  const first = tangents[0] as Vec3;
  let normal = startNormal(first, initialNormal);
  const frames: Frame[] = [{ tangent: first, normal, binormal: cross(first, normal) }];
  for (let i = 1; i < tangents.length; i++) {
    const previous = tangents[i - 1] as Vec3;
    const tangent = tangents[i] as Vec3;
    const axis = cross(previous, tangent);
    const sine = length(axis);
    if (sine > MACHINE_EPSILON) {
      const angle = Math.atan2(sine, dot(previous, tangent));
      const k: Vec3 = [axis[0] / sine, axis[1] / sine, axis[2] / sine];
      normal = rotateAbout(normal, k, Math.cos(angle), Math.sin(angle));
    } else if (dot(previous, tangent) < 0) {
      normal = startNormal(tangent, normal);
    }
    frames.push({ tangent, normal, binormal: cross(tangent, normal) });
  }
  return frames;
}

/**
 * The first normal of a transported frame: `initial` made perpendicular to the unit tangent, or
 * where it is missing or parallel to the tangent, `perpendicularNormal(tangent)`.
 */
export function startNormal(tangent: Vec3, initial?: Vec3): Vec3 {
  if (initial !== undefined) {
    const scale = unitVector(initial);
    if (scale !== null) {
      const along = dot(scale, tangent);
      const n: Vec3 = [
        scale[0] - along * tangent[0],
        scale[1] - along * tangent[1],
        scale[2] - along * tangent[2],
      ];
      const l = length(n);
      // l is the sine of the angle to the tangent: below the threshold the direction is noise.
      if (l >= PARALLEL_UNIT_VECTORS_SINE) return [n[0] / l, n[1] / l, n[2] / l];
    }
  }
  return perpendicularNormal(tangent);
}
