/**
 * The frame modes an object on a path can have (the app's menu: tangent/Frenet, rotation method,
 * rotation-minimizing, up vector, banked, anticipating), each with the lecture's tilt on top, behind
 * one pure entry point. The table-based modes lay a `FrameTrack` once; banking and anticipation
 * are evaluated at s with the object's speed at that moment (`objectSpeed`).
 */
import type { ArcLengthParametrization } from '../arc-length/parametrization';
import type { Vec3 } from '../vector';
import { anticipationFrameAt, type AnticipationStatus } from './anticipation';
import { bankedFrameAt, type BankingOptions } from './banking';
import { rollFrame, type Frame } from './frame';
import { createFrameTrack, type FrameTrack } from './frame-track';
import type { UpVectorStatus } from './up-vector';
import { upVectorFrame } from './up-vector';
import { samplePathAt } from './samples';

export type FrameMode =
  | { readonly kind: 'frenet' }
  | { readonly kind: 'rotation-method' }
  | { readonly kind: 'rotation-minimizing'; readonly extraTurns?: number }
  | { readonly kind: 'up-vector'; readonly up?: Vec3 }
  | ({ readonly kind: 'banked'; readonly up?: Vec3; readonly lookAhead?: number } & BankingOptions)
  | { readonly kind: 'anticipating'; readonly lookAhead: number; readonly up?: Vec3 };

export type FrameModeKind = FrameMode['kind'];
export const FRAME_MODE_KINDS: readonly FrameModeKind[] = [
  'frenet',
  'rotation-method',
  'rotation-minimizing',
  'up-vector',
  'banked',
  'anticipating',
];

/** What the panel shows beside the frame ('ok' or the fallback taken). */
export type FrameModeStatus = 'ok' | UpVectorStatus | AnticipationStatus | 'frenet-undefined';

export interface ObjectFrame {
  readonly frame: Frame;
  readonly status: FrameModeStatus;
  /** The bank angle (radians) for 'banked', else 0. */
  readonly bank: number;
}

export interface ObjectFrames {
  readonly mode: FrameMode;
  /** The table behind the table-based modes (null for banked and anticipating). */
  readonly track: FrameTrack | null;
  /**
   * The frame at arc length s, rolled by `tilt` (radians). `speed` (scene units per second, the
   * object's real speed) matters for 'banked' only; `previous` is the up-vector fallback.
   */
  frameAt(
    s: number,
    context?: { readonly speed?: number; readonly tilt?: number; readonly previous?: Frame },
  ): ObjectFrame;
}

/**
 * Prepare a mode on a path (`steps` of the table, default 256; `closed` spreads the RMF's seam
 * and wraps look-aheads). Every frame it returns is finite and orthonormal (see the modes' own
 * fallbacks).
 */
export function createObjectFrames(
  path: ArcLengthParametrization,
  mode: FrameMode,
  options: { readonly steps?: number; readonly closed?: boolean } = {},
): ObjectFrames {
  const closed = options.closed ?? false;
  const steps = options.steps ?? 256;
  const tilted = (frame: Frame, tilt: number | undefined): Frame =>
    tilt ? rollFrame(frame, tilt) : frame;
  switch (mode.kind) {
    case 'frenet':
    case 'rotation-method':
    case 'rotation-minimizing': {
      const track = createFrameTrack(path, {
        method: mode.kind,
        steps,
        closed,
        ...(mode.kind === 'rotation-minimizing' ? { extraTurns: mode.extraTurns ?? 0 } : {}),
      });
      return {
        mode,
        track,
        frameAt(s, context = {}) {
          const frame = track.frameAt(s);
          const here = mode.kind === 'frenet' ? samplePathAt(path, s) : null;
          const undefinedHere =
            here !== null &&
            track.frenet !== null &&
            track.frenet.undefinedRuns.some((run) => here.s >= run.from && here.s <= run.to);
          return {
            frame: tilted(frame, context.tilt),
            status: undefinedHere ? 'frenet-undefined' : 'ok',
            bank: 0,
          };
        },
      };
    }
    case 'up-vector':
      return {
        mode,
        track: null,
        frameAt(s, context = {}) {
          const here = samplePathAt(path, s);
          const result = upVectorFrame(here.tangent, mode.up ?? [0, 1, 0], context.previous);
          return { frame: tilted(result.frame, context.tilt), status: result.status, bank: 0 };
        },
      };
    case 'banked':
      return {
        mode,
        track: null,
        frameAt(s, context = {}) {
          const result = bankedFrameAt(path, s, context.speed ?? 0, {
            ...mode,
            closed,
            ...(context.previous ? { previous: context.previous } : {}),
          });
          return {
            frame: tilted(result.frame, context.tilt),
            status: result.status,
            bank: result.angle,
          };
        },
      };
    case 'anticipating':
      return {
        mode,
        track: null,
        frameAt(s, context = {}) {
          const result = anticipationFrameAt(path, s, mode.lookAhead, {
            up: mode.up ?? [0, 1, 0],
            closed,
            ...(context.previous ? { previous: context.previous } : {}),
          });
          return { frame: tilted(result.frame, context.tilt), status: result.status, bank: 0 };
        },
      };
  }
}
