// The speed panel's words and numbers in Node: units, the speed facts from
// core/speed/analysis.ts, and the description of each function.
import { describe, expect, it } from 'vitest';
import { distanceTimeOf } from '../../../src/sim/build-curve';
import { describeSpeed, sameSpeedSpec, speedFacts, unitScale } from '../../../src/ui/speed/model';

describe('unitScale', () => {
  it('path per frame divides by the frame count; scene units per second by T = F / fps, times L', () => {
    expect(unitScale('path-per-frame', 120, 24, 3)).toEqual({
      velocity: 1 / 120,
      acceleration: 1 / 14400,
    });
    expect(unitScale('path-per-second', 120, 24, 3)).toEqual({
      velocity: 1 / 5,
      acceleration: 1 / 25,
    });
    expect(unitScale('units-per-second', 120, 24, 3)).toEqual({
      velocity: 3 / 5,
      acceleration: 3 / 25,
    });
  });
});

describe('speedFacts', () => {
  it('sine ease: top speed π/2 per timeline at the middle frame, slowest 0 at frame 0', () => {
    const facts = speedFacts(distanceTimeOf({ kind: 'sine' }), 'path-per-second', 100, 25, 1);
    // v = (π/2) sin(πt) per unit time; the timeline is 4 s: π/8 = 0.3927 path / s.
    expect(facts).toBe('Top speed 0.3927 path / s at frame 50; slowest 0 path / s at frame 0.');
  });

  it('keys that overshoot: the slowest speed is negative and the facts say it runs backwards', () => {
    const facts = speedFacts(
      distanceTimeOf({
        kind: 'keys',
        monotone: false,
        keys: [
          { t: 0, s: 0, v: 6 },
          { t: 0.5, s: 0.5, v: null },
          { t: 1, s: 1, v: 6 },
        ],
      }),
      'path-per-frame',
      100,
      24,
      1,
    );
    expect(facts).toMatch(
      /slowest −\S+ path \/ frame at frame \S+; it runs backwards where v < 0\.$/,
    );
  });
});

describe('describeSpeed and sameSpeedSpec', () => {
  it('names the split frames', () => {
    expect(describeSpeed({ kind: 'parabolic', t1: 0.25, t2: 0.5 }, 120)).toBe(
      'constant acceleration until frame 30, constant speed, deceleration from frame 60',
    );
  });

  it('sine-cruise and parabolic with the same splits are different functions', () => {
    expect(
      sameSpeedSpec(
        { kind: 'sine-cruise', t1: 0.2, t2: 0.8 },
        { kind: 'parabolic', t1: 0.2, t2: 0.8 },
      ),
    ).toBe(false);
    expect(
      sameSpeedSpec(
        { kind: 'parabolic', t1: 0.2, t2: 0.8 },
        { kind: 'parabolic', t1: 0.2, t2: 0.8 },
      ),
    ).toBe(true);
  });
});
