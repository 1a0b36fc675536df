/**
 * Smoothing orientation samples (unit quaternions [w, x, y, z]). q and −q are one rotation, so
 * raw samples may jump between the two covers; a linear filter across such a jump averages
 * towards zero. Hence, in the lecture's own rule for interpolating keys (the sign of q₁·q₂):
 * 1. align signs: qᵢ ← −qᵢ whenever qᵢ·qᵢ₋₁ < 0 (against the already aligned qᵢ₋₁), so the
 *    sequence is continuous in ℝ⁴;
 * 2. filter the four components with the weights of any linear smoother (its end mode too);
 * 3. renormalize each result (rotation/quaternion.ts `normalize`).
 * For samples close together this is the first-order approximation of a weighted mean on the
 * sphere (the chordal L² mean): error O(θ²) in the angle spread θ of one window; degenerate input:
 * a filtered sum of norm 0 (opposed samples the alignment could not fix, e.g. a 180° flip
 * within one sample step) falls back to the aligned input sample; `fallbacks` counts them.
 * NaN or ±Infinity in a sample raises RangeError. O(N(2m + 1)).
 */
import {
  isFiniteQuaternion,
  requireFiniteQuaternion,
  type Quaternion,
} from '../rotation/quaternion';
import { filterChannelInto, type EndMode } from './fir';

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

/** Orientation samples as four component arrays (w, x, y, z): the allocation-free form. */
export interface QuaternionChannels {
  readonly w: Float64Array;
  readonly x: Float64Array;
  readonly y: Float64Array;
  readonly z: Float64Array;
}

/** The channel form's result: the smoothed unit quaternions as channels. */
export interface OrientationChannelSmoothing {
  readonly channels: QuaternionChannels;
  readonly flipped: number;
  readonly fallbacks: number;
}

const COMPONENTS = ['w', 'x', 'y', 'z'] as const;

/** Four zero channels of n samples. */
export function createQuaternionChannels(n: number): QuaternionChannels {
  return {
    w: new Float64Array(n),
    x: new Float64Array(n),
    y: new Float64Array(n),
    z: new Float64Array(n),
  };
}

/** Quaternion samples as channels (each checked: four finite numbers, else RangeError). */
export function quaternionChannelsOf(
  samples: readonly Quaternion[],
  name = 'orientations',
): QuaternionChannels {
  const out = createQuaternionChannels(samples.length);
  for (let i = 0; i < samples.length; i++) {
    const q = samples[i]!;
    if (q.length !== 4 || !isFiniteQuaternion(q)) requireFiniteQuaternion(q, `${name}[${i}]`);
    out.w[i] = q[0];
    out.x[i] = q[1];
    out.y[i] = q[2];
    out.z[i] = q[3];
  }
  return out;
}

/** Channels as quaternion tuples. */
export function quaternionsOf(channels: QuaternionChannels): Quaternion[] {
  const { w, x, y, z } = channels;
  const out = new Array<Quaternion>(w.length);
  for (let i = 0; i < w.length; i++) out[i] = [w[i]!, x[i]!, y[i]!, z[i]!];
  return out;
}

let alignedWork: QuaternionChannels = createQuaternionChannels(0);

/**
 * `smoothOrientations` on channels: the same three steps, the same results bit for bit (tested),
 * with no tuple per sample. Sign alignment and the finiteness check are one pass into a
 * module-level work array (reused between calls), the four components are filtered into `out`,
 * and each result is renormalized in place (a zero sum takes the normalized aligned input, or the
 * aligned input itself when that is zero too, as `smoothOrientations`).
 */
export function smoothOrientationChannels(
  channels: QuaternionChannels,
  weights: readonly number[],
  ends: EndMode = 'shrink',
): OrientationChannelSmoothing {
  return smoothOrientationChannelsInto(
    createQuaternionChannels(channels.w.length),
    channels,
    weights,
    ends,
  );
}

/** The channel form into `out` (four arrays of the input's length, none an input array). */
export function smoothOrientationChannelsInto(
  out: QuaternionChannels,
  channels: QuaternionChannels,
  weights: readonly number[],
  ends: EndMode = 'shrink',
): OrientationChannelSmoothing {
  const n = channels.w.length;
  for (const c of COMPONENTS) {
    if (channels[c].length !== n) throw new RangeError('channels: w, x, y and z differ in length');
    if (out[c].length !== n) throw new RangeError(`out: w, x, y and z must have length ${n}`);
    for (const d of COMPONENTS) {
      if (out[c] === channels[d]) throw new RangeError('out must not be an input channel');
      if (c !== d && out[c] === out[d]) throw new RangeError('out: four different arrays');
    }
  }
  if (alignedWork.w.length < n) alignedWork = createQuaternionChannels(n);
  const aligned = alignedWork;
  const { w: iw, x: ix, y: iy, z: iz } = channels;
  const { w: aw, x: ax, y: ay, z: az } = aligned;
  let flipped = 0;
  for (let i = 0; i < n; i++) {
    const w = iw[i]!;
    const x = ix[i]!;
    const y = iy[i]!;
    const z = iz[i]!;
    if (!Number.isFinite(w) || !Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
      throw new RangeError(
        `orientations[${i}] must be four finite numbers [w, x, y, z], got [${w}, ${x}, ${y}, ${z}]`,
      );
    }
    const d = i > 0 ? aw[i - 1]! * w + ax[i - 1]! * x + ay[i - 1]! * y + az[i - 1]! * z : 1;
    if (d < 0) {
      flipped++;
      aw[i] = -w;
      ax[i] = -x;
      ay[i] = -y;
      az[i] = -z;
    } else {
      aw[i] = w;
      ax[i] = x;
      ay[i] = y;
      az[i] = z;
    }
  }
  const filter = Float64Array.from(weights);
  for (const c of COMPONENTS) {
    const input = n === aligned[c].length ? aligned[c] : aligned[c].subarray(0, n);
    filterChannelInto(out[c], input, filter, ends);
  }
  const { w: ow, x: ox, y: oy, z: oz } = out;
  let fallbacks = 0;
  for (let i = 0; i < n; i++) {
    let w = ow[i]!;
    let x = ox[i]!;
    let y = oy[i]!;
    let z = oz[i]!;
    let length = Math.sqrt(w * w + x * x + y * y + z * z);
    if (!(length > 0)) {
      // The filtered sum has no direction: the aligned input, normalized when it can be.
      fallbacks++;
      w = aw[i]!;
      x = ax[i]!;
      y = ay[i]!;
      z = az[i]!;
      length = Math.sqrt(w * w + x * x + y * y + z * z);
      if (!(length > 0)) length = 1;
    }
    ow[i] = w / length;
    ox[i] = x / length;
    oy[i] = y / length;
    oz[i] = z / length;
  }
  return { channels: out, flipped, fallbacks };
}

/** The tuple form: the same as `smoothOrientationChannels` on `quaternionChannelsOf(samples)`. */
export function smoothOrientations(
  samples: readonly Quaternion[],
  weights: readonly number[],
  ends: EndMode = 'shrink',
): OrientationSmoothing {
  const { channels, flipped, fallbacks } = smoothOrientationChannels(
    quaternionChannelsOf(samples),
    weights,
    ends,
  );
  return { orientations: quaternionsOf(channels), flipped, fallbacks };
}
