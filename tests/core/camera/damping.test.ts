import { describe, expect, it } from 'vitest';
import { dampedAt, dampingRate, dampTowards } from '../../../src/core/camera/damping';
import type { Vec3 } from '../../../src/core/vector';

const T99 = 0.8;
const start: Vec3 = [10, -4, 2];
const target: Vec3 = [0, 1, 3];

function run(fps: number, seconds: number, targetAt: (t: number) => Vec3): Vec3 {
  let x = start;
  const frames = Math.round(seconds * fps);
  for (let i = 1; i <= frames; i++) {
    x = dampTowards(x, targetAt((i - 1) / fps), targetAt(i / fps), 1 / fps, T99);
  }
  return x;
}

describe('dampTowards', () => {
  it('closes 99% of a constant offset in T₉₉ exactly', () => {
    const x = dampedAt([100, 0, 0], [0, 0, 0], T99, T99);
    expect(Math.abs(x[0] - 1)).toBeLessThan(1e-13);
    expect(dampingRate(T99)).toBe(Math.log(100) / T99);
  });

  it('for a constant target, is the same at 30, 60 and 144 fps: within 1e-15 of the initial offset of the closed form at t = 1, 2, 5 s', () => {
    const initialOffset = Math.max(...start.map((x, i) => Math.abs(x - target[i]!)));
    for (const seconds of [1, 2, 5]) {
      const exact = dampedAt(start, target, seconds, T99);
      for (const fps of [30, 60, 144]) {
        const x = run(fps, seconds, () => target);
        const error = Math.max(...x.map((c, i) => Math.abs(c - exact[i]!)));
        expect(error / initialOffset).toBeLessThan(1e-15);
      }
    }
  });

  it('for a target moving linearly, is the same at 30, 60 and 144 fps to 1e-12 (the hold is exact)', () => {
    const moving = (t: number): Vec3 => [3 * t, -t, 0.5];
    const results = [30, 60, 144].map((fps) => run(fps, 2, moving));
    for (const x of results)
      expect(Math.max(...x.map((c, i) => Math.abs(c - results[0]![i]!)))).toBeLessThan(1e-12);
  });

  it('for a target on a circle, the rates differ by O(dt²) only (< 1e-3 between 30 and 144 fps)', () => {
    const circling = (t: number): Vec3 => [Math.cos(3 * t), Math.sin(3 * t), 0];
    const a = run(30, 2, circling);
    const b = run(144, 2, circling);
    expect(Math.max(...a.map((c, i) => Math.abs(c - b[i]!)))).toBeLessThan(1e-3);
  });

  it('dt = 0 returns the current point; negative dt and a non-positive T₉₉ raise RangeError', () => {
    expect(dampTowards(start, target, target, 0, T99)).toBe(start);
    expect(() => dampTowards(start, target, target, -1, T99)).toThrow(RangeError);
    expect(() => dampTowards(start, target, target, 0.1, 0)).toThrow(RangeError);
  });
});
