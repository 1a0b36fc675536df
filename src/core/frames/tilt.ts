/**
 * The lecture's tilt ("a tilting value with respect to the default up vector"): a roll about the
 * tangent added to any frame, constant or keyed (a function of the sample, so of s, or of time
 * through the caller's distance–time function).
 */
import { rollFrameSample, type FrameSample } from './frame';

/** Tilt: radians, constant or per sample (index and arc length at hand). */
export type Tilt = number | ((sample: FrameSample, index: number) => number);

/**
 * Every frame rolled by its tilt (right-handed about the tangent: positive tilts the normal
 * towards the binormal). Exact to round-off; a non-finite tilt raises RangeError.
 */
export function tiltFrames(frames: readonly FrameSample[], tilt: Tilt): FrameSample[] {
  return frames.map((frame, index) => {
    const angle = typeof tilt === 'number' ? tilt : tilt(frame, index);
    if (!Number.isFinite(angle)) {
      throw new RangeError(`tilt must be finite, got ${String(angle)} at sample ${index}`);
    }
    return angle === 0 ? frame : rollFrameSample(frame, angle);
  });
}
