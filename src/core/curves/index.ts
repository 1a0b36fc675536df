/**
 * The curve families of the lecture's space function P(u), u ∈ [0, 1], each with exact first and
 * second derivatives: polyline, Bézier of any degree, cubic Hermite, Catmull-Rom (uniform with
 * tension, centripetal, chordal), uniform / clamped / closed B-splines of order k with their
 * basis functions, the helix, the matrix form Uᵀ M B of the cubic families, and `createSpline`,
 * the one factory the scene model uses.
 *
 * Degenerate-input policy (see the core README): the family factories raise a RangeError for
 * NaN/±Infinity and for lists they cannot build (no points, a B-spline order outside 2 … n);
 * `createSpline` never throws for a finite list and reports in `fallback` what it changed;
 * evaluating at u = NaN raises a RangeError, u outside [0, 1] is clamped.
 */
export type { Curve } from './curve';
export { clampUnit } from './curve';

export type { PolylineCurve } from './polyline';
export { createPolyline } from './polyline';

export type { BezierCurve } from './bezier';
export {
  bernstein,
  createBezier,
  createCubicBezier,
  createQuadraticBezier,
  deCasteljau,
  hodograph,
  splitBezier,
} from './bezier';

export type { KnotVector, NonZeroBasis } from './bspline-basis';
export {
  basisDerivatives,
  basisFunction,
  basisFunctionDerivative,
  basisRow,
  clampedKnots,
  findSpan,
  knotDomain,
  nonZeroBasis,
  uniformKnots,
} from './bspline-basis';

export type { BSplineCurve, BSplineOptions } from './bspline';
export { createBSpline } from './bspline';

export type { CubicSegment, PiecewiseCubicCurve } from './piecewise-cubic';
export { hermiteSegmentCoefficients } from './piecewise-cubic';

export { createHermiteSegment, createPiecewiseHermite, hermiteBasis } from './hermite';

export type { CatmullRomCurve, CatmullRomOptions, CatmullRomParametrization } from './catmull-rom';
export {
  catmullRomTangents,
  createCatmullRom,
  parametrizationExponent,
  segmentNeighbourhood,
} from './catmull-rom';

export type { HelixCurve } from './helix';
export { createHelix, helixArcLength } from './helix';

export type { BezierMode, SplineCurve, SplineDescription, SplineType } from './spline';
export { createSpline } from './spline';

export type {
  CubicFamily,
  Geometry,
  MatrixForm,
  MatrixRow,
  SegmentGeometryOptions,
} from './matrix-form';
export {
  blendingWeights,
  evaluateMatrixForm,
  matrixForm,
  powerCoefficients,
  segmentGeometry,
} from './matrix-form';
