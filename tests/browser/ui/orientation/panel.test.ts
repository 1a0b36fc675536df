// The orientation panel mounted with a real SceneStore and an AppContext built here, driven as a
// user would: presets, keys added at the current frame, numeric entry (valid and invalid), the
// toggles, undo, and the plots.
import { afterEach, describe, expect, it } from 'vitest';
import { fromEuler } from '../../../../src/core/rotation/euler';
import { radians } from '../../../../src/core/units';
import { createCurveSpec, createObject, createScene } from '../../../../src/sim/default-scene';
import type { Scene } from '../../../../src/sim/scene';
import { SceneStore } from '../../../../src/sim/store';
import type { AppContext, Panel } from '../../../../src/ui/context';
import { mountOrientationPanel } from '../../../../src/ui/orientation/panel';

function testScene(): Scene {
  const curve = createCurveSpec({
    points: [
      [-2, 0, 0],
      [0, 0, 1],
      [2, 0, 0],
    ],
  });
  return createScene({
    curves: [curve],
    objects: [createObject(curve.id, { name: 'Arrow' })],
    timeline: { frames: 120, fps: 30, loop: false, frame: 0 },
  });
}

function testContext(store: SceneStore) {
  let frame = 0;
  const frameListeners = new Set<(frame: number) => void>();
  const notices: string[] = [];
  const context: AppContext = {
    store,
    getFrame: () => frame,
    setFrame(next) {
      frame = next;
      for (const listener of frameListeners) listener(next);
    },
    onFrame(listener) {
      frameListeners.add(listener);
      return () => frameListeners.delete(listener);
    },
    getSelection: () => ({ curveId: null, objectId: null, pointIndex: null }),
    onSelection: () => () => {},
    notify: (message) => notices.push(message),
  };
  return { context, notices };
}

let panel: Panel | null = null;
let host: HTMLElement | null = null;
afterEach(() => {
  panel?.dispose();
  host?.remove();
  panel = null;
});

function mount() {
  const store = new SceneStore(testScene());
  const { context, notices } = testContext(store);
  host = document.createElement('div');
  host.style.width = '420px';
  document.body.append(host);
  panel = mountOrientationPanel(host, context);
  const root = host;
  const byText = (text: string): HTMLButtonElement => {
    const found = [...root.querySelectorAll('button')].find((b) => b.textContent === text);
    if (!found) throw new Error(`no button “${text}”`);
    return found;
  };
  const byLabel = <T extends HTMLElement>(label: string): T => {
    const found = root.querySelector<T>(`[aria-label="${label}"]`);
    if (!found) throw new Error(`no control “${label}”`);
    return found;
  };
  const submit = (input: HTMLElement): void => {
    (input.closest('form') as HTMLFormElement).requestSubmit();
  };
  const spec = () => store.scene.objects[0]!.orientation;
  return { store, context, notices, root, byText, byLabel, submit, spec };
}

describe('orientation panel', () => {
  it('applies the 170° preset as one undoable change and draws the plots', () => {
    const ui = mount();
    ui.byText('Two keys 170° apart').click();
    const spec = ui.spec();
    expect(spec.mode).toBe('keys');
    expect(spec.ghosts).toBe(true);
    expect(spec.keys.map((k) => k.frame)).toEqual([0, 120]);
    expect(2 * Math.acos(spec.keys[1]!.q[0]) * (180 / Math.PI)).toBeCloseTo(170, 10);
    expect(ui.root.querySelectorAll('canvas').length).toBe(3);
    ui.context.setFrame(60);
    const readout = ui.root.querySelector('.orientation-readout')!.textContent!;
    expect(readout).toContain('slerp 85.0°');
    expect(readout).toContain('nlerp 85.0°');
    ui.context.setFrame(30);
    // At a quarter: slerp 42.5°, nlerp on the chord 2·atan2(¼ sin 85°, ¾ + ¼ cos 85°) = 35.8°.
    const quarter = ui.root.querySelector('.orientation-readout')!.textContent!;
    expect(quarter).toContain('slerp 42.5°');
    expect(quarter).toContain('nlerp 35.8°');
    expect(ui.store.undo()).toBe(true);
    expect(ui.spec().keys).toEqual([]);
  });

  it('adds keys at the current frame from the object’s orientation and selects them', () => {
    const ui = mount();
    ui.byText('Add key at current frame').click();
    expect(ui.spec().mode).toBe('keys');
    expect(ui.spec().keys.map((k) => k.frame)).toEqual([0]);
    ui.context.setFrame(47.6);
    ui.byText('Add key at current frame').click();
    expect(ui.spec().keys.map((k) => k.frame)).toEqual([0, 48]);
    // With the keys equal, the orientation at frame 48 is that of the first key.
    expect(ui.spec().keys[1]!.q).toEqual(ui.spec().keys[0]!.q);
    const pressed = [...ui.root.querySelectorAll('.orientation-keys button')].map((b) =>
      b.getAttribute('aria-pressed'),
    );
    expect(pressed).toEqual(['false', 'true']);
    expect(ui.byLabel<HTMLInputElement>('Key frame').value).toBe('48');
    ui.byText('Delete selected key').click();
    expect(ui.spec().keys.map((k) => k.frame)).toEqual([0]);
  });

  it('a preset clears the key selection, so no stale key is edited', () => {
    const ui = mount();
    ui.byText('Two keys 170° apart').click();
    ui.root.querySelectorAll<HTMLButtonElement>('.orientation-keys button')[1]!.click();
    ui.byText('The same, the long way round').click();
    const pressed = [...ui.root.querySelectorAll('.orientation-keys button')].map((b) =>
      b.getAttribute('aria-pressed'),
    );
    expect(pressed).toEqual(['false', 'false']);
    expect(ui.byText('Delete selected key').disabled).toBe(true);
    expect(ui.byLabel<HTMLInputElement>('Key frame').disabled).toBe(true);
  });

  it('sets the selected key from Euler degrees and from axis–angle', () => {
    const ui = mount();
    ui.byText('Two keys 170° apart').click();
    ui.root.querySelectorAll<HTMLButtonElement>('.orientation-keys button')[1]!.click();
    ui.byLabel<HTMLSelectElement>('Euler order').value = 'ZYX';
    ui.byLabel<HTMLSelectElement>('Euler order').dispatchEvent(new Event('change'));
    const [x, y, z] = ['x', 'y', 'z'].map((a) =>
      ui.byLabel<HTMLInputElement>(`Euler ${a} (degrees)`),
    );
    x!.value = '10';
    y!.value = '20';
    z!.value = '30';
    ui.submit(x!);
    const expected = fromEuler({
      x: radians((10 * Math.PI) / 180),
      y: radians((20 * Math.PI) / 180),
      z: radians((30 * Math.PI) / 180),
      order: 'ZYX',
    });
    ui.spec().keys[1]!.q.forEach((c, i) => expect(c).toBeCloseTo(expected[i]!, 14));

    ui.byLabel<HTMLInputElement>('Axis x').value = '0';
    ui.byLabel<HTMLInputElement>('Axis y').value = '0';
    ui.byLabel<HTMLInputElement>('Axis z').value = '2';
    ui.byLabel<HTMLInputElement>('Angle (degrees)').value = '90';
    ui.submit(ui.byLabel('Angle (degrees)'));
    const q = ui.spec().keys[1]!.q;
    [Math.SQRT1_2, 0, 0, Math.SQRT1_2].forEach((c, i) => expect(q[i]).toBeCloseTo(c, 14));
    // The fields show the stored key again.
    expect(ui.byLabel<HTMLInputElement>('Axis z').value).toBe('1');
  });

  it.each([
    ['Euler y (degrees)', 'abc', 'must be a number'],
    ['Euler x (degrees)', '', 'is empty'],
    ['Euler z (degrees)', 'NaN', 'must be a number'],
    ['Angle (degrees)', '1e999', 'too large'],
    ['Axis x', 'twelve', 'must be a number'],
    ['Key frame', '7.5', 'whole number'],
    ['Key frame', '500', 'between 0 and 120'],
  ])('invalid input in “%s” (%s) shows a message and changes nothing', (label, text, words) => {
    const ui = mount();
    ui.byText('Two keys 170° apart').click();
    ui.root.querySelectorAll<HTMLButtonElement>('.orientation-keys button')[1]!.click();
    const before = ui.store.scene;
    const input = ui.byLabel<HTMLInputElement>(label);
    input.value = text;
    ui.submit(input);
    expect(ui.store.scene).toBe(before);
    const message = ui.root.querySelector('[role="alert"]')!;
    expect(message.textContent).toContain(words);
    expect(input.getAttribute('aria-invalid')).toBe('true');
  });

  it('refuses a zero axis and a frame another key holds', () => {
    const ui = mount();
    ui.byText('Two keys 170° apart').click();
    ui.root.querySelectorAll<HTMLButtonElement>('.orientation-keys button')[1]!.click();
    const before = ui.store.scene;
    for (const axis of ['x', 'y', 'z']) ui.byLabel<HTMLInputElement>(`Axis ${axis}`).value = '0';
    ui.submit(ui.byLabel('Axis x'));
    expect(ui.root.querySelector('[role="alert"]')!.textContent).toContain('axis must not be zero');
    ui.byLabel<HTMLInputElement>('Key frame').value = '0';
    ui.submit(ui.byLabel('Key frame'));
    expect(ui.root.querySelector('[role="alert"]')!.textContent).toContain(
      'already a key at frame 0',
    );
    expect(ui.store.scene).toBe(before);
    ui.byLabel<HTMLInputElement>('Key frame').value = '90';
    ui.submit(ui.byLabel('Key frame'));
    expect(ui.spec().keys.map((k) => k.frame)).toEqual([0, 90]);
    expect(ui.root.querySelector('[role="alert"]')!.textContent).toBe('');
  });

  it('the method, long-path and ghost controls edit the scene, each one undo step', () => {
    const ui = mount();
    ui.byText('Two keys 170° apart').click();
    const method = ui.root.querySelectorAll('select')[1] as HTMLSelectElement;
    method.value = 'squad';
    method.dispatchEvent(new Event('change'));
    expect(ui.spec().method).toBe('squad');
    const boxes = ui.root.querySelectorAll<HTMLInputElement>('input[type="checkbox"]');
    boxes[0]!.click();
    expect(ui.spec().longPath).toBe(true);
    boxes[1]!.click();
    expect(ui.spec().ghosts).toBe(false);
    ui.store.undo();
    expect(ui.spec().ghosts).toBe(true);
    expect(boxes[1]!.checked).toBe(true);
    ui.store.undo();
    ui.store.undo();
    expect(ui.spec().method).toBe('slerp');
    expect(method.value).toBe('slerp');
  });

  it('shows a plain message for a scene without objects', () => {
    const store = new SceneStore(createScene({}));
    host = document.createElement('div');
    document.body.append(host);
    panel = mountOrientationPanel(host, testContext(store).context);
    expect(host.textContent).toContain('no moving object');
  });
});
