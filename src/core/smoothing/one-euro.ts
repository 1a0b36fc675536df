/**
 * The One Euro filter (Casiez, Roussel & Vogel, "1€ Filter: A Simple Speed-based Low-pass Filter
 * for Noisy Input in Interactive Systems", CHI 2012, pp. 2527–2530), as published, per coordinate:
 *
 *   Tₑ = tᵢ − tᵢ₋₁ (seconds),  α(f_c) = 1/(1 + τ/Tₑ), τ = 1/(2π f_c)
 *   Ẋᵢ = (Xᵢ − X̂ᵢ₋₁)/Tₑ                 (the paper; 'raw' uses Xᵢ₋₁, as later reference code does)
 *   Ẋ̂ᵢ = α(d_cutoff) Ẋᵢ + (1 − α(d_cutoff)) Ẋ̂ᵢ₋₁
 *   f_c = min_cutoff + β |Ẋ̂ᵢ|
 *   X̂ᵢ = α(f_c) Xᵢ + (1 − α(f_c)) X̂ᵢ₋₁,   with X̂₀ = X₀, Ẋ̂₀ = 0.
 *
 * A first-order low-pass whose cutoff rises with speed: jitter is removed when the hand is still
 * (f_c = min_cutoff) and lag is cut when it moves. Causal (each output uses only samples up to
 * it), so it works on live input: `oneEuroStep` is the pure per-sample step (state in, state
 * out); `oneEuroFilter` runs it over a recording. At β = 0 it is the exponential moving average
 * with α(min_cutoff): lag (1 − α)/α samples on a ramp, response α/|1 − (1 − α)e^(−iω)|.
 *
 * Units: times in seconds, cutoffs in Hz, β in 1/(scene unit) (f_c grows by β Hz per scene unit
 * per second of speed). Domain: min_cutoff, d_cutoff > 0, β ≥ 0 (else RangeError). Degenerate
 * input: a sample whose time does not increase (Tₑ ≤ 0: a repeated timestamp of live input)
 * leaves the state unchanged and returns the previous output.
 */
import { requireFinite } from '../errors';
import type { Vec3 } from '../vector';
import type { ChannelSmoothing, Smoothing } from './linear-smoothing';
import {
  createChannels,
  requireFiniteChannels,
  requireFiniteSamples,
  requireFiniteTimes,
  requireOutputChannels,
  requirePositive,
  type Channels,
} from './samples';

export interface OneEuroParameters {
  /** Cutoff at rest, Hz (the paper's f_cmin; 1 Hz is its starting suggestion). */
  readonly minCutoff: number;
  /** Speed coefficient β ≥ 0. */
  readonly beta: number;
  /** Cutoff of the derivative's low-pass, Hz (default 1, the paper's value). */
  readonly derivativeCutoff?: number;
  /** The previous value the derivative is taken from: 'filtered' (the paper, default) or 'raw'. */
  readonly derivativeOf?: 'filtered' | 'raw';
}

export interface OneEuroState {
  readonly time: number;
  readonly raw: Vec3;
  readonly value: Vec3;
  readonly derivative: Vec3;
  /** The cutoff f_c of each coordinate at this sample, Hz. */
  readonly cutoff: Vec3;
}

/** α = 1/(1 + τ/Tₑ), τ = 1/(2π f_c), written r/(r + 1), r = 2π f_c Tₑ. */
export const oneEuroAlpha = (cutoff: number, period: number): number => {
  const r = 2 * Math.PI * cutoff * period;
  return r / (r + 1);
};

function checkParameters(parameters: OneEuroParameters): void {
  requirePositive(parameters.minCutoff, 'minCutoff');
  requireFinite(parameters.beta, 'beta');
  if (parameters.beta < 0) throw new RangeError(`beta must be ≥ 0, got ${parameters.beta}`);
  requirePositive(parameters.derivativeCutoff ?? 1, 'derivativeCutoff');
}

/** @internal The step, unchecked. */
function step(
  state: OneEuroState | null,
  time: number,
  x: Vec3,
  parameters: OneEuroParameters,
): OneEuroState {
  const minCutoff = parameters.minCutoff;
  if (state === null) {
    return {
      time,
      raw: x,
      value: x,
      derivative: [0, 0, 0],
      cutoff: [minCutoff, minCutoff, minCutoff],
    };
  }
  const period = time - state.time;
  if (!(period > 0)) return state;
  const alphaDerivative = oneEuroAlpha(parameters.derivativeCutoff ?? 1, period);
  const previous = (parameters.derivativeOf ?? 'filtered') === 'filtered' ? state.value : state.raw;
  const value: [number, number, number] = [0, 0, 0];
  const derivative: [number, number, number] = [0, 0, 0];
  const cutoff: [number, number, number] = [0, 0, 0];
  for (let axis = 0; axis < 3; axis++) {
    const rawDerivative = (x[axis]! - previous[axis]!) / period;
    const d = alphaDerivative * rawDerivative + (1 - alphaDerivative) * state.derivative[axis]!;
    const fc = minCutoff + parameters.beta * Math.abs(d);
    const a = oneEuroAlpha(fc, period);
    derivative[axis] = d;
    cutoff[axis] = fc;
    value[axis] = a * x[axis]! + (1 - a) * state.value[axis]!;
  }
  return { time, raw: x, value, derivative, cutoff };
}

/** One live sample through the filter: the new state; its `value` is the output. */
export function oneEuroStep(
  state: OneEuroState | null,
  time: number,
  sample: Vec3,
  parameters: OneEuroParameters,
): OneEuroState {
  checkParameters(parameters);
  requireFinite(time, 'time');
  requireFiniteSamples([sample], 'sample');
  return step(state, time, sample, parameters);
}

export interface OneEuroSmoothing extends Smoothing {
  /** f_c per sample (the largest of the three coordinates'), Hz. */
  readonly cutoffs: readonly number[];
}

/** The filter run over a recording: times in seconds (one per sample). */
export function oneEuroFilter(
  times: readonly number[],
  points: readonly Vec3[],
  parameters: OneEuroParameters,
): OneEuroSmoothing {
  checkParameters(parameters);
  requireFiniteSamples(points);
  if (times.length !== points.length) {
    throw new RangeError(`times (${times.length}) and points (${points.length}) differ in length`);
  }
  requireFiniteTimes(times);
  const out = new Array<Vec3>(points.length);
  const cutoffs = new Array<number>(points.length);
  let state: OneEuroState | null = null;
  for (let i = 0; i < points.length; i++) {
    state = step(state, times[i]!, points[i]!, parameters);
    out[i] = state.value;
    cutoffs[i] = Math.max(state.cutoff[0], state.cutoff[1], state.cutoff[2]);
  }
  return {
    method: `One Euro (${parameters.minCutoff} Hz, β = ${parameters.beta})`,
    points: out,
    weights: null,
    ends: 'causal',
    fallback: null,
    cutoffs,
  };
}

/**
 * The channel form (each coordinate filtered on its own, as `oneEuroStep` does), without the
 * per-sample state objects: the same outputs, for long recordings.
 */
export function oneEuroFilterChannels(
  times: ArrayLike<number>,
  channels: Channels,
  parameters: OneEuroParameters,
): ChannelSmoothing {
  return oneEuroFilterChannelsInto(createChannels(channels.x.length), times, channels, parameters);
}

/**
 * The channel form into `out` (three arrays of the input's length, none an input array). One
 * pass over the samples for all three coordinates: the time step Tₑ and α(d_cutoff), which do
 * not depend on the coordinate, are found once per sample (α(d_cutoff) only when Tₑ changes),
 * with the same arithmetic as `oneEuroAlpha`, so the outputs equal `oneEuroStep`'s bit for bit.
 */
export function oneEuroFilterChannelsInto(
  out: Channels,
  times: ArrayLike<number>,
  channels: Channels,
  parameters: OneEuroParameters,
): ChannelSmoothing {
  checkParameters(parameters);
  requireFiniteChannels(channels);
  requireOutputChannels(out, channels);
  const n = channels.x.length;
  if (times.length !== n) {
    throw new RangeError(`times (${times.length}) and samples (${n}) differ in length`);
  }
  requireFiniteTimes(times);
  const minCutoff = parameters.minCutoff;
  const beta = parameters.beta;
  const derivativeCutoff = parameters.derivativeCutoff ?? 1;
  const fromFiltered = (parameters.derivativeOf ?? 'filtered') === 'filtered';
  const { x: cx, y: cy, z: cz } = channels;
  const { x: ox, y: oy, z: oz } = out;
  if (n > 0) {
    let vx = cx[0]!;
    let vy = cy[0]!;
    let vz = cz[0]!;
    let rx = vx;
    let ry = vy;
    let rz = vz;
    let dx = 0;
    let dy = 0;
    let dz = 0;
    let time = times[0]!;
    let lastPeriod = NaN;
    let aD = 0;
    ox[0] = vx;
    oy[0] = vy;
    oz[0] = vz;
    for (let i = 1; i < n; i++) {
      const now = times[i]!;
      const period = now - time;
      if (period > 0) {
        if (period !== lastPeriod) {
          aD = oneEuroAlpha(derivativeCutoff, period);
          lastPeriod = period;
        }
        const keep = 1 - aD;
        const x = cx[i]!;
        const y = cy[i]!;
        const z = cz[i]!;
        dx = aD * ((x - (fromFiltered ? vx : rx)) / period) + keep * dx;
        dy = aD * ((y - (fromFiltered ? vy : ry)) / period) + keep * dy;
        dz = aD * ((z - (fromFiltered ? vz : rz)) / period) + keep * dz;
        // α(f_c) written out as oneEuroAlpha does: r = 2π f_c Tₑ, α = r/(r + 1).
        const qx = 2 * Math.PI * (minCutoff + beta * Math.abs(dx)) * period;
        const qy = 2 * Math.PI * (minCutoff + beta * Math.abs(dy)) * period;
        const qz = 2 * Math.PI * (minCutoff + beta * Math.abs(dz)) * period;
        const ax = qx / (qx + 1);
        const ay = qy / (qy + 1);
        const az = qz / (qz + 1);
        vx = ax * x + (1 - ax) * vx;
        vy = ay * y + (1 - ay) * vy;
        vz = az * z + (1 - az) * vz;
        rx = x;
        ry = y;
        rz = z;
        time = now;
      }
      ox[i] = vx;
      oy[i] = vy;
      oz[i] = vz;
    }
  }
  return {
    method: `One Euro (${parameters.minCutoff} Hz, β = ${parameters.beta})`,
    channels: out,
    weights: null,
    ends: 'causal',
    fallback: null,
  };
}
