// Every edit the store's gate refuses is said once: at the field that made it when there is one
// (ui/fields/number-field.ts), otherwise in a banner (app.ts, store.subscribeRefusals).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startApp, type MotionLabHandle } from '../../../src/app/app';
import { EQUAL_S_COLOR, EQUAL_U_COLOR } from '../../../src/sim/arc-length/palette';
import { createNumberField } from '../../../src/ui/fields/number-field';

let app: MotionLabHandle;
let root: HTMLElement;

beforeAll(async () => {
  history.replaceState(null, '', location.pathname + location.search);
  root = document.createElement('div');
  root.style.setProperty('width', '900px');
  root.style.setProperty('height', '600px');
  document.body.append(root);
  app = await startApp(root, { storage: null, autoplay: false });
});
afterAll(() => {
  root.remove();
  history.replaceState(null, '', location.pathname + location.search);
});

const nextMicrotasks = () => new Promise((resolve) => setTimeout(resolve, 0));

describe('refused edits', () => {
  it('an edit refused where no field shows it gets one banner with the schema message', async () => {
    app.notices.dismissAll();
    const shown = app.store.scene;
    const result = app.store.update((s) => ({
      ...s,
      timeline: { ...s.timeline, fps: Number.NaN },
    }));
    expect(result).toMatchObject({ ok: false, path: 'timeline.fps' });
    expect(app.store.scene).toBe(shown);
    await nextMicrotasks();
    const message = result.ok ? '' : result.message;
    expect(message).toMatch(/fps/);
    expect(app.notices.errors).toEqual([message]);
  });

  it('an edit refused through a number field is shown at the field only, not as a banner', async () => {
    app.notices.dismissAll();
    const field = createNumberField({
      label: 'Frames per second',
      field: 'probe-fps',
      apply: (fps) => app.store.update((s) => ({ ...s, timeline: { ...s.timeline, fps } })),
    });
    root.append(field.element);
    field.show(app.store.scene.timeline.fps);
    field.input.value = '1e300';
    field.input.dispatchEvent(new Event('change'));
    await nextMicrotasks();
    expect(field.message.textContent).toMatch(/^Frames per second: refused, .*fps/);
    expect(field.message.dataset.kind).toBe('refused');
    expect(app.notices.errors).toEqual([]);
    field.element.remove();
  });

  it('the legend swatches show the bead colours, set through the CSSOM', () => {
    const rgb = (hex: string) =>
      `rgb(${[1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)).join(', ')})`;
    const swatches = [...root.querySelectorAll<HTMLElement>('.legend__swatch')];
    expect(swatches.map((swatch) => getComputedStyle(swatch).backgroundColor)).toEqual([
      rgb(EQUAL_U_COLOR),
      rgb(EQUAL_S_COLOR),
    ]);
  });
});
