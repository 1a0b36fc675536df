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
 * A speed (fractions of the path per unit of normalized time) above −1e-12 is a stop, not a
 * reversal: a Hermite piece whose slope is exactly 0 at a key evaluates to ≈ −1e-16 beside it,
 * and the speeds of an ease are O(1). Used by the backward-motion detector of speed keys.
 */
export const REVERSE_SPEED_TOLERANCE = 1e-12;

/**
 * The |x(u) − time| at which browsers stop solving a CSS cubic-bezier (Chromium's
 * gfx::CubicBezier kBezierEpsilon). Used only to reproduce what a browser shows.
 */
export const CSS_BEZIER_BROWSER_EPSILON = 1e-7;

/**
 * |x(u) − time| to which the distance–time form of a CSS cubic-bezier solves for u: a few ulps
 * of a time in [0, 1], so s, v and a are consistent to round-off (Newton converges there in 2–4
 * steps from the browser's first guess).
 */
export const CSS_BEZIER_EXACT_EPSILON = 4e-16;

/**
 * |sin| of the middle Euler angle at or above which the decomposition counts as gimbal lock (the
 * first and last axes line up, only their sum or difference is defined). three.js's value, kept so
 * our Euler angles agree with its `Euler.setFromRotationMatrix` there too: |cos| ≈ 4.5e-4 at the
 * threshold, where atan2 of the two products still has ≈12 good digits.
 */
export const EULER_GIMBAL_LOCK_SINE = 0.9999999;

/**
 * |a + b| of two unit vectors below which they count as opposite in the rotation between them:
 * any axis perpendicular to a then maps a to within 1e-12 of b, while the true axis (from the
 * tiny a + b) would carry only ≈4 good digits.
 */
export const OPPOSITE_UNIT_VECTORS = 1e-12;

/**
 * Default u(s) error of the arc-length parametrization. 1e-11 leaves a factor 10 of margin under
 * the 1e-10 the benchmark demands, for the places between the points where the error is estimated.
 */
export const PARAMETRIZATION_TOLERANCE = 1e-11;

/**
 * Catmull-Rom knot spacings |Pᵢ₊₁ − Pᵢ|^α below this are treated as repeated points (three.js
 * CatmullRomCurve3's guard, kept at its value 1e-4 so both give the same curve). It is absolute,
 * not relative: for centripetal spacing it means points closer than 1e-8 scene units.
 */
export const CATMULL_ROM_REPEATED_POINT = 1e-4;

/**
 * A Cholesky pivot of the normal equations NᵀN below this fraction of the largest diagonal entry
 * counts as a breakdown: NᵀN is then singular to working precision (κ(NᵀN) ≳ 1/(n·ε) needs a
 * pivot near n·ε relative). 64·ε ≈ 1.4e-14 covers fits of up to 64 control points.
 */
export const CHOLESKY_PIVOT_RELATIVE = 64 * Number.EPSILON;

/**
 * Largest 2-norm condition number κ(N) of a least-squares matrix that the QR solver accepts:
 * beyond ~1/(m·ε) the computed coefficients carry no correct digit. 1e13 leaves ≥ 2 digits for
 * the few hundred samples a fit has.
 */
export const LEAST_SQUARES_MAX_CONDITION = 1e13;

/**
 * Absolute floor (radians) of the adaptive integration of the angle turned by a rotation path.
 * Angles below 1e-15 rad are round-off in any quaternion; without a floor, a path whose |ω| is
 * pure noise (lerp through the zero quaternion, |ω| ~ 1e-17/|q|) would be refined without end.
 */
export const ANGLE_TURNED_ABSOLUTE_TOLERANCE = 1e-15;

// ---------------------------------------------------------------------------------------------
// Frames along a curve and cameras (core/frames, core/camera).

/**
 * The Frenet frame counts as undefined where the curvature times the curve's length,
 * κ·L = |P′ × P″|·L / |P′|³, is below this (dimensionless). On a straight run P′ × P″ is pure
 * round-off, ≈ ε·|P′||P″|, so κL ≈ 1e-16 there; at the threshold the binormal's direction carries
 * a round-off error of ≈ ε/1e-8 ≈ 1e-8 rad, the most a frame can lose before it is noise.
 */
export const FRENET_RELATIVE_CURVATURE = 1e-8;

/**
 * A tangent is missing where the speed |P′| is below this fraction of the mean speed L (u runs
 * over [0, 1], so L is the mean of |P′|): the same threshold as `RELATIVE_SPEED_ZERO`, kept
 * separate because the frames also need it for curves of length 0 (then every speed counts as 0).
 */
export const FRAME_RELATIVE_SPEED_ZERO = 1e-12;

/**
 * Two unit vectors count as parallel (an up vector along the tangent, a view along the up) where
 * the sine of their angle is below this. The frame built from their cross product would carry a
 * round-off error of ≈ ε/sin ≈ 1e-7 rad at the threshold: still a usable frame, but one that a
 * tiny move can spin; below it the previous roll is kept.
 */
export const PARALLEL_UNIT_VECTORS_SINE = 1e-9;

/**
 * The left limit of the curvature vector at an inner breakpoint u_b is taken at u_b − 1e-9 (the
 * curves return right-sided derivatives at a joint). The curvature vector is smooth inside a
 * segment, so the offset adds an error ≈ 1e-9·|dK/du|, far below any jump worth showing.
 */
export const BREAKPOINT_LEFT_OFFSET = 1e-9;

/**
 * A jump |K⁺ − K⁻| of the curvature vector at a breakpoint is reported where it exceeds this
 * fraction of 1/L (a dimensionless κL of 1e-6): above the 1e-9 error of the left limit by three
 * orders, far below a switch the eye can see.
 */
export const CURVATURE_JUMP_RELATIVE = 1e-6;

/**
 * A camera's center of interest closer to the camera than this fraction of the scene's size
 * (passed by the caller, 1 by default) leaves no view direction: the previous view is kept.
 */
export const CENTER_OF_INTEREST_RELATIVE_DISTANCE = 1e-9;

// ---------------------------------------------------------------------------------------------
// Inbetweening (core/inbetween): key shapes, alignment, Reeves's moving points.
// ---------------------------------------------------------------------------------------------

/**
 * Two alignment costs closer than this fraction of Σ|a|² + Σ|b|² are a tie (the earlier
 * candidate is kept). The FFT computes the costs to ≈ ε·log₂(size)·(Σ|a|² + Σ|b|²), about
 * 3e-15 for 1,000 points; 1e-10 keeps a regular polygon's equal offsets from flickering between
 * runs of nearly equal round-off, and is far below any difference a user could see.
 */
export const ALIGNMENT_TIE_RELATIVE = 1e-10;

/**
 * Arc-length fractions of moving points (and their distance to a shape's ends) closer than this
 * count as the same place on a key shape: 1e-12 is ~100× the parametrization's u error, so a
 * point set exactly at an end, or two set at one place, are recognized as such.
 */
export const MOVING_POINT_FRACTION_TOLERANCE = 1e-12;

/**
 * A cross product |d₁ × d₂| below this fraction of |d₁|·|d₂| makes two segments parallel in the
 * self-intersection test (sin of the angle between them ≈ 1e-12: an intersection parameter would
 * carry no correct digit); parallel segments are then tested for a collinear overlap.
 */
export const SEGMENT_PARALLEL_SINE = 1e-12;

// ── Smoothing (core/smoothing) ──────────────────────────────────────────────────────────────

/**
 * A kernel shrunk to the samples inside the data ('shrink' and 'fixed' end modes) is
 * renormalized by the sum of its remaining weights; below this the sum carries no digit of a
 * kernel summing to 1 (a signed kernel whose in-range taps cancel) and the input sample is kept.
 */
export const KERNEL_WEIGHT_SUM_FLOOR = 1e-12;

/**
 * A reflection vector v with v·v at or below 1e-300 is not used by the double-reflection step:
 * 2/(v·v) would overflow to Infinity (and Infinity·0 is NaN). Such a v is 1e-150 long, far below
 * round-off of any drawn curve, so dropping the reflection changes nothing visible.
 */
export const REFLECTION_MIN_SQUARED_LENGTH = 1e-300;

/**
 * A transported normal whose component along the new tangent exceeds this is made perpendicular
 * again. Double reflection keeps |r·T| at round-off (≈1e-16) on every smooth sampling; only a
 * cusp sampled from both sides (T reverses, a reflection is skipped) leaves a larger one.
 */
export const TRANSPORTED_NORMAL_ALONG_TANGENT = 1e-12;

// ── Surfaces (core/surface) ─────────────────────────────────────────────────────────────────

/**
 * Newton on the plane-cut equation g(μ) = y − f(x, z) stops at |g| ≤ this × (1 + |f|): about 50 ε
 * relative, a few ulps above where evaluating f itself rounds, so the quadratic convergence is
 * not spent chasing round-off.
 */
export const PLANE_CUT_NEWTON_TOLERANCE = 1e-14;

/**
 * The plane-cut line along w must cross the surface: g_μ = w·(−f_x, 1, −f_z) below this means it
 * grazes it (the cut folds over, or the surface is near vertical there) and the trace stops.
 */
export const PLANE_CUT_MIN_SLOPE = 1e-8;

/**
 * Steepest descent has arrived at a minimum when |∇f| falls below this (a slope of 1e-9: the
 * direction −∇f/|∇f| is then dominated by round-off of f's derivatives, ~1e-16 × |f|/h).
 */
export const DESCENT_GRADIENT_FLOOR = 1e-9;
