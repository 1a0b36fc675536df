/**
 * One serializable description per speed control, and the factory that turns it into a
 * DistanceTime. The shape matches the scene's `SpeedSpec` field by field, so the sim can pass its
 * value straight in (the core does not import the sim: layers point one way).
 */
import { constantSpeed } from './constant-speed';
import { cssCubicBezier } from './css-cubic-bezier';
import type { DistanceTime } from './distance-time';
import { easeParabolic } from './ease-parabolic';
import { easeSine } from './ease-sine';
import { easeSineCruise } from './ease-sine-cruise';
import { generalDistanceTime, type DistanceTimeKey } from './general-distance-time';
import { monotoneKeys } from './monotone-fix';

export type SpeedFunctionSpec =
  | { readonly kind: 'constant' }
  | { readonly kind: 'sine' }
  | { readonly kind: 'sine-cruise'; readonly t1: number; readonly t2: number }
  | { readonly kind: 'parabolic'; readonly t1: number; readonly t2: number }
  | {
      readonly kind: 'keys';
      readonly keys: readonly DistanceTimeKey[];
      /** Apply the Fritsch–Carlson fix before building the curve. */
      readonly monotone: boolean;
    }
  | {
      readonly kind: 'css';
      readonly x1: number;
      readonly y1: number;
      readonly x2: number;
      readonly y2: number;
    };

/** Build the distance–time function a spec describes. Raises RangeError on invalid numbers. */
export function createDistanceTime(spec: SpeedFunctionSpec): DistanceTime {
  switch (spec.kind) {
    case 'constant':
      return constantSpeed;
    case 'sine':
      return easeSine;
    case 'sine-cruise':
      return easeSineCruise(spec.t1, spec.t2);
    case 'parabolic':
      return easeParabolic(spec.t1, spec.t2);
    case 'keys':
      return generalDistanceTime(spec.monotone ? monotoneKeys(spec.keys) : spec.keys);
    case 'css':
      return cssCubicBezier(spec.x1, spec.y1, spec.x2, spec.y2);
  }
}
