/**
 * The Camera panel (issue 10): the scene's cameras (add, remove, choose), the chosen one's path,
 * center of interest (fixed point, object, point ahead, barycenter of K points ahead, COI path),
 * up (world y, a vector, an up path), tilt, damping, field of view and where its view is shown
 * (off, the inset, the main view); its status at the current frame (the core's fallbacks in
 * words); and the angular speed of each camera's view over time. View model: ./model.ts.
 */
import { addCamera, removeCamera, setCamera } from '../../sim/camera/edits';
import { SCENE_LIMITS } from '../../sim/limits';
import type { CameraSpec, Scene } from '../../sim/scene';
import type { AppContext, Panel } from '../context';
import { button, element, labelled, PANEL_BUTTON, PANEL_LABEL, select } from '../dom';
import { createNumberField, type NumberField } from '../fields/number-field';
import { createPlot } from '../plot/plot';
import {
  cameraPanelModel,
  centerOfInterestOfKind,
  COI_CHOICES,
  UP_CHOICES,
  upOfKind,
  VIEW_CHOICES,
  type CameraPanelModel,
} from './model';

type Change = Partial<Omit<CameraSpec, 'id'>>;

const options = (items: readonly { id: string; name: string }[]) =>
  items.map((item) => element('option', { text: item.name, attributes: { value: item.id } }));

function cameraFields(ctx: AppContext, cameraId: () => string | null) {
  const change = (make: (camera: CameraSpec, scene: Scene) => Change) => {
    const id = cameraId();
    if (id === null) return undefined;
    return ctx.store.update((scene) => {
      const camera = scene.cameras?.find((c) => c.id === id);
      return camera ? setCamera(scene, id, make(camera, scene)) : scene;
    });
  };
  const field = (
    label: string,
    name: string,
    min: number,
    max: number,
    make: (v: number, c: CameraSpec) => Change,
  ): NumberField =>
    createNumberField({ label, field: name, min, max, apply: (v) => change((c) => make(v, c)) });
  const C = SCENE_LIMITS.coordinate;
  const path = element('select', { data: { field: 'camera-path' } });
  path.addEventListener('change', () => change(() => ({ curveId: path.value })));
  const coi = select(COI_CHOICES, (kind) =>
    change((_c, scene) => ({ centerOfInterest: centerOfInterestOfKind(kind, scene) })),
  );
  coi.dataset.field = 'camera-coi';
  const point = [0, 1, 2].map((i) =>
    field(`COI ${'xyz'[i]}`, `coi-${'xyz'[i]}`, -C, C, (v, c) => {
      if (c.centerOfInterest.kind !== 'fixed') return {};
      const p = [...c.centerOfInterest.point] as [number, number, number];
      p[i] = v;
      return { centerOfInterest: { kind: 'fixed', point: p } };
    }),
  );
  const object = element('select', { data: { field: 'coi-object' } });
  object.addEventListener('change', () =>
    change(() => ({ centerOfInterest: { kind: 'object', objectId: object.value } })),
  );
  const coiCurve = element('select', { data: { field: 'coi-path' } });
  coiCurve.addEventListener('change', () =>
    change((c) => ({
      centerOfInterest: {
        kind: 'path',
        curveId: coiCurve.value,
        speed: c.centerOfInterest.kind === 'path' ? c.centerOfInterest.speed : { kind: 'sine' },
      },
    })),
  );
  const ahead = field('look-ahead δs', 'coi-ahead', -C, C, (v) => ({
    centerOfInterest: { kind: 'ahead', lookAhead: v },
  }));
  const spacing = field('spacing δs', 'coi-spacing', -C, C, (v, c) => ({
    centerOfInterest: {
      kind: 'barycenter',
      spacing: v,
      count: c.centerOfInterest.kind === 'barycenter' ? c.centerOfInterest.count : 6,
    },
  }));
  const count = createNumberField({
    label: 'K points',
    field: 'coi-count',
    min: 1,
    max: SCENE_LIMITS.barycenterPoints,
    integer: true,
    apply: (v) =>
      change((c) => ({
        centerOfInterest: {
          kind: 'barycenter',
          count: v,
          spacing: c.centerOfInterest.kind === 'barycenter' ? c.centerOfInterest.spacing : 0.5,
        },
      })),
  });
  const up = select(UP_CHOICES, (kind) => change((_c, scene) => ({ up: upOfKind(kind, scene) })));
  up.dataset.field = 'camera-up';
  const upCurve = element('select', { data: { field: 'up-path' } });
  upCurve.addEventListener('change', () =>
    change(() => ({ up: { kind: 'path', curveId: upCurve.value } })),
  );
  const tilt = field('tilt (°)', 'camera-tilt', -3600, 3600, (v) => ({ tiltDegrees: v }));
  const damping = field('damping T99 (s)', 'camera-damping', 0, SCENE_LIMITS.dampingMax, (v) => ({
    damping: v,
  }));
  const fov = field(
    'field of view (°)',
    'camera-fov',
    SCENE_LIMITS.fovMin,
    SCENE_LIMITS.fovMax,
    (v) => ({ fovDegrees: v }),
  );
  const view = select(VIEW_CHOICES, (value) => change(() => ({ view: value })));
  view.dataset.field = 'camera-view';
  const rows = {
    point: element('div', { className: 'ml-row', children: point.map((f) => f.element) }),
    object: labelled('object', object, PANEL_LABEL),
    ahead: ahead.element,
    barycenter: element('div', { className: 'ml-row', children: [spacing.element, count.element] }),
    path: labelled('COI path', coiCurve, PANEL_LABEL),
    upPath: labelled('up path', upCurve, PANEL_LABEL),
  };
  const root = element('div', {
    className: 'ml-stack',
    children: [
      labelled('camera path', path, PANEL_LABEL),
      labelled('looks at', coi, PANEL_LABEL),
      ...Object.values(rows),
      labelled('up', up, PANEL_LABEL),
      element('div', {
        className: 'ml-row',
        children: [tilt.element, damping.element, fov.element],
      }),
      labelled('view', view, PANEL_LABEL),
    ],
  });
  return {
    element: root,
    render(model: CameraPanelModel) {
      const camera = model.camera;
      root.hidden = camera === null;
      if (camera === null) return;
      path.replaceChildren(...options(model.curves));
      path.value = camera.curveId;
      coiCurve.replaceChildren(...options(model.curves));
      upCurve.replaceChildren(...options(model.curves));
      object.replaceChildren(...options(model.objects));
      const c = camera.centerOfInterest;
      coi.value = c.kind;
      rows.point.hidden = c.kind !== 'fixed';
      rows.object.hidden = c.kind !== 'object';
      rows.ahead.hidden = c.kind !== 'ahead';
      rows.barycenter.hidden = c.kind !== 'barycenter';
      rows.path.hidden = c.kind !== 'path';
      if (c.kind === 'fixed') point.forEach((f, i) => f.show(c.point[i]!));
      if (c.kind === 'object') object.value = c.objectId;
      if (c.kind === 'ahead') ahead.show(c.lookAhead);
      if (c.kind === 'barycenter') {
        spacing.show(c.spacing);
        count.show(c.count);
      }
      if (c.kind === 'path') coiCurve.value = c.curveId;
      up.value = camera.up.kind;
      rows.upPath.hidden = camera.up.kind !== 'path';
      if (camera.up.kind === 'path') upCurve.value = camera.up.curveId;
      tilt.show(camera.tiltDegrees);
      damping.show(camera.damping);
      fov.show(camera.fovDegrees);
      view.value = camera.view;
    },
  };
}

export function mountCameraPanel(container: HTMLElement, ctx: AppContext): Panel {
  const root = element('section', {
    className: 'ml-panel camera-panel',
    attributes: { 'aria-label': 'Cameras' },
  });
  let chosen: string | null = null;
  const cameraId = (): string | null =>
    cameraPanelModel(ctx.store.scene, chosen, 0).camera?.id ?? null;
  const list = element('select', { data: { field: 'camera' } });
  list.addEventListener('change', () => {
    chosen = list.value;
    render();
  });
  const add = button(
    'Add camera',
    'Add a camera on the selected curve',
    () => {
      const scene = ctx.store.scene;
      const curveId = ctx.getSelection().curveId ?? scene.curves[0]?.id;
      if (curveId === undefined)
        return ctx.notify('Draw a curve first: a camera rides a path.', 'error');
      const added = addCamera(scene, curveId);
      if (added === null)
        return ctx.notify(`A scene holds at most ${SCENE_LIMITS.cameras} cameras.`, 'error');
      chosen = added.cameraId;
      ctx.store.update(() => added.scene);
    },
    PANEL_BUTTON,
  );
  const remove = button(
    'Remove',
    'Remove this camera',
    () => {
      const id = cameraId();
      if (id !== null) ctx.store.update((scene) => removeCamera(scene, id));
    },
    PANEL_BUTTON,
  );
  const fields = cameraFields(ctx, cameraId);
  const status = element('p', {
    className: 'ml-note',
    data: { test: 'camera-status' },
    attributes: { role: 'status' },
  });
  const peak = element('p', { className: 'ml-note', data: { test: 'camera-peak' } });
  const plotSlot = element('div');
  const plot = createPlot(plotSlot, {
    title: 'Angular speed of the view (the fly-near effect)',
    x: { label: 't', unit: 's' },
    y: { label: 'ω', unit: '°/s', min: 0 },
  });
  root.append(
    element('h2', { text: 'Cameras' }),
    element('div', {
      className: 'ml-row',
      children: [labelled('camera', list, PANEL_LABEL), add, remove],
    }),
    fields.element,
    status,
    peak,
    plotSlot,
  );
  container.append(root);
  function render(): void {
    const frame = ctx.getFrame();
    const model = cameraPanelModel(ctx.store.scene, chosen, frame);
    list.replaceChildren(...options(model.cameras));
    if (model.camera) list.value = model.camera.id;
    remove.disabled = model.camera === null;
    fields.render(model);
    status.textContent =
      model.camera === null ? 'No camera yet: add one on a curve.' : `status: ${model.status}`;
    peak.textContent = model.peak;
    plotSlot.hidden = model.camera === null;
    plot.setSeries(model.angularSpeed);
    plot.setCursor(frame / ctx.store.scene.timeline.fps);
  }
  render();
  const unsubscribers = [ctx.store.subscribe(render), ctx.onFrame(render)];
  return {
    dispose() {
      for (const unsubscribe of unsubscribers) unsubscribe();
      plot.dispose();
      root.remove();
    },
  };
}
