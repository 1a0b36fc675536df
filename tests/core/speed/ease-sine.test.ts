import { describe, expect, it } from 'vitest';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { easeSineCruise } from '../../../src/core/speed/ease-sine-cruise';

describe('easeSine', () => {
  it('matches the lecture formula S(t) = ½(sin(πt − π/2) + 1) on a grid', () => {
    for (let i = 0; i <= 100; i++) {
      const t = i / 100;
      expect(easeSine.position(t)).toBeCloseTo(0.5 * (Math.sin(Math.PI * t - Math.PI / 2) + 1), 15);
      expect(easeSine.velocity(t)).toBeCloseTo((Math.PI / 2) * Math.sin(Math.PI * t), 14);
      expect(easeSine.acceleration(t)).toBeCloseTo(
        ((Math.PI * Math.PI) / 2) * Math.cos(Math.PI * t),
        13,
      );
    }
  });

  it('starts and ends at rest and peaks at π/2 in the middle', () => {
    expect(easeSine.velocity(0)).toBe(0);
    expect(Math.abs(easeSine.velocity(1))).toBeLessThan(1e-15);
    expect(easeSine.velocity(0.5)).toBe(Math.PI / 2);
    expect(easeSine.position(0.5)).toBeCloseTo(0.5, 15);
  });

  it('is symmetric: s(1 − t) = 1 − s(t)', () => {
    for (const t of [0.1, 0.23, 0.37, 0.49]) {
      expect(easeSine.position(1 - t)).toBeCloseTo(1 - easeSine.position(t), 15);
    }
  });

  it('equals the sine cruise ease with t1 = t2 = ½ (no cruise)', () => {
    const split = easeSineCruise(0.5, 0.5);
    for (let i = 0; i <= 20; i++) {
      const t = i / 20;
      expect(split.position(t)).toBeCloseTo(easeSine.position(t), 14);
      expect(split.velocity(t)).toBeCloseTo(easeSine.velocity(t), 14);
    }
  });
});
