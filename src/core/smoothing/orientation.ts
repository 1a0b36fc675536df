/**
 * Smoothing orientation samples (unit quaternions [w, x, y, z]). q and −q are one rotation, so
 * raw samples may jump between the two covers; a linear filter across such a jump averages
 * towards zero. Hence, in the lecture's own rule for interpolating keys (the sign of q₁·q₂):
 * 1. align signs: qᵢ ← −qᵢ whenever qᵢ·qᵢ₋₁ < 0 (against the already aligned qᵢ₋₁), so the
 *    sequence is continuous in ℝ⁴;
 * 2. filter the four components with the weights of any linear smoother (its end mode too);
 * 3. renormalize each result (rotation/quaternion.ts `normalize`).
 * For samples close together this is the first-order approximation of a weighted mean on the
 * sphere (the chordal L² mean): error O(θ²) in the angle spread θ of a window. Degenerate input:
 * a filtered sum of norm 0 (opposed samples the alignment could not fix, e.g. a 180° flip
 * within one sample step) falls back to the aligned input sample; `fallbacks` counts them.
 * NaN or ±Infinity in a sample raises RangeError. O(N(2m + 1)).
 */
import {
  isFiniteQuaternion,
  normalize,
  requireFiniteQuaternion,
  type Quaternion,
} from '../rotation/quaternion';
import { filterChannel, type EndMode } from './fir';

export interface OrientationSmoothing {
  readonly orientations: readonly Quaternion[];
  /** How many samples were sign-flipped by the alignment. */
  readonly flipped: number;
  /** How many filtered sums had norm 0 and kept the aligned input. */
  readonly fallbacks: number;
}

/** Step 1 alone: qᵢ·qᵢ₋₁ ≥ 0 for every i. */
export function alignQuaternionSigns(samples: readonly Quaternion[]): {
  orientations: Quaternion[];
  flipped: number;
} {
  const out: Quaternion[] = [];
  let flipped = 0;
  samples.forEach((q, i) => {
    if (!isFiniteQuaternion(q) || q.length !== 4) requireFiniteQuaternion(q, `orientations[${i}]`);
    const previous = out[i - 1];
    const d = previous
      ? previous[0] * q[0] + previous[1] * q[1] + previous[2] * q[2] + previous[3] * q[3]
      : 1;
    if (d < 0) {
      flipped++;
      out.push([-q[0], -q[1], -q[2], -q[3]]);
    } else out.push(q);
  });
  return { orientations: out, flipped };
}

export function smoothOrientations(
  samples: readonly Quaternion[],
  weights: readonly number[],
  ends: EndMode = 'shrink',
): OrientationSmoothing {
  const { orientations: aligned, flipped } = alignQuaternionSigns(samples);
  const n = aligned.length;
  const w = Float64Array.from(weights);
  const channels = [0, 1, 2, 3].map((c) =>
    filterChannel(
      Float64Array.from(aligned, (q) => q[c]!),
      w,
      ends,
    ),
  );
  let fallbacks = 0;
  const orientations = new Array<Quaternion>(n);
  for (let i = 0; i < n; i++) {
    const q = normalize([channels[0]![i]!, channels[1]![i]!, channels[2]![i]!, channels[3]![i]!]);
    if (q === null) {
      fallbacks++;
      orientations[i] = normalize(aligned[i]!) ?? aligned[i]!;
    } else orientations[i] = q;
  }
  return { orientations, flipped, fallbacks };
}
