/**
 * The twist of a frame method: the roll of its frames about the tangent relative to a reference
 * (the rotation-minimizing frame), against s. A rotation-minimizing frame has twist 0 by
 * definition; Frenet's twist grows with the torsion (∫τ ds) and jumps at a flip; an up-vector
 * frame's twist shows how much it turns about the path to stay upright. The frame lab plots it.
 */
import { signedAngleAbout, type Frame } from './frame';

/**
 * Roll angles (radians) of `frames[i]` relative to `reference[i]` about the reference tangent,
 * unwrapped so that consecutive values differ by less than π (a continuous curve to plot; a
 * Frenet flip shows as a step of ≈ π). Both lists must be the same length (RangeError).
 * Exact to round-off per sample.
 */
export function twistAngles(frames: readonly Frame[], reference: readonly Frame[]): number[] {
  if (frames.length !== reference.length) {
    throw new RangeError(
      `frames and reference differ in length (${frames.length}, ${reference.length})`,
    );
  }
  const angles: number[] = [];
  let previous = 0;
  frames.forEach((frame, i) => {
    const ref = reference[i] as Frame;
    let angle: number = signedAngleAbout(ref.tangent, ref.normal, frame.normal);
    if (i > 0) angle += 2 * Math.PI * Math.round((previous - angle) / (2 * Math.PI));
    angles.push(angle);
    previous = angle;
  });
  return angles;
}
