// The speed editor's view model in Node: the handles and ranges it shows, the spec each gesture
// gives, the key row and the backward-motion warning.
import { describe, expect, it } from 'vitest';
import { SPEED_PRESETS } from '../../../src/core/speed/presets';
import { distanceTimeOf } from '../../../src/sim/build-curve';
import { defaultScene } from '../../../src/sim/default-scene';
import type { SpeedSpec } from '../../../src/sim/scene';
import {
  backwardWarning,
  draggedSpec,
  editorView,
  importedCss,
  keyFieldSpec,
  keyOfHandle,
  keyRowView,
  presetScene,
  pressedPresets,
  sampleTimes,
  splitSpec,
} from '../../../src/ui/speed/editor-model';

const keys: SpeedSpec = {
  kind: 'keys',
  monotone: false,
  keys: [
    { t: 0, s: 0, v: null },
    { t: 0.5, s: 0.4, v: 1 },
    { t: 1, s: 1, v: null },
  ],
};
const cruise: SpeedSpec = { kind: 'sine-cruise', t1: 0.25, t2: 0.75 };

describe('editorView', () => {
  it('split-time eases show t₁ and t₂ handles on the curve', () => {
    const view = editorView(cruise, distanceTimeOf(cruise), 120, null);
    expect(view.handles.map((h) => [h.id, h.x])).toEqual([
      ['t1', 30],
      ['t2', 90],
    ]);
    expect(view.handles[0]!.y).toBeCloseTo(distanceTimeOf(cruise).position(0.25), 15);
    expect(view.yRange.min).toBeCloseTo(-0.04, 12);
    expect(view.yRange.max).toBeCloseTo(1.04, 12);
    expect(view.summary).toContain('s goes from 0 at frame 0 to 1 at frame 120. 2 handles.');
  });

  it('keys show a tangent and a key handle each, the selected key marked', () => {
    const view = editorView(keys, distanceTimeOf(keys), 60, 1);
    expect(view.handles.map((h) => h.id)).toEqual([
      'tangent-0',
      'tangent-1',
      'tangent-2',
      'key-0',
      'key-1',
      'key-2',
    ]);
    const key = view.handles.find((h) => h.id === 'key-1')!;
    expect([key.x, key.y, key.selected]).toEqual([30, 0.4, true]);
    // The tangent handle of key 1 lies on its tangent (slope v = 1), at length 0.08.
    const tangent = view.handles.find((h) => h.id === 'tangent-1')!;
    const dt = tangent.x / 60 - 0.5;
    expect(dt).toBeCloseTo(0.08 / Math.SQRT2, 12);
    expect(tangent.y - 0.4).toBeCloseTo(dt, 12);
  });

  it('samples include both sides of every breakpoint', () => {
    const times = sampleTimes([0, 0.3, 1]);
    expect(times).toContain(0.3);
    expect(times).toContain(0.3 - 1e-9);
    expect(times[0]).toBe(0);
    expect(times.at(-1)).toBe(1);
  });
});

describe('gestures', () => {
  it('dragging t₁ past t₂ stops at t₂; snapping rounds to frames', () => {
    expect(draggedSpec(cruise, 't1', 0.9, 0, 120, true)).toEqual({
      spec: { ...cruise, t1: 0.75 },
    });
    expect(draggedSpec(cruise, 't1', 0.2042, 0, 120, true)!.spec).toEqual({
      ...cruise,
      t1: 25 / 120,
    });
  });

  it('dragging a key moves it and selects it; a tangent sets the velocity', () => {
    const moved = draggedSpec(keys, 'key-1', 0.6, 0.5, 60, true)!;
    expect(moved.selectedKey).toBe(1);
    expect(moved.spec.kind === 'keys' && moved.spec.keys[1]).toEqual({ t: 0.6, s: 0.5, v: 1 });
    const bent = draggedSpec(keys, 'tangent-1', 0.6, 0.7, 60, true)!;
    expect(bent.spec.kind === 'keys' && bent.spec.keys[1]!.v).toBeCloseTo(3, 6);
  });

  it('CSS control points are rounded to 4 decimals and x kept in [0, 1]', () => {
    const css: SpeedSpec = { kind: 'css', x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 };
    expect(draggedSpec(css, 'p1', 1.3, 0.123456, 60, false)!.spec).toEqual({
      ...css,
      x1: 1,
      y1: 0.1235,
    });
  });

  it('a handle of another kind does nothing', () => {
    expect(draggedSpec(cruise, 'key-0', 0.5, 0.5, 60, true)).toBeNull();
    expect(keyOfHandle('tangent-12')).toBe(12);
    expect(keyOfHandle('t1')).toBeNull();
  });

  it('the split fields keep t₁ ≤ t₂', () => {
    expect(splitSpec(cruise, 't2', 10, 120, true)).toEqual({ ...cruise, t2: 0.25 });
    expect(splitSpec(keys, 't1', 10, 120, true)).toBeNull();
  });

  it('the key fields set the velocity or move the key', () => {
    expect(keyFieldSpec(keys, 1, { v: 2 }, 60, true)).toEqual({
      ...keys,
      keys: [keys.keys[0], { t: 0.5, s: 0.4, v: 2 }, keys.keys[2]],
    });
    expect(keyFieldSpec(keys, null, { v: 2 }, 60, true)).toBeNull();
  });
});

describe('key row, warning, presets and CSS import', () => {
  it('the key row names the selection and shows frame, s and the resolved v', () => {
    expect(keyRowView(keys, 60, null).label).toBe('3 keys; select one to edit it:');
    const view = keyRowView(keys, 60, 1);
    expect(view.label).toBe('Key 2 of 3:');
    expect(view.values).toEqual({ frame: 30, s: 0.4, v: 1 });
    expect(keyRowView(keys, 60, 0).automatic).toBe(true);
  });

  it('warns when tangents overshoot and offers the fix', () => {
    const overshoot: SpeedSpec = {
      kind: 'keys',
      monotone: false,
      keys: [
        { t: 0, s: 0, v: 6 },
        { t: 0.5, s: 0.5, v: null },
        { t: 1, s: 1, v: 6 },
      ],
    };
    const warning = backwardWarning(overshoot, 60)!;
    expect(warning.text).toMatch(/^The object runs backwards between frames /);
    expect(warning.text).toContain('The tangents overshoot:');
    expect(warning.offerFix).toBe(true);
    expect(backwardWarning(cruise, 60)).toBeNull();
  });

  it('the lecture example sets a 60-frame timeline in the same step, with a notice', () => {
    const scene = defaultScene();
    const id = scene.objects[0]!.id;
    const preset = SPEED_PRESETS.find((p) => p.id === 'lecture-example')!;
    const result = presetScene(scene, id, preset);
    expect(result.scene.timeline.frames).toBe(60);
    expect(result.notice).toBe(
      `The timeline is now 60 frames long, as the preset “${preset.name}” needs`,
    );
    expect(pressedPresets(result.scene.objects[0]!.speed, 60).has('lecture-example')).toBe(true);
  });

  it('switching between the split-time eases keeps t₁ and t₂', () => {
    const scene = presetScene(
      defaultScene(),
      defaultScene().objects[0]!.id,
      SPEED_PRESETS.find((p) => p.id === 'sine-cruise')!,
    ).scene;
    const edited = {
      ...scene,
      objects: scene.objects.map((o) => ({
        ...o,
        speed: { kind: 'sine-cruise', t1: 0.1, t2: 0.6 } as const,
      })),
    };
    const parabolic = SPEED_PRESETS.find((p) => p.id === 'parabolic')!;
    expect(presetScene(edited, edited.objects[0]!.id, parabolic).scene.objects[0]!.speed).toEqual({
      kind: 'parabolic',
      t1: 0.1,
      t2: 0.6,
    });
  });

  it('imports CSS text and refuses y beyond the cap', () => {
    expect(importedCss('ease-in-out;')).toEqual({
      ok: true,
      spec: { kind: 'css', x1: 0.42, y1: 0, x2: 0.58, y2: 1 },
    });
    expect(importedCss('cubic-bezier(0.5, 2000, 0.5, 1)')).toEqual({
      ok: false,
      message: 'y1 and y2 must lie in [−1000, 1000]',
    });
    expect(importedCss('nonsense').ok).toBe(false);
  });
});
