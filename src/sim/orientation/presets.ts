/**
 * Orientation presets: the lecture's demonstrations as data, each a function of the timeline's
 * length that returns the object's whole orientation spec (keys, method, path, ghosts), so that
 * one click (one undo step) sets the scene up.
 */
import { fromAxisAngle } from '../../core/rotation/axis-angle';
import { multiply, type Quaternion } from '../../core/rotation/quaternion';
import { degrees, toRadians } from '../../core/units';
import type { Vec3 } from '../../core/vector';
import type { OrientationSpec } from '../scene';

export interface OrientationPreset {
  readonly id: string;
  readonly label: string;
  /** What to look at, in one sentence. */
  readonly description: string;
  spec(frames: number): OrientationSpec;
}

/** The rotation by `angle` degrees about `axis`. */
export const rotationDegrees = (axis: Vec3, angle: number): Quaternion =>
  fromAxisAngle(axis, toRadians(degrees(angle)));

const IDENTITY: Quaternion = [1, 0, 0, 0];
const Y: Vec3 = [0, 1, 0];
const X: Vec3 = [1, 0, 0];
const Z: Vec3 = [0, 0, 1];

const keyed = (
  keys: readonly { frame: number; q: Quaternion }[],
  method: OrientationSpec['method'],
  longPath = false,
): OrientationSpec => ({ mode: 'keys', method, longPath, keys, ghosts: true });

export const ORIENTATION_PRESETS: readonly OrientationPreset[] = [
  {
    id: 'two-keys-170',
    label: 'Two keys 170° apart',
    description:
      'The slerp ghost turns at constant speed; lerp and nlerp rush through the middle (see the speed plot).',
    spec: (frames) =>
      keyed(
        [
          { frame: 0, q: IDENTITY },
          { frame: frames, q: rotationDegrees(Y, 170) },
        ],
        'slerp',
      ),
  },
  {
    id: 'two-keys-170-long',
    label: 'The same, the long way round',
    description:
      'q₂ replaced by −q₂: the same end orientation reached by turning 190° the other way.',
    spec: (frames) =>
      keyed(
        [
          { frame: 0, q: IDENTITY },
          { frame: frames, q: rotationDegrees(Y, 170) },
        ],
        'slerp',
        true,
      ),
  },
  {
    id: 'three-keys-chain-vs-squad',
    label: 'Three keys: chain vs squad',
    description:
      'Two turns of 90° in unequal times: the slerp chain changes speed and axis abruptly at the middle key (a kink), squad smoothly.',
    spec: (frames) =>
      keyed(
        [
          { frame: 0, q: IDENTITY },
          { frame: Math.round(frames / 3), q: rotationDegrees(Y, 90) },
          { frame: frames, q: multiply(rotationDegrees(X, 90), rotationDegrees(Y, 90)) },
        ],
        'squad',
      ),
  },
  {
    id: 'four-keys-tumble',
    label: 'Four keys: a tumble (Bézier)',
    description:
      'Keys about different axes: the slerp chain has corners on the sphere, the quaternion Bézier is smooth.',
    spec: (frames) =>
      keyed(
        [
          { frame: 0, q: IDENTITY },
          { frame: Math.round(frames / 3), q: rotationDegrees(Z, 80) },
          { frame: Math.round((2 * frames) / 3), q: rotationDegrees([1, 1, 0], 120) },
          { frame: frames, q: rotationDegrees([0, 1, 1], -100) },
        ],
        'bezier',
      ),
  },
  {
    id: 'half-turn',
    label: 'Half turn: 180° either way',
    description:
      'q₁·q₂ = 0: both paths are equally short, and the slightest change of a key flips the direction.',
    spec: (frames) =>
      keyed(
        [
          { frame: 0, q: IDENTITY },
          { frame: frames, q: rotationDegrees(Y, 180) },
        ],
        'slerp',
      ),
  },
];
