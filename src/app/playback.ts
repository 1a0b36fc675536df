/**
 * The playback clock: the current (fractional) frame, playing or paused, advanced by wall-clock
 * time at the scene's frames per second. The app calls `tick` once per animation frame; the
 * clock itself never schedules anything, so tests can drive it with made-up times.
 */
import type { Timeline } from '../sim/scene';
import { advance, clampFrame, stepFrame } from '../sim/timeline';
import type { PlaybackControl } from '../ui/timeline-bar';

/** A long pause of the page (a background tab) must not jump the animation by minutes. */
const MAX_TICK_SECONDS = 0.25;

export class Playback implements PlaybackControl {
  #frame: number;
  #playing = false;
  #lastTime: number | null = null;
  readonly #timeline: () => Timeline;
  readonly #listeners = new Set<() => void>();

  constructor(timeline: () => Timeline, frame = 0) {
    this.#timeline = timeline;
    this.#frame = frame;
  }

  get frame(): number {
    return this.#frame;
  }

  get playing(): boolean {
    return this.#playing;
  }

  play(): void {
    if (this.#playing) return;
    const { frames } = this.#timeline();
    // Playing from the last frame of a non-looping timeline starts over, as a video player does.
    if (this.#frame >= frames) this.#frame = 0;
    this.#playing = true;
    this.#lastTime = null;
    this.#emit();
  }

  pause(): void {
    if (!this.#playing) return;
    this.#playing = false;
    this.#emit();
  }

  toggle(): void {
    if (this.#playing) this.pause();
    else this.play();
  }

  /** Shows frame `frame` (clamped to the timeline). */
  seek(frame: number): void {
    const next = clampFrame(this.#timeline(), frame);
    if (next === this.#frame) return;
    this.#frame = next;
    this.#emit();
  }

  /** Pauses and moves by whole frames (a looping timeline wraps at its ends). */
  step(delta: number): void {
    this.pause();
    this.seek(stepFrame(this.#timeline(), this.#frame, delta));
  }

  /** Advances by the time since the previous tick; `now` in milliseconds. */
  tick(now: number): void {
    if (!this.#playing) {
      this.#lastTime = null;
      return;
    }
    const last = this.#lastTime;
    this.#lastTime = now;
    if (last === null) return;
    const seconds = Math.min(Math.max(now - last, 0) / 1000, MAX_TICK_SECONDS);
    const next = advance(this.#timeline(), this.#frame, seconds);
    this.#frame = next.frame;
    if (next.ended) this.#playing = false;
    this.#emit();
  }

  /** Keeps the frame inside a timeline that was just shortened. */
  clamp(): void {
    this.seek(this.#frame);
  }

  onChange(listener: () => void): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  #emit(): void {
    for (const listener of this.#listeners) listener();
  }
}
