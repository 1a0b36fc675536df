/**
 * The Frames panel (issue 10): the selected object's frame mode with the options that mode uses
 * (up vector, tilt, bank scale, limit, direction and look-ahead, anticipation δs, extra turns),
 * its status at the current frame, and the frame lab: its curve, the methods drawn side by side,
 * ribbons or ticks, the step count, the seam angle, the flaws marked in red, and the plot of each
 * method's twist against s. The view model is ./model.ts; every change is one store commit.
 */
import {
  setConstantTilt,
  setFrameLab,
  setFrameMode,
  setFrameOptions,
  toggleFrameLabMethod,
} from '../../sim/frames/edits';
import { SCENE_LIMITS } from '../../sim/limits';
import type { Scene } from '../../sim/scene';
import type { AppContext, Panel } from '../context';
import { checkbox, element, labelled, PANEL_LABEL, select } from '../dom';
import { createNumberField, type NumberField } from '../fields/number-field';
import { createPlot } from '../plot/plot';
import { FRAME_MODE_CHOICES, framesPanelModel, LAB_METHODS, type FrameModeChoice } from './model';

type Edit = (scene: Scene) => Scene;

function objectSection(ctx: AppContext, objectId: () => string | null) {
  const commit = (edit: Edit) => ctx.store.update(edit);
  const withId = (edit: (scene: Scene, id: string) => Scene) => {
    const id = objectId();
    return id === null ? undefined : commit((scene) => edit(scene, id));
  };
  const mode = select(FRAME_MODE_CHOICES, (value: FrameModeChoice) =>
    withId((scene, id) => setFrameMode(scene, id, value)),
  );
  mode.dataset.field = 'frame-mode';
  const number = (
    label: string,
    field: string,
    min: number,
    max: number,
    apply: (value: number) => Edit,
  ): NumberField =>
    createNumberField({
      label,
      field,
      min,
      max,
      apply: (value) => (objectId() === null ? undefined : commit(apply(value))),
    });
  const up = ['x', 'y', 'z'].map((axis, i) =>
    number(
      `up ${axis}`,
      `frame-up-${axis}`,
      -SCENE_LIMITS.coordinate,
      SCENE_LIMITS.coordinate,
      (v) => (scene) => {
        const id = objectId()!;
        const spec = scene.objects.find((o) => o.id === id)?.frame;
        if (!spec) return scene;
        const next = [...spec.up] as [number, number, number];
        next[i] = v;
        return setFrameOptions(scene, id, { up: next });
      },
    ),
  );
  const tilt = number(
    'tilt (°)',
    'frame-tilt',
    -3600,
    3600,
    (v) => (scene) => setConstantTilt(scene, objectId()!, v),
  );
  const bankScale = number(
    'bank scale k',
    'bank-scale',
    -100,
    100,
    (v) => (s) => setFrameOptions(s, objectId()!, { bank: { scale: v } }),
  );
  const bankLimit = number(
    'bank limit (°)',
    'bank-limit',
    0,
    90,
    (v) => (s) => setFrameOptions(s, objectId()!, { bank: { limitDegrees: v } }),
  );
  const bankAhead = number(
    'bank look-ahead δs',
    'bank-look-ahead',
    -SCENE_LIMITS.coordinate,
    SCENE_LIMITS.coordinate,
    (v) => (s) => setFrameOptions(s, objectId()!, { bank: { lookAhead: v } }),
  );
  const direction = select(
    [
      { value: 'inward', label: 'lean inward' },
      { value: 'outward', label: 'lean outward' },
    ] as const,
    (value) => withId((scene, id) => setFrameOptions(scene, id, { bank: { direction: value } })),
  );
  direction.dataset.field = 'bank-direction';
  const lookAhead = number(
    'look-ahead δs',
    'anticipation',
    -SCENE_LIMITS.coordinate,
    SCENE_LIMITS.coordinate,
    (v) => (s) => setFrameOptions(s, objectId()!, { lookAhead: v }),
  );
  const extraTurns = number(
    'extra turns',
    'extra-turns',
    -100,
    100,
    (v) => (s) => setFrameOptions(s, objectId()!, { extraTurns: Math.round(v) }),
  );
  const upRow = element('div', { className: 'ml-row', children: up.map((f) => f.element) });
  const bankRow = element('div', {
    className: 'ml-row',
    children: [
      bankScale.element,
      bankLimit.element,
      bankAhead.element,
      labelled('direction', direction, PANEL_LABEL),
    ],
  });
  const name = element('p', { className: 'ml-note' });
  const status = element('p', { className: 'ml-note', data: { test: 'frame-status' } });
  const element_ = element('div', {
    className: 'ml-stack',
    children: [
      name,
      labelled('frame mode', mode, PANEL_LABEL),
      upRow,
      tilt.element,
      bankRow,
      lookAhead.element,
      extraTurns.element,
      status,
    ],
  });
  return {
    element: element_,
    render(model: ReturnType<typeof framesPanelModel>['object']) {
      element_.hidden = model === null;
      if (model === null) return;
      name.textContent = `${model.name}${model.usesKeys ? ' (uses orientation keys: a frame mode switches to facing along the path)' : ''}`;
      if (document.activeElement !== mode) mode.value = model.mode;
      upRow.hidden = !model.shows.up;
      bankRow.hidden = !model.shows.bank;
      lookAhead.element.hidden = !model.shows.lookAhead;
      extraTurns.element.hidden = !model.shows.extraTurns;
      tilt.element.hidden = !model.shows.tilt;
      const spec = model.spec;
      if (spec) {
        up.forEach((f, i) => f.show(spec.up[i]!));
        tilt.show(model.tiltDegrees);
        tilt.setDisabled(model.tiltKeyed);
        bankScale.show(spec.bank.scale);
        bankLimit.show(spec.bank.limitDegrees);
        bankAhead.show(spec.bank.lookAhead);
        direction.value = spec.bank.direction;
        lookAhead.show(spec.lookAhead);
        extraTurns.show(spec.extraTurns);
      }
      status.textContent = model.status;
    },
  };
}

function labSection(ctx: AppContext) {
  const commit = (edit: Edit) => ctx.store.update(edit);
  const on = checkbox((checked) => commit((scene) => setFrameLab(scene, checked ? {} : null)));
  on.dataset.field = 'frame-lab';
  const curve = element('select');
  curve.dataset.field = 'frame-lab-curve';
  curve.addEventListener('change', () =>
    commit((scene) => setFrameLab(scene, { curveId: curve.value })),
  );
  const methods = LAB_METHODS.map((method) => {
    const box = checkbox((checked) =>
      commit((scene) => toggleFrameLabMethod(scene, method, checked)),
    );
    box.dataset.field = `frame-lab-${method}`;
    return { method, box, label: labelled(method, box, PANEL_LABEL) };
  });
  const display = select(
    [
      { value: 'ribbons', label: 'ribbons' },
      { value: 'ticks', label: 'axis ticks' },
    ] as const,
    (value) => commit((scene) => setFrameLab(scene, { display: value })),
  );
  const steps = createNumberField({
    label: 'steps',
    field: 'frame-lab-steps',
    min: 1,
    max: SCENE_LIMITS.frameLabSteps,
    integer: true,
    apply: (v) => ctx.store.update((scene) => setFrameLab(scene, { steps: v })),
  });
  const seam = element('p', { className: 'ml-note', data: { test: 'frame-seam' } });
  const flaws = element('p', { className: 'ml-note', data: { test: 'frame-flaws' } });
  const body = element('div', {
    className: 'ml-stack',
    children: [
      labelled('curve', curve, PANEL_LABEL),
      element('div', { className: 'ml-row', children: methods.map((m) => m.label) }),
      element('div', {
        className: 'ml-row',
        children: [labelled('draw', display, PANEL_LABEL), steps.element],
      }),
      seam,
      flaws,
    ],
  });
  const plotSlot = element('div');
  const plot = createPlot(plotSlot, {
    title: 'Twist against s (roll about the tangent relative to the RMF)',
    x: { label: 's', unit: 'scene units' },
    y: { label: 'twist', unit: '°' },
  });
  const root = element('div', {
    className: 'ml-stack',
    children: [
      element('h3', { text: 'Frame lab' }),
      labelled('show the frame lab', on, PANEL_LABEL),
      body,
      plotSlot,
    ],
  });
  return {
    element: root,
    plot,
    render(model: ReturnType<typeof framesPanelModel>['lab']) {
      on.checked = model.on;
      body.hidden = !model.on;
      plotSlot.hidden = !model.on;
      curve.replaceChildren(
        ...model.curves.map((c) =>
          element('option', { text: c.name, attributes: { value: c.id } }),
        ),
      );
      if (model.curveId !== null) curve.value = model.curveId;
      methods.forEach((m, i) => {
        const shown = model.methods[i]!;
        m.box.checked = shown.shown;
        (m.label.firstChild as HTMLElement).textContent = shown.label;
      });
      display.value = model.display;
      steps.show(model.steps);
      seam.textContent = model.seam;
      seam.hidden = model.seam === '';
      flaws.textContent = model.flaws;
      plot.setSeries(model.twist);
    },
  };
}

export function mountFramesPanel(container: HTMLElement, ctx: AppContext): Panel {
  const root = element('section', {
    className: 'ml-panel frames-panel',
    attributes: { 'aria-label': 'Frames' },
  });
  const empty = element('p', { className: 'ml-note', text: 'There is no moving object yet.' });
  const objectId = (): string | null => {
    const scene = ctx.store.scene;
    const selected = ctx.getSelection().objectId;
    return (scene.objects.find((o) => o.id === selected) ?? scene.objects[0])?.id ?? null;
  };
  const objects = objectSection(ctx, objectId);
  const lab = labSection(ctx);
  root.append(
    element('h2', { text: 'Frames along the path' }),
    empty,
    objects.element,
    lab.element,
  );
  container.append(root);
  const render = (): void => {
    const model = framesPanelModel(ctx.store.scene, ctx.getSelection().objectId, ctx.getFrame());
    empty.hidden = model.object !== null;
    objects.render(model.object);
    lab.render(model.lab);
  };
  render();
  const unsubscribers = [ctx.store.subscribe(render), ctx.onFrame(render), ctx.onSelection(render)];
  return {
    dispose() {
      for (const unsubscribe of unsubscribers) unsubscribe();
      lab.plot.dispose();
      root.remove();
    },
  };
}
