/**
 * Every named epsilon of the core, in one place, each with the reason for its value.
 * Tolerances on lengths are relative to the size of the input where that is right.
 */

/** Machine epsilon for doubles, 2⁻⁵². */
export const MACHINE_EPSILON = Number.EPSILON;

/**
 * A speed |P′(u)| below this fraction of the curve's typical speed counts as zero (a cusp or a
 * stationary point). 1e-12 sits well above round-off in |P′| (≈1e-16 relative) and far below any
 * speed a drawn curve has away from a cusp.
 */
export const RELATIVE_SPEED_ZERO = 1e-12;

/**
 * Default relative tolerance of the adaptive arc-length integrators: 1e-13 of the length is a
 * few hundred ulps, the most a sum of many positive terms can promise.
 */
export const ARC_LENGTH_RELATIVE_TOLERANCE = 1e-13;

/** Default tolerance on u for the root finders of u(s): a few ulps of a parameter in [0, 1]. */
export const PARAMETER_TOLERANCE = 1e-14;

/** Below this angle (radians) slerp's sin θ in the denominator loses digits; nlerp is used. */
export const SLERP_SMALL_ANGLE = 1e-6;

/**
 * Catmull-Rom knot spacings |Pᵢ₊₁ − Pᵢ|^α below this are treated as repeated points (three.js
 * CatmullRomCurve3's guard, kept at its value 1e-4 so both give the same curve). It is absolute,
 * not relative: for centripetal spacing it means points closer than 1e-8 scene units.
 */
export const CATMULL_ROM_REPEATED_POINT = 1e-4;
