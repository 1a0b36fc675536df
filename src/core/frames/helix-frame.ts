/**
 * The exact rotation-minimizing frame of a circular helix, the reference the convergence tests
 * and the benchmark measure against. For P(θ) = (r cos θ, r sin θ, cθ), a = √(r² + c²), s = aθ:
 *
 *   T = (−r sin θ, r cos θ, c)/a,  N = (−cos θ, −sin θ, 0),  B = T × N = (c sin θ, −c cos θ, r)/a,
 *
 * curvature κ = r/a², torsion τ = c/a². A normal r = cos φ N + sin φ B is rotation-minimizing
 * (r′ ∥ T) iff φ′ = −τ (from the Frenet–Serret equations N′ = −κT + τB, B′ = −τN), so relative to
 * Frenet the RMF rolls at the constant rate −τ: φ(s) = φ₀ − τs = φ₀ − cθ/a. Closed form, exact
 * to round-off.
 */
import type { HelixCurve } from '../curves/helix';
import type { Frame } from './frame';
import { rollFrame } from './frame';

/**
 * The Frenet frame of the helix at angle θ = 2π·turns·u (turns > 0, radius > 0; RangeError
 * otherwise), in this module's convention (normal towards the axis).
 */
export function helixFrenetFrame(helix: HelixCurve, u: number): Frame {
  const { radius: r, pitchPerRadian: c, turns } = helix;
  if (!(turns > 0 && r > 0)) {
    throw new RangeError(`the helix reference needs turns > 0 and radius > 0`);
  }
  const theta = 2 * Math.PI * turns * u;
  const a = Math.sqrt(r * r + c * c);
  const sine = Math.sin(theta);
  const cosine = Math.cos(theta);
  return {
    tangent: [(-r * sine) / a, (r * cosine) / a, c / a],
    normal: [-cosine, -sine, 0],
    binormal: [(c * sine) / a, (-c * cosine) / a, r / a],
  };
}

/**
 * The helix's rotation-minimizing frame at u that starts (u = 0) as the Frenet frame rolled by
 * φ₀ (`startRoll`, radians): the Frenet frame rolled by φ₀ − cθ/a.
 */
export function helixRotationMinimizingFrame(helix: HelixCurve, u: number, startRoll = 0): Frame {
  const { radius: r, pitchPerRadian: c, turns } = helix;
  const theta = 2 * Math.PI * turns * u;
  return rollFrame(helixFrenetFrame(helix, u), startRoll - (c * theta) / Math.sqrt(r * r + c * c));
}
