// The ease-curve editor mounted with a real SceneStore and an AppContext built here, in Chromium.
import { afterEach, describe, expect, it } from 'vitest';
import { easeParabolic } from '../../../../src/core/speed/ease-parabolic';
import { findBackwardMotion } from '../../../../src/core/speed/backward-motion';
import { generalDistanceTime } from '../../../../src/core/speed/general-distance-time';
import { monotoneKeys } from '../../../../src/core/speed/monotone-fix';
import { createCurveSpec, createObject, createScene } from '../../../../src/sim/default-scene';
import type { SpeedSpec } from '../../../../src/sim/scene';
import { SceneStore } from '../../../../src/sim/store';
import { parametrizationOf } from '../../../../src/sim/build-curve';
import type { AppContext, Panel } from '../../../../src/ui/context';
import { mountSpeedPanel, pinPathParameter, pinPathPoint } from '../../../../src/ui/speed/panel';
import { plotOf, type Plot } from '../../../../src/ui/plot/plot';

interface Harness {
  store: SceneStore;
  context: AppContext;
  setFrame(frame: number): void;
  root: HTMLElement;
  notes: string[];
}

let mounted: { panel: Panel; root: HTMLElement }[] = [];
afterEach(() => {
  mounted.forEach(({ panel, root }) => {
    panel.dispose();
    root.remove();
  });
  mounted = [];
});

function harness(speed: SpeedSpec = { kind: 'constant' }, frames = 60): Harness {
  const curve = createCurveSpec({
    points: [
      [0, 0, 0],
      [1, 0, 0],
      [2, 0, 1],
    ],
  });
  const object = createObject(curve.id, { speed });
  const store = new SceneStore(
    createScene({
      curves: [curve],
      objects: [object],
      timeline: { frames, fps: 30, loop: false, frame: 0 },
    }),
  );
  let frame = 0;
  const frameListeners = new Set<(frame: number) => void>();
  const notes: string[] = [];
  const context: AppContext = {
    store,
    getFrame: () => frame,
    setFrame: (f) => {
      frame = f;
      frameListeners.forEach((l) => l(f));
    },
    onFrame: (listener) => {
      frameListeners.add(listener);
      return () => frameListeners.delete(listener);
    },
    getSelection: () => ({ curveId: curve.id, objectId: object.id, pointIndex: null }),
    onSelection: () => () => {},
    notify: (message) => notes.push(message),
  };
  const root = document.createElement('div');
  root.style.width = '520px';
  document.body.append(root);
  const panel = mountSpeedPanel(root, context);
  mounted.push({ panel, root });
  return { store, context, setFrame: context.setFrame, root, notes };
}

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => resolve(null)));

/** The three plots in order: s(t) editor, v(t), a(t). */
function plots(root: HTMLElement): Plot[] {
  return [...root.querySelectorAll('figure')].map((f) => plotOf(f)!);
}

function speedOf(h: Harness): SpeedSpec {
  return h.store.scene.objects[0]!.speed;
}

function pointer(plot: Plot, type: string, x: number, y: number): void {
  const box = plot.canvas.getBoundingClientRect();
  const [px, py] = plot.dataToPixel(x, y);
  plot.canvas.dispatchEvent(
    new PointerEvent(type, {
      bubbles: true,
      clientX: box.left + px,
      clientY: box.top + py,
      pointerId: 1,
      pointerType: 'mouse',
      button: 0,
    }),
  );
}

function drag(plot: Plot, from: readonly [number, number], to: readonly [number, number]): void {
  pointer(plot, 'pointerdown', from[0], from[1]);
  pointer(plot, 'pointermove', (from[0] + to[0]) / 2, (from[1] + to[1]) / 2);
  pointer(plot, 'pointermove', to[0], to[1]);
  pointer(plot, 'pointerup', to[0], to[1]);
}

function clickPreset(root: HTMLElement, id: string): void {
  root.querySelector<HTMLButtonElement>(`button[data-preset="${id}"]`)!.click();
}

const maxOf = (plot: Plot, id: string) =>
  Math.max(...plot.series.find((s) => s.id === id)!.points.map((p) => p[1]));

describe('the ease-curve editor', () => {
  it('picks the constant-acceleration preset and shows the trapezoid of v(t) in path / frame', async () => {
    const h = harness();
    clickPreset(h.root, 'parabolic');
    expect(speedOf(h)).toEqual({ kind: 'parabolic', t1: 0.25, t2: 0.75 });
    await nextFrame();
    const [editor, velocity] = plots(h.root);
    // v₀ = 2/(1 + t₂ − t₁) per timeline = 4/3, divided by 60 frames.
    expect(maxOf(velocity!, 'v')).toBeCloseTo(4 / 3 / 60, 12);
    expect(editor!.handles.map((x) => x.id)).toEqual(['t1', 't2']);
    expect(velocity!.element.querySelector('canvas')).not.toBeNull();
    expect(h.root.textContent).toContain('path / frame');
  });

  it('drags t₁ to a later frame: the cruise speed rises and the store records one undo step', async () => {
    const h = harness({ kind: 'parabolic', t1: 0.25, t2: 0.75 });
    await nextFrame();
    const [editor, velocity] = plots(h.root);
    const t1 = editor!.handles.find((x) => x.id === 't1')!;
    drag(editor!, [t1.x, t1.y], [24, t1.y]);
    const spec = speedOf(h);
    expect(spec).toEqual({ kind: 'parabolic', t1: 24 / 60, t2: 0.75 });
    await nextFrame();
    const v0 = easeParabolic(24 / 60, 0.75).cruiseSpeed;
    expect(maxOf(velocity!, 'v')).toBeCloseTo(v0 / 60, 12);
    // The plotted v(t) ramps up until the new t₁: at frame 12 it is half the cruise speed.
    const at12 = velocity!.series[0]!.points.find((p) => Math.abs(p[0] - 12) < 1e-9)!;
    expect(at12[1]).toBeCloseTo(v0 / 2 / 60, 12);
    h.store.undo();
    expect(speedOf(h)).toEqual({ kind: 'parabolic', t1: 0.25, t2: 0.75 });
  });

  it('sets the lecture example: accelerate to 20, cruise to 35, stop at 60 on a 60-frame timeline', () => {
    const h = harness({ kind: 'constant' }, 120);
    clickPreset(h.root, 'lecture-example');
    expect(speedOf(h)).toEqual({ kind: 'parabolic', t1: 20 / 60, t2: 35 / 60 });
    expect(h.store.scene.timeline.frames).toBe(60);
    expect(h.notes.join(' ')).toContain('60 frames');
  });

  it('warns when keys run backwards and the one-click fix makes the curve monotone', async () => {
    const keys = [
      { t: 0, s: 0, v: 0 },
      { t: 0.5, s: 0.5, v: 5 },
      { t: 1, s: 1, v: 0 },
    ];
    const h = harness({ kind: 'keys', keys, monotone: false });
    await nextFrame();
    const warning = h.root.querySelector('.ml-warning')!;
    expect(warning.textContent).toMatch(/runs backwards between frames \d+(\.\d+)? and \d+/);
    const fix = [...warning.querySelectorAll('button')].find(
      (b) => b.textContent === 'Make monotone',
    )!;
    fix.click();
    const spec = speedOf(h);
    expect(spec.kind === 'keys' && spec.monotone).toBe(true);
    if (spec.kind !== 'keys') throw new Error('keys expected');
    expect(findBackwardMotion(generalDistanceTime(spec.keys))).toEqual([]);
    expect(spec.keys.map((k) => k.v)).toEqual(monotoneKeys(keys).map((k) => k.v));
    await nextFrame();
    expect(h.root.querySelector('.ml-warning')!.textContent).toBe('');
  });

  it('adds a key by double-click, drags it, and deletes it with the Delete key', async () => {
    const h = harness({
      kind: 'keys',
      keys: [
        { t: 0, s: 0, v: null },
        { t: 1, s: 1, v: null },
      ],
      monotone: false,
    });
    await nextFrame();
    const [editor] = plots(h.root);
    const box = editor!.canvas.getBoundingClientRect();
    const [px, py] = editor!.dataToPixel(30.4, 0.3);
    editor!.canvas.dispatchEvent(
      new MouseEvent('dblclick', { bubbles: true, clientX: box.left + px, clientY: box.top + py }),
    );
    let spec = speedOf(h);
    if (spec.kind !== 'keys') throw new Error('keys expected');
    expect(spec.keys).toHaveLength(3);
    expect(spec.keys[1]!.t).toBe(30 / 60); // snapped to frame 30
    expect(spec.keys[1]!.s).toBeCloseTo(0.3, 1);
    await nextFrame();
    drag(editor!, [30, spec.keys[1]!.s], [40.2, 0.6]);
    spec = speedOf(h);
    if (spec.kind !== 'keys') throw new Error('keys expected');
    expect(spec.keys[1]!.t).toBe(40 / 60);
    expect(spec.keys[1]!.s).toBeCloseTo(0.6, 1);
    await nextFrame();
    editor!.canvas.dispatchEvent(new KeyboardEvent('keydown', { key: 'Delete', bubbles: true }));
    spec = speedOf(h);
    expect(spec.kind === 'keys' && spec.keys.length).toBe(2);
  });

  it('drags a tangent handle to set the velocity of a key', async () => {
    const h = harness({
      kind: 'keys',
      keys: [
        { t: 0, s: 0, v: 1 },
        { t: 1, s: 1, v: 1 },
      ],
      monotone: false,
    });
    await nextFrame();
    const [editor] = plots(h.root);
    const tangent = editor!.handles.find((x) => x.id === 'tangent-0')!;
    // To frame 6 (t = 0.1) at s = 0.2: slope 2 per timeline.
    drag(editor!, [tangent.x, tangent.y], [6, 0.2]);
    const spec = speedOf(h);
    if (spec.kind !== 'keys') throw new Error('keys expected');
    expect(spec.keys[0]!.v).toBeCloseTo(2, 1);
  });

  it('imports and exports CSS cubic-bezier text and rejects an x outside [0, 1]', async () => {
    const h = harness();
    clickPreset(h.root, 'css-ease');
    await nextFrame();
    const input = h.root.querySelector<HTMLInputElement>('input[data-field="css"]')!;
    expect(input.value).toBe('cubic-bezier(0.25, 0.1, 0.25, 1)');
    input.value = 'ease-in-out';
    input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter' }));
    expect(speedOf(h)).toEqual({ kind: 'css', x1: 0.42, y1: 0, x2: 0.58, y2: 1 });
    input.value = 'cubic-bezier(1.2, 0, 0.5, 1)';
    input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter' }));
    expect(h.root.querySelector('.ml-error')!.textContent).toContain(
      'x1 and x2 must lie in [0, 1]',
    );
    expect(speedOf(h)).toEqual({ kind: 'css', x1: 0.42, y1: 0, x2: 0.58, y2: 1 });
  });

  it('pins the object’s current distance at the current frame, and a picked path point', () => {
    const h = harness({ kind: 'sine' });
    h.setFrame(15);
    [...h.root.querySelectorAll('button')].find((b) => b.textContent === 'Pin here')!.click();
    let spec = speedOf(h);
    if (spec.kind !== 'keys') throw new Error('keys expected');
    const pinned = spec.keys.find((k) => k.t === 0.25)!;
    expect(pinned.s).toBeCloseTo(0.5 * (Math.sin(Math.PI * 0.25 - Math.PI / 2) + 1), 12);
    pinPathPoint(h.store, h.store.scene.objects[0]!.id, 45, 0.9);
    spec = speedOf(h);
    if (spec.kind !== 'keys') throw new Error('keys expected');
    expect(spec.keys.find((k) => k.t === 0.75)).toEqual({ t: 0.75, s: 0.9, v: null });
    // The distance–time curve goes through every pin.
    const curve = generalDistanceTime(spec.keys);
    expect(curve.position(0.75)).toBeCloseTo(0.9, 12);
    expect(curve.position(0.25)).toBeCloseTo(pinned.s, 12);
    // A point picked in 3D by its curve parameter: the pin's distance is G(u) / L.
    const spline = h.store.scene.curves[0]!;
    const measure = parametrizationOf(spline);
    pinPathParameter(h.store, h.store.scene.objects[0]!.id, 30, 0.5);
    spec = speedOf(h);
    if (spec.kind !== 'keys') throw new Error('keys expected');
    expect(spec.keys.find((k) => k.t === 0.5)!.s).toBeCloseTo(
      measure.arcLengthAt(0.5 as never) / measure.length,
      12,
    );
  });

  it('moves the current-frame cursor of all three plots with the shared frame', async () => {
    const h = harness({ kind: 'sine' });
    await nextFrame();
    h.setFrame(42);
    await nextFrame();
    for (const plot of plots(h.root)) {
      const summary = document.getElementById(plot.canvas.getAttribute('aria-describedby')!)!;
      if (plot === plots(h.root)[0]) continue; // the editor has its own summary text
      expect(summary.textContent).toContain('Cursor at 42');
    }
  });

  it('shows v(t) in scene units per second: v · L / T', async () => {
    const h = harness({ kind: 'parabolic', t1: 0.25, t2: 0.75 });
    const select = h.root.querySelector('select')!;
    select.value = 'units-per-second';
    select.dispatchEvent(new Event('change'));
    await nextFrame();
    const [, velocity] = plots(h.root);
    const curve = h.store.scene.curves[0]!;
    const L = parametrizationOf(curve).length;
    // v₀ = 4/3 path per timeline; the timeline lasts 60 / 30 = 2 s.
    expect(maxOf(velocity!, 'v')).toBeCloseTo(((4 / 3) * L) / 2, 10);
    expect(velocity!.element.textContent).toContain('v(t)');
    expect(h.root.textContent).toContain('scene units / s');
  });

  it('turns on the motion trail of the object', () => {
    const h = harness();
    const box = h.root.querySelector<HTMLInputElement>('input[data-field="trail"]')!;
    box.click();
    expect(h.store.scene.objects[0]!.trail).toBe(true);
  });

  it('copies any function as the nearest cubic-bezier() and as linear(), with the error shown', async () => {
    const h = harness({ kind: 'sine-cruise', t1: 0.25, t2: 0.75 });
    const buttons = [...h.root.querySelectorAll('button')];
    const cubic = buttons.find((b) => b.textContent === 'Copy as cubic-bezier()')!;
    const linear = buttons.find((b) => b.textContent === 'Copy as linear()')!;
    const text = h.root.querySelector<HTMLTextAreaElement>('textarea[data-field="css-copy"]')!;
    const error = h.root.querySelector('[data-test="css-copy-error"]')!;
    expect(text.closest<HTMLElement>('div')!.hidden).toBe(true);
    cubic.click();
    // The text stays visible (the fallback when the clipboard is refused).
    expect(text.closest<HTMLElement>('div')!.hidden).toBe(false);
    expect(text.value).toMatch(/^cubic-bezier\(0\.\d+, [-\d.]+, 0\.\d+, [-\d.]+\)$/);
    expect(error.textContent).toMatch(/^Nearest cubic-bezier \(least squares\): largest error /);
    await expect.poll(() => h.notes.length).toBeGreaterThan(0);
    expect(h.notes.at(-1)).toMatch(/^Copied cubic-bezier|^Could not copy: the text is selected/);
    linear.click();
    expect(text.value).toMatch(/^linear\(0, /);
    expect(error.textContent).toMatch(/^linear\(\) with \d+ stops: .* within the 0\.1 % asked\.$/);
    // A new function forgets the copied text.
    h.store.update((scene) => ({
      ...scene,
      objects: scene.objects.map((o) => ({ ...o, speed: { kind: 'constant' } })),
    }));
    await nextFrame();
    await nextFrame();
    expect(text.closest<HTMLElement>('div')!.hidden).toBe(true);
  });

  it('states the speed facts under v(t): top speed and when', async () => {
    const h = harness({ kind: 'sine' }, 60);
    await nextFrame();
    const facts = h.root.querySelector('[data-test="speed-facts"]')!;
    // v = (π/2) sin(πt) per timeline: π/120 = 0.02618 path per frame at frame 30.
    expect(facts.textContent).toBe(
      'Top speed 0.02618 path / frame at frame 30; slowest 0 path / frame at frame 0.',
    );
  });

  it('a key velocity the store refuses is shown at the field, the scene unchanged', async () => {
    const h = harness({
      kind: 'keys',
      monotone: false,
      keys: [
        { t: 0, s: 0, v: null },
        { t: 1, s: 1, v: null },
      ],
    });
    const editor = plots(h.root)[0]!;
    editor.canvas.dispatchEvent(new KeyboardEvent('keydown', { key: 'n', bubbles: true }));
    await nextFrame();
    const v = h.root.querySelector<HTMLInputElement>('input[data-field="key-v"]')!;
    expect(v.disabled).toBe(false);
    const before = h.store.scene;
    const shown = v.value;
    v.value = '1e300';
    v.dispatchEvent(new Event('change'));
    expect(h.store.scene).toBe(before);
    expect(v.value).toBe(shown);
    const message = v.closest('.number-field')!.querySelector('.number-field__message')!;
    expect(message.textContent).toMatch(/^Key v: refused, .*must be at most 1000000; kept /);
  });
});
