// The playback clock, driven with made-up times: frames advance at fps, loop or stop at the end,
// steps are whole frames, and a long pause of the page does not jump the animation.
import { describe, expect, it } from 'vitest';
import { Playback } from '../../../src/app/playback';
import type { Timeline } from '../../../src/sim/scene';

const clock = (timeline: Timeline) => new Playback(() => timeline);

describe('playback', () => {
  it('advances fps frames per second of wall-clock time', () => {
    const playback = clock({ frames: 120, fps: 30, loop: true, frame: 0 });
    playback.play();
    playback.tick(1000);
    playback.tick(1100);
    expect(playback.frame).toBeCloseTo(3, 12);
    playback.tick(1200);
    expect(playback.frame).toBeCloseTo(6, 12);
  });

  it('wraps a looping timeline and stops a non-looping one at its last frame', () => {
    const looping = clock({ frames: 10, fps: 10, loop: true, frame: 0 });
    looping.seek(9);
    looping.play();
    looping.tick(0);
    looping.tick(200);
    expect(looping.frame).toBeCloseTo(1, 12);
    expect(looping.playing).toBe(true);
    const once = clock({ frames: 10, fps: 10, loop: false, frame: 0 });
    once.seek(9);
    once.play();
    once.tick(0);
    once.tick(200);
    expect(once.frame).toBe(10);
    expect(once.playing).toBe(false);
    // Play again from the end starts over.
    once.play();
    expect(once.frame).toBe(0);
  });

  it('caps one tick at a quarter second (a background tab does not jump minutes)', () => {
    const playback = clock({ frames: 10000, fps: 30, loop: false, frame: 0 });
    playback.play();
    playback.tick(0);
    playback.tick(60_000);
    expect(playback.frame).toBeCloseTo(7.5, 12);
  });

  it('steps whole frames, pausing, and clamps seeks to the timeline', () => {
    const playback = clock({ frames: 50, fps: 25, loop: false, frame: 0 });
    playback.play();
    playback.seek(10.4);
    playback.step(1);
    expect(playback.playing).toBe(false);
    expect(playback.frame).toBe(11);
    playback.step(-1);
    expect(playback.frame).toBe(10);
    playback.seek(-3);
    expect(playback.frame).toBe(0);
    playback.seek(999);
    expect(playback.frame).toBe(50);
    playback.seek(Number.NaN);
    expect(playback.frame).toBe(0);
  });

  it('tells its listeners about every change', () => {
    const playback = clock({ frames: 50, fps: 25, loop: false, frame: 0 });
    let calls = 0;
    const stop = playback.onChange(() => (calls += 1));
    playback.play();
    playback.pause();
    playback.seek(3);
    playback.seek(3); // no change, no call
    stop();
    playback.seek(4);
    expect(calls).toBe(3);
  });
});
