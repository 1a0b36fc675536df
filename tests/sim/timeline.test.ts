import { describe, expect, it } from 'vitest';
import type { Timeline } from '../../src/sim/scene';
import {
  advance,
  clampFrame,
  durationSeconds,
  frameToSeconds,
  normalizedTime,
  secondsToFrame,
  stepFrame,
  timelinePosition,
  wrapFrame,
} from '../../src/sim/timeline';

const looping: Timeline = { frames: 120, fps: 30, loop: true, frame: 0 };
const once: Timeline = { ...looping, loop: false };

describe('timeline', () => {
  it('converts frames and seconds at the timeline fps', () => {
    expect(frameToSeconds(looping, 45)).toBe(1.5);
    expect(secondsToFrame(looping, 1.5)).toBe(45);
    expect(durationSeconds(looping)).toBe(4);
    expect(normalizedTime(looping, 30)).toBe(0.25);
    expect(normalizedTime(looping, 200)).toBe(1);
  });

  it('clamps to [0, frames]; NaN becomes 0', () => {
    expect(clampFrame(once, -3)).toBe(0);
    expect(clampFrame(once, 130)).toBe(120);
    expect(clampFrame(once, 60.5)).toBe(60.5);
    expect(clampFrame(once, Number.NaN)).toBe(0);
  });

  it('wraps by the loop period, keeping the end frame itself', () => {
    expect(wrapFrame(looping, 120)).toBe(120);
    expect(wrapFrame(looping, 121)).toBe(1);
    expect(wrapFrame(looping, 250)).toBe(10);
    expect(wrapFrame(looping, -1)).toBe(119);
    expect(wrapFrame(looping, Infinity)).toBe(0);
    expect(timelinePosition(looping, 130)).toBe(10);
    expect(timelinePosition(once, 130)).toBe(120);
  });

  it('advances playback by elapsed seconds, looping or stopping at the end', () => {
    expect(advance(looping, 0, 1)).toEqual({ frame: 30, ended: false });
    expect(advance(looping, 110, 1)).toEqual({ frame: 20, ended: false });
    expect(advance(looping, 120, 0.5)).toEqual({ frame: 15, ended: false });
    expect(advance(once, 110, 1)).toEqual({ frame: 120, ended: true });
    expect(advance(once, 10, 1)).toEqual({ frame: 40, ended: false });
  });

  it('steps whole frames; loops from the end to 0 and back, or stays at the ends', () => {
    expect(stepFrame(looping, 5, 1)).toBe(6);
    expect(stepFrame(looping, 5.5, 1)).toBe(6);
    expect(stepFrame(looping, 5.5, -1)).toBe(5);
    expect(stepFrame(looping, 120, 1)).toBe(0);
    expect(stepFrame(looping, 0, -1)).toBe(120);
    expect(stepFrame(once, 120, 1)).toBe(120);
    expect(stepFrame(once, 0, -1)).toBe(0);
  });
});
