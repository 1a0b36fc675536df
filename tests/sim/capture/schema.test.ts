import { describe, expect, it } from 'vitest';
import { DEFAULT_CAPTURE, smoothersOf, withCapture } from '../../../src/sim/capture/edits';
import { defaultScene } from '../../../src/sim/default-scene';
import { validateScene } from '../../../src/sim/schema';
import type { CaptureSpec, Scene } from '../../../src/sim/scene';
import { DEFAULT_SURFACE, withSurface } from '../../../src/sim/surface/edits';

const withRaw = (capture: unknown): unknown => ({ ...defaultScene(), capture });
const message = (value: unknown): string => {
  const result = validateScene(value);
  return result.ok ? 'ok' : `${result.issues[0]!.path}: ${result.issues[0]!.message}`;
};

describe('capture and surface schema', () => {
  it('an old link without capture or surface opens unchanged', () => {
    const old = defaultScene() as Scene & { capture?: unknown; surface?: unknown };
    expect(old.capture).toBeUndefined();
    const result = validateScene(old);
    expect(result.ok && result.scene).toEqual(old);
  });

  it('null capture and surface are accepted (the panels were closed)', () => {
    expect(validateScene(withSurface(withCapture(defaultScene(), null), null)).ok).toBe(true);
  });

  it('times going back are refused with the field named', () => {
    const capture: CaptureSpec = {
      source: {
        kind: 'samples',
        name: 'x',
        times: [0, 2, 1],
        points: [
          [0, 0, 0],
          [1, 0, 0],
          [2, 0, 0],
        ],
      },
      smoothers: DEFAULT_CAPTURE.smoothers,
    };
    expect(message(withRaw(capture))).toBe(
      'capture.source.times: capture.source.times must be strictly increasing',
    );
  });

  it('a point per time is required', () => {
    const capture = {
      source: { kind: 'samples', name: 'x', times: [0, 1], points: [[0, 0, 0]] },
      smoothers: DEFAULT_CAPTURE.smoothers,
    };
    expect(message(withRaw(capture))).toMatch(/one point per time/);
  });

  it('a generator over 2,000 samples, a NaN seed and an even window are refused', () => {
    const generator = (patch: object) => ({
      ...DEFAULT_CAPTURE,
      source: {
        kind: 'generator',
        generator: {
          ...(DEFAULT_CAPTURE.source as { generator: object }).generator,
          ...patch,
        },
      },
    });
    expect(message(withRaw(generator({ rate: 1000, duration: 3 })))).toMatch(
      /at most 2000 samples/,
    );
    expect(message(withRaw(generator({ seed: Number.NaN })))).toMatch(
      /generator.seed must be a number/,
    );
    const even = {
      ...DEFAULT_CAPTURE,
      smoothers: smoothersOf([{ method: 'savitzky-golay', window: 6, order: 2 }]),
    };
    expect(message(withRaw(even))).toMatch(/window must be odd/);
  });

  it('more than six smoothers are refused', () => {
    const many = {
      ...DEFAULT_CAPTURE,
      smoothers: smoothersOf(Array(7).fill({ method: 'three-point' })),
    };
    expect(message(withRaw(many))).toMatch(/at most 6 smoothers/);
  });

  it('A outside the surface bounds is refused', () => {
    const surface = { ...DEFAULT_SURFACE, a: [4, 0] };
    expect(message({ ...defaultScene(), surface })).toMatch(
      /A and B must lie in the surface bounds/,
    );
  });
});
