/**
 * The circular helix P(u) = (r cos θ, r sin θ, c θ) with θ = 2π·turns·u, u ∈ [0, 1]: not a
 * spline, but the standard test of arc length because its speed is constant,
 * |P′(u)| = θ′ √(r² + c²) with θ′ = 2π·turns, so the length up to u is θ(u) √(r² + c²) exactly.
 * P′ = θ′(−r sin θ, r cos θ, c) and P″ = θ′²(−r cos θ, −r sin θ, 0), exact.
 */
import type { Curve } from './curve';
import { requireFinite } from '../errors';
import { checkedParameter } from './segments';

export interface HelixCurve extends Curve {
  readonly radius: number;
  /** c: rise along z per radian of turn (pitch per turn = 2πc). */
  readonly pitchPerRadian: number;
  readonly turns: number;
}

/**
 * The helix about the z axis through (r, 0, 0) at u = 0. Any finite radius, pitch and number of
 * turns (a negative count turns clockwise; 0 gives the constant curve at (r, 0, 0)); NaN or
 * Infinity raises a RangeError.
 */
export function createHelix(radius: number, pitchPerRadian: number, turns: number): HelixCurve {
  requireFinite(radius, 'radius');
  requireFinite(pitchPerRadian, 'pitchPerRadian');
  requireFinite(turns, 'turns');
  const rate = 2 * Math.PI * turns;
  return {
    kind: 'helix',
    radius,
    pitchPerRadian,
    turns,
    breakpoints: [0, 1],
    point(u) {
      const theta = rate * checkedParameter(u);
      return [radius * Math.cos(theta), radius * Math.sin(theta), pitchPerRadian * theta];
    },
    firstDerivative(u) {
      const theta = rate * checkedParameter(u);
      return [
        -rate * radius * Math.sin(theta),
        rate * radius * Math.cos(theta),
        rate * pitchPerRadian,
      ];
    },
    secondDerivative(u) {
      const theta = rate * checkedParameter(u);
      const rate2 = rate * rate;
      return [-rate2 * radius * Math.cos(theta), -rate2 * radius * Math.sin(theta), 0];
    },
  };
}

/** The closed-form length of the helix from u = 0 to u: 2π·|turns|·u·√(r² + c²). */
export function helixArcLength(helix: HelixCurve, u = 1): number {
  const theta = 2 * Math.PI * Math.abs(helix.turns) * checkedParameter(u);
  return (
    theta * Math.sqrt(helix.radius * helix.radius + helix.pitchPerRadian * helix.pitchPerRadian)
  );
}
