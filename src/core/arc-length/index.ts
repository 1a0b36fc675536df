/**
 * Arc length and u given s: every method of the lecture's "Curve length" and "Finding u given
 * s", each returning its value, its cost in curve evaluations and (where it has one) an error
 * estimate, plus the arc-length parametrization the rest of Motion Lab uses.
 */
export * from './method-result';
export * from './forward-differences';
export * from './adaptive-forward-differences';
export {
  gaussLegendreRule,
  integrateGaussLegendre,
  gaussLegendreArcLength,
  MIN_GAUSS_POINTS,
  MAX_GAUSS_POINTS,
  type GaussLegendreRule,
} from './gauss-legendre';
export { adaptiveGaussArcLength, type AdaptiveGaussOptions } from './adaptive-gauss';
export * from './analytic';
export type { RootFinderOptions } from './root-finding';
export { newtonRaphsonParameter } from './newton-raphson';
export { bisectionParameter } from './bisection';
export { safeguardedNewtonParameter } from './safeguarded-newton';
export * from './parametrization';
