import { describe, expect, it } from 'vitest';
import { findBackwardMotion } from '../../../src/core/speed/backward-motion';
import type { GeneralDistanceTime } from '../../../src/core/speed/general-distance-time';
import { createDistanceTime, type SpeedFunctionSpec } from '../../../src/core/speed/speed-function';
import type { SpeedSpec } from '../../../src/sim/scene';

describe('createDistanceTime', () => {
  it('builds each kind with its display name', () => {
    const kinds: [SpeedFunctionSpec, string][] = [
      [{ kind: 'constant' }, 'constant speed'],
      [{ kind: 'sine' }, 'sine ease'],
      [{ kind: 'sine-cruise', t1: 0.2, t2: 0.8 }, 'sine ease with cruise'],
      [{ kind: 'parabolic', t1: 0.2, t2: 0.8 }, 'parabolic ease'],
      [{ kind: 'css', x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 }, 'CSS cubic-bezier'],
      [
        {
          kind: 'keys',
          keys: [
            { t: 0, s: 0, v: null },
            { t: 1, s: 1, v: null },
          ],
          monotone: false,
        },
        'distance–time keys',
      ],
    ];
    for (const [spec, kind] of kinds) expect(createDistanceTime(spec).kind).toBe(kind);
  });

  it('applies the monotone fix when the keys ask for it', () => {
    const keys = [
      { t: 0, s: 0, v: 0 },
      { t: 0.5, s: 0.5, v: 4 },
      { t: 1, s: 1, v: 0 },
    ];
    const raw = createDistanceTime({ kind: 'keys', keys, monotone: false }) as GeneralDistanceTime;
    const fixed = createDistanceTime({ kind: 'keys', keys, monotone: true }) as GeneralDistanceTime;
    expect(findBackwardMotion(raw)).toHaveLength(2);
    expect(findBackwardMotion(fixed)).toEqual([]);
  });

  it('accepts the scene’s SpeedSpec as it is (same shape)', () => {
    const fromScene: SpeedSpec = {
      kind: 'keys',
      keys: [
        { t: 0, s: 0, v: 0 },
        { t: 1, s: 1, v: 0 },
      ],
      monotone: true,
    };
    expect(createDistanceTime(fromScene).position(0.5)).toBeCloseTo(0.5, 15);
  });
});
