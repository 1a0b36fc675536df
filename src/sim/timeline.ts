/**
 * Time on the timeline: frames versus seconds, where playback is after some elapsed time, and
 * which frame a step goes to. Pure functions of the scene's Timeline.
 *
 * Frames run from 0 to `frames` (the motion's end: normalized time t = frame / frames = 1).
 * Playback of a looping timeline has period `frames / fps` seconds: after the last frame it
 * starts again at frame 0 (which, for a closed path at constant speed, is the same picture).
 * Stepping visits every whole frame 0, 1, …, frames, and on a looping timeline steps from
 * `frames` to 0 and back.
 */
import { frame as asFrame, seconds as asSeconds, type Frame, type Seconds } from '../core/units';
import type { Timeline } from './scene';

/** Seconds at a frame: f / fps. */
export const frameToSeconds = (timeline: Timeline, frame: number): Seconds =>
  asSeconds(frame / timeline.fps);

/** The (fractional) frame at a time: t · fps. */
export const secondsToFrame = (timeline: Timeline, time: number): Frame =>
  asFrame(time * timeline.fps);

/** Duration of the motion in seconds, frames / fps. */
export const durationSeconds = (timeline: Timeline): Seconds =>
  asSeconds(timeline.frames / timeline.fps);

/** The normalized time t ∈ [0, 1] of a frame already on the timeline. */
export const normalizedTime = (timeline: Timeline, frame: number): number =>
  Math.min(1, Math.max(0, frame / timeline.frames));

/** A frame clamped to [0, frames]; NaN becomes 0. */
export function clampFrame(timeline: Timeline, frame: number): number {
  if (!(frame > 0)) return 0;
  return frame > timeline.frames ? timeline.frames : frame;
}

/**
 * A frame wrapped into [0, frames) by the loop's period, for frames outside [0, frames]; a frame
 * on the timeline (including `frames` itself) is returned unchanged, so the end can be shown.
 * NaN and ±Infinity become 0.
 */
export function wrapFrame(timeline: Timeline, frame: number): number {
  if (!Number.isFinite(frame)) return 0;
  if (frame >= 0 && frame <= timeline.frames) return frame;
  const wrapped = frame % timeline.frames;
  return wrapped < 0 ? wrapped + timeline.frames : wrapped;
}

/** Where a frame lies on the timeline: wrapped when it loops, clamped when it does not. */
export const timelinePosition = (timeline: Timeline, frame: number): number =>
  timeline.loop ? wrapFrame(timeline, frame) : clampFrame(timeline, frame);

export interface PlaybackState {
  /** The frame to show. */
  readonly frame: number;
  /** True when a non-looping timeline reached its end (the player should pause). */
  readonly ended: boolean;
}

/**
 * Playback: the frame `elapsed` seconds after `frame`. A looping timeline wraps with period
 * frames / fps; a non-looping one stops at the last frame and reports `ended`.
 */
export function advance(timeline: Timeline, frame: number, elapsed: number): PlaybackState {
  const next = frame + elapsed * timeline.fps;
  if (timeline.loop) {
    if (next < timeline.frames) return { frame: wrapFrame(timeline, next), ended: false };
    const wrapped = next % timeline.frames;
    return { frame: Number.isFinite(wrapped) ? wrapped : 0, ended: false };
  }
  if (next >= timeline.frames) return { frame: timeline.frames, ended: true };
  return { frame: clampFrame(timeline, next), ended: false };
}

/**
 * The frame a step of `direction` whole frames goes to (±1 for the arrow keys). A fractional
 * frame steps to the next whole one in that direction first. Beyond either end a looping
 * timeline continues from the other end; a non-looping one stays at the end.
 */
export function stepFrame(timeline: Timeline, frame: number, direction: number): number {
  const whole = direction > 0 ? Math.floor(frame) : Math.ceil(frame);
  const target = whole + Math.trunc(direction);
  const last = timeline.frames;
  if (target >= 0 && target <= last) return target;
  if (!timeline.loop) return target < 0 ? 0 : last;
  const span = last + 1;
  return ((target % span) + span) % span;
}
