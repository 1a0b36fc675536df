/**
 * Frames along a curve (the lecture's "Following a path"): Frenet with its fix and its flaws,
 * the rotation method (three.js `computeFrenetFrames`), the rotation-minimizing frame by double
 * reflection, closing a closed curve's seam, up-vector frames, tilt, banking, anticipation, and
 * the twist of one method against another. Pure functions over `Curve` and its arc-length
 * parametrization; see the "Frames" section of src/core/README.md.
 */
export * from './frame';
export * from './samples';
export { frenetFrame, frenetFrames, curvatureJumps } from './frenet';
export type { FrenetFrames, FrenetFlip, UndefinedRun, CurvatureJump } from './frenet';
export { rotationMethodFrames, startNormal } from './rotation-method';
export { doubleReflectionFrames, doubleReflectionStep } from './double-reflection';
export { seamAngle, closeFrames, type ClosedFrames } from './closed';
export * from './up-vector';
export * from './tilt';
export {
  bankAngle,
  bankedFrameAt,
  objectSpeed,
  type BankedFrame,
  type BankingOptions,
} from './banking';
export * from './anticipation';
export * from './twist';
export { helixFrenetFrame, helixRotationMinimizingFrame } from './helix-frame';
export * from './frame-track';
export * from './frame-mode';
