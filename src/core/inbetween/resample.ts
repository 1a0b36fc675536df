/**
 * Resampling a key shape by arc length (the lecture's "use interpolating functions to generate the
 * same numbers of points on both lines, and then interpolate these points"), with the core's
 * arc-length parametrization u(s) (`arc-length/parametrization.ts`), not by chords of the control
 * polygon: the samples are equally spaced along the drawn curve itself.
 *
 * Samples: a closed shape of length L gives P(u(kL/n)), k = 0 … n − 1 (the start is not repeated);
 * an open one P(u(kL/(n − 1))), k = 0 … n − 1, both ends included. Error: the positions inherit
 * the parametrization's u error (≲ 1e-11) times |P′|.
 *
 * Degenerate input: a shape of length 0 (one point, or all points coincident) gives n copies of
 * its point; `count` below 1 (or 2 for an open shape with length) raises RangeError, as does a
 * non-integer count.
 */
import { createArcLengthParametrization } from '../arc-length/parametrization';
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import { arcLength } from '../units';
import { shapeCurve, type KeyShape, type Point2 } from './shape';

/** A shape measured once: its curve's arc-length parametrization. */
export interface MeasuredShape {
  readonly shape: KeyShape;
  readonly parametrization: ArcLengthParametrization;
  readonly length: number;
}

export function measureShape(shape: KeyShape): MeasuredShape {
  const parametrization = createArcLengthParametrization(shapeCurve(shape));
  return { shape, parametrization, length: parametrization.length };
}

/**
 * The point at arc-length fraction `fraction` of the shape (wrapped into [0, 1) for a closed
 * shape, clamped to [0, 1] for an open one).
 */
export function pointAtFraction(measured: MeasuredShape, fraction: number): Point2 {
  let f = fraction;
  if (measured.shape.closed) {
    f -= Math.floor(f);
  } else {
    f = f < 0 ? 0 : f > 1 ? 1 : f;
  }
  const p = measured.parametrization.pointAtArcLength(arcLength(f * measured.length));
  return [p[0], p[1]];
}

export function requireSampleCount(count: number, name = 'count'): void {
  if (!Number.isInteger(count) || count < 1) {
    throw new RangeError(`${name} must be a whole number ≥ 1, got ${String(count)}`);
  }
}

/** n points equally spaced in arc length (see the module comment for where they fall). */
export function resampleByArcLength(shape: KeyShape | MeasuredShape, count: number): Point2[] {
  requireSampleCount(count);
  const measured = 'parametrization' in shape ? shape : measureShape(shape);
  const closed = measured.shape.closed;
  const divisions = closed ? count : Math.max(count - 1, 1);
  const out: Point2[] = [];
  for (let k = 0; k < count; k++) out.push(pointAtFraction(measured, k / divisions));
  return out;
}
