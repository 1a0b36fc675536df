/**
 * Speed presets as data: one per function of the lecture's "Speed control" section, and the
 * lecture's own example, "start at position A, accelerate till frame 20, move at constant speed
 * till frame 35, decelerate slowly till frame 60 and end at position B": with the motion on
 * frames 0…60 that is the parabolic ease with t₁ = 20/60 and t₂ = 35/60.
 */
import { requireFinite } from '../errors';
import type { SpeedFunctionSpec } from './speed-function';

export interface SpeedPreset {
  readonly id: string;
  readonly name: string;
  readonly description: string;
  readonly spec: SpeedFunctionSpec;
  /** The timeline length the preset was written for, when it speaks of frames. */
  readonly frames: number | null;
}

/**
 * The parabolic ease of a motion that accelerates until frame `accelerateUntil`, cruises until
 * `cruiseUntil` and stops at `stopAt` (frames counted from 0; 0 ≤ accelerateUntil ≤ cruiseUntil ≤
 * stopAt, stopAt > 0). Raises RangeError otherwise.
 */
export function parabolicFromFrames(
  accelerateUntil: number,
  cruiseUntil: number,
  stopAt: number,
): SpeedFunctionSpec {
  requireFinite(accelerateUntil, 'accelerateUntil');
  requireFinite(cruiseUntil, 'cruiseUntil');
  requireFinite(stopAt, 'stopAt');
  if (!(
    0 <= accelerateUntil &&
    accelerateUntil <= cruiseUntil &&
    cruiseUntil <= stopAt &&
    stopAt > 0
  )) {
    throw new RangeError(
      `frames must satisfy 0 ≤ ${accelerateUntil} ≤ ${cruiseUntil} ≤ ${stopAt} and end after 0`,
    );
  }
  return { kind: 'parabolic', t1: accelerateUntil / stopAt, t2: cruiseUntil / stopAt };
}

export const LECTURE_EXAMPLE_PRESET: SpeedPreset = {
  id: 'lecture-example',
  name: 'Lecture example (frames 20, 35, 60)',
  description:
    'Start at A, accelerate until frame 20, constant speed until frame 35, decelerate until frame 60 and stop at B.',
  spec: parabolicFromFrames(20, 35, 60),
  frames: 60,
};

export const SPEED_PRESETS: readonly SpeedPreset[] = [
  {
    id: 'constant',
    name: 'Constant speed',
    description: 'Equal distance in equal time: s(t) = t.',
    spec: { kind: 'constant' },
    frames: null,
  },
  {
    id: 'sine',
    name: 'Sine ease-in/ease-out',
    description: 'S(t) = ½(sin(πt − π/2) + 1): from rest to rest, fastest at the middle.',
    spec: { kind: 'sine' },
    frames: null,
  },
  {
    id: 'sine-cruise',
    name: 'Sine ease with constant middle',
    description: 'Sine ease-in until t₁, constant speed until t₂, sine ease-out to the end.',
    spec: { kind: 'sine-cruise', t1: 0.25, t2: 0.75 },
    frames: null,
  },
  {
    id: 'parabolic',
    name: 'Constant acceleration',
    description: 'Constant acceleration until t₁, constant speed until t₂, constant deceleration.',
    spec: { kind: 'parabolic', t1: 0.25, t2: 0.75 },
    frames: null,
  },
  LECTURE_EXAMPLE_PRESET,
  {
    id: 'keys',
    name: 'Distance–time keys',
    description: 'A curve through ⟨t, s, v⟩ constraints; drag keys and tangents.',
    spec: {
      kind: 'keys',
      keys: [
        { t: 0, s: 0, v: 0 },
        { t: 0.5, s: 0.4, v: null },
        { t: 1, s: 1, v: 0 },
      ],
      monotone: false,
    },
    frames: null,
  },
  {
    id: 'css-ease',
    name: 'CSS ease',
    description: 'The browser default, cubic-bezier(0.25, 0.1, 0.25, 1).',
    spec: { kind: 'css', x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 },
    frames: null,
  },
  {
    id: 'css-ease-in-out',
    name: 'CSS ease-in-out',
    description: 'cubic-bezier(0.42, 0, 0.58, 1).',
    spec: { kind: 'css', x1: 0.42, y1: 0, x2: 0.58, y2: 1 },
    frames: null,
  },
];
