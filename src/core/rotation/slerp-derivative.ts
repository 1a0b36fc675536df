/**
 * @internal Slerp with moving ends, and its exact derivative: the building block that gives squad
 * and the quaternion Bézier curve (both compositions of slerps) their exact angular velocity.
 *
 * Slerp is written in Shoemake's relative form q = a·(a*b)^t, which for unit a, b is the lecture's
 * formula. With c = a*b = [w, v], s = |v|, θ = atan2(s, w) and v̂ = v/s:
 *
 *   r = (a*b)^t = [cos tθ, sin tθ · v̂],     q = a·r,     q′ = a′·r + a·r′,
 *
 * and differentiating r by the chain rule (c′ = a′*b + a*b′, s′ = v̂·v′,
 * θ′ = (w s′ − s w′)/(s² + w²), g = sin(tθ)/s):
 *
 *   r′₀ = −sin(tθ)·(t′θ + tθ′)
 *   r′ᵥ = g·v′ + [t′θ cos tθ + s′·(t cos(tθ)·w/(s² + w²) − g) − t cos(tθ)·s w′/(s² + w²)]·v̂.
 *
 * Every term multiplying v̂ vanishes as s → 0 (θ → 0, and t cos(tθ)·w/(s² + w²) − g → t − t), so at
 * a = b exactly v̂ is taken as 0 and g as t/w: the formula is smooth there, with no small-angle
 * branch and no loss of digits. At the antipode (c = −1, not reached by sign-fixed keys) the arc
 * is not unique; as in `slerpArc` the turn about a's own x axis is taken, with c's motion ignored.
 * Exact to a few ulps (no finite differences, no series truncation).
 */
import type { Quaternion } from './quaternion';
import { multiplyUnchecked } from './quaternion';

export interface QuaternionWithDerivative {
  readonly value: Quaternion;
  /** dq/dh for the parameter h that `t` and the ends depend on. */
  readonly derivative: Quaternion;
}

const ZERO_QUATERNION: Quaternion = [0, 0, 0, 0];

const conjugate = (q: Quaternion): Quaternion => [q[0], -q[1], -q[2], -q[3]];

/**
 * slerp(a, b, t) on the arc from a to b as given (no sign choice), with its derivative for ends
 * moving at a′ = `aRate`, b′ = `bRate` and a parameter moving at t′ = `tRate`. t = 0 gives a, t = 1
 * gives b exactly.
 */
export function slerpWithDerivative(
  a: Quaternion,
  aRate: Quaternion,
  b: Quaternion,
  bRate: Quaternion,
  t: number,
  tRate: number,
): QuaternionWithDerivative {
  const aConjugate = conjugate(a);
  const c = multiplyUnchecked(aConjugate, b);
  const cRateLeft = multiplyUnchecked(conjugate(aRate), b);
  const cRateRight = multiplyUnchecked(aConjugate, bRate);
  const dw = cRateLeft[0] + cRateRight[0];
  const dv: readonly [number, number, number] = [
    cRateLeft[1] + cRateRight[1],
    cRateLeft[2] + cRateRight[2],
    cRateLeft[3] + cRateRight[3],
  ];
  const w = c[0];
  const s = Math.sqrt(c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
  const n = s * s + w * w;
  const theta = Math.atan2(s, w);
  let vHat: readonly [number, number, number];
  let g: number;
  let sRate: number;
  if (s > 0) {
    vHat = [c[1] / s, c[2] / s, c[3] / s];
    g = Math.sin(t * theta) / s;
    sRate = vHat[0] * dv[0] + vHat[1] * dv[1] + vHat[2] * dv[2];
  } else if (w >= 0) {
    vHat = [0, 0, 0];
    g = w > 0 ? t / w : 0;
    sRate = 0;
  } else {
    vHat = [1, 0, 0];
    g = 0;
    sRate = 0;
  }
  const thetaRate = s > 0 ? (w * sRate - s * dw) / n : 0;
  const cosine = Math.cos(t * theta);
  const sine = Math.sin(t * theta);
  const r: Quaternion = [cosine, sine * vHat[0], sine * vHat[1], sine * vHat[2]];
  const bracket =
    tRate * theta * cosine + sRate * ((t * cosine * w) / n - g) - (t * cosine * s * dw) / n;
  const rRate: Quaternion = [
    -sine * (tRate * theta + t * thetaRate),
    g * dv[0] + bracket * vHat[0],
    g * dv[1] + bracket * vHat[1],
    g * dv[2] + bracket * vHat[2],
  ];
  const left = multiplyUnchecked(aRate, r);
  const right = multiplyUnchecked(a, rRate);
  const derivative: Quaternion = [
    left[0] + right[0],
    left[1] + right[1],
    left[2] + right[2],
    left[3] + right[3],
  ];
  const value = t === 1 ? b : t === 0 ? a : multiplyUnchecked(a, r);
  return { value, derivative };
}

/** A fixed end: its rate is zero. */
export const AT_REST: Quaternion = ZERO_QUATERNION;
