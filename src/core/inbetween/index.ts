/**
 * Keyframe inbetweening (the lecture's "Keyframe systems"): key shapes, same-count and
 * control-point interpolation, arc-length resampling with start-point and winding alignment,
 * Reeves's moving point constraints on a network of Coons patches, and diagnostics.
 */
export type { InbetweenFailure, KeyShape, Point2, ShapeKind } from './shape';
export { checkShape, polylineShape, shapeCurve } from './shape';
export type { MeasuredShape } from './resample';
export { measureShape, pointAtFraction, resampleByArcLength } from './resample';
export type { Alignment, AlignmentOptions, AlignmentResult } from './align';
export { alignClosedShapes, alignmentCost, applyAlignment } from './align';
export type {
  KeyInterpolationOptions,
  KeyInterpolationResult,
  ShapeKey,
  TimeInterpolation,
} from './key-interpolation';
export { checkSameCountKeys, interpolateKeyShapes } from './key-interpolation';
export type { ResampledPair, ResampleOptions } from './resampled';
export { DEFAULT_RESAMPLE_COUNT, interpolateResampled, resamplePair } from './resampled';
export type { CoonsBoundaries } from './coons-patch';
export { coonsPoint } from './coons-patch';
export type {
  MovingPoint,
  NetworkMovingPoint,
  ReevesAlignment,
  ReevesNetwork,
  ReevesOptions,
  ReevesPatch,
} from './reeves';
export { createReevesNetwork } from './reeves';
export type { PointMotion, SelfIntersection } from './diagnostics';
export { pointMotion, selfIntersections } from './diagnostics';
