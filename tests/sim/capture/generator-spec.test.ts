import { describe, expect, it } from 'vitest';
import { NOISY_SPIKES_EXAMPLE, generateFromSpec, pathFunction } from '../../../src/sim/capture';

describe('generateFromSpec', () => {
  it('gives the same capture for the same spec (JSON round trip, as through a link)', () => {
    const again = JSON.parse(JSON.stringify(NOISY_SPIKES_EXAMPLE)) as typeof NOISY_SPIKES_EXAMPLE;
    expect(generateFromSpec(again)).toEqual(generateFromSpec(NOISY_SPIKES_EXAMPLE));
    expect(generateFromSpec(NOISY_SPIKES_EXAMPLE).spikes.length).toBeGreaterThan(0);
  });

  it('follows a scene curve in parameter: start at u = 0, end at u = 1', () => {
    const path = pathFunction(
      {
        kind: 'curve',
        curve: {
          type: 'polyline',
          points: [
            [0, 0, 0],
            [2, 0, 0],
            [2, 0, 2],
          ],
        },
      },
      4,
    );
    expect(path(0)).toEqual([0, 0, 0]);
    expect(path(2)).toEqual([2, 0, 0]);
    expect(path(4)).toEqual([2, 0, 2]);
  });

  it('a circle of radius r stays at distance r from the axis', () => {
    const path = pathFunction({ kind: 'circle', radius: 1.5, period: 3, height: 0.2 }, 10);
    for (const t of [0, 0.7, 2.9]) expect(Math.hypot(path(t)[0], path(t)[2])).toBeCloseTo(1.5, 14);
  });
});
