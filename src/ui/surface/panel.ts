/**
 * The Surface panel: the lecture's "Path along a surface". A preset or a formula y = f(x, z)
 * (its syntax error shown with a caret at the position), A and B typed or picked with a click on
 * the mesh, the paths between them (plane cut, valley by RK4 descent, the greedy grid walk, the
 * heat-method geodesic) with their lengths, and "ride" to make one a curve that the object
 * follows standing on the surface (up = the surface normal). The paths are computed in the
 * heavy-work worker (sim/surface/paths-tracker.ts; 0.3–0.5 s on a loaded machine) while the panel
 * says "Computing the paths…" with the job's progress and the tab keeps running; each edit
 * cancels the superseded job, and only a finished job's paths are shown. The 3D view draws the mesh, contours, A, B and the
 * paths (scene/surface/surface-layer.ts).
 */
import type { SurfacePathKind } from '../../sim/scene';
import {
  sharedSurfacePathsTracker,
  type SurfacePathsTracker,
} from '../../sim/surface/paths-tracker';
import {
  setEndpoint,
  setSurfaceSpec,
  SURFACE_PRESETS,
  togglePath,
  useSurfacePath,
  withSurface,
  DEFAULT_SURFACE,
} from '../../sim/surface/edits';
import type { AppContext, Panel } from '../context';
import {
  button,
  checkbox,
  element,
  labelled,
  PANEL_BUTTON,
  PANEL_LABEL,
  select,
  setInputValue,
} from '../dom';
import { createNumberField } from '../fields/number-field';
import { pointerTool } from '../capture/pointer-tool';
import { SURFACE_CHOICES, surfaceView, type SurfaceChoice, type SurfaceView } from './model';

const DEFAULT_FORMULA = 'exp(-(x^2 + z^2)) - 0.5*exp(-((x-1.5)^2 + z^2))';

function endpointRow(context: AppContext, which: 'a' | 'b') {
  const row = element('div', { className: 'ml-row' });
  const name = which.toUpperCase();
  const fields = ([0, 1] as const).map((axis) =>
    createNumberField({
      label: `${name} ${axis === 0 ? 'x' : 'z'}`,
      field: `surface-${which}-${axis === 0 ? 'x' : 'z'}`,
      min: -50,
      max: 50,
      apply: (value) => {
        const spec = context.store.scene.surface ?? DEFAULT_SURFACE;
        const point: [number, number] = [spec[which][0], spec[which][1]];
        point[axis] = value;
        const next = setEndpoint(context.store.scene, which, point);
        return next
          ? context.store.commit(next)
          : { ok: false as const, message: `${name} must lie on the surface (inside its bounds)` };
      },
    }),
  );
  const pick = button(
    `Pick ${name}`,
    `Click on the surface to place ${name}`,
    () => pointerTool.set(pointerTool.mode === `pick-${which}` ? 'none' : `pick-${which}`),
    PANEL_BUTTON,
  );
  pick.dataset.action = `pick-${which}`;
  const height = element('span', { className: 'ml-note' });
  row.append(...fields.map((f) => f.element), pick, height);
  return {
    element: row,
    show(view: SurfaceView) {
      fields[0]!.show(view.spec[which][0]);
      fields[1]!.show(view.spec[which][1]);
      const y = view.heights[which];
      height.textContent = y === null ? '' : `y = ${y.toFixed(3)}`;
      pick.setAttribute('aria-pressed', String(pointerTool.mode === `pick-${which}`));
    },
  };
}

function pathTable(context: AppContext) {
  const table = element('table', { data: { role: 'surface-paths' } });
  table.setAttribute('aria-label', 'Paths from A to B and their lengths');
  const head = element('thead');
  head.append(
    element('tr', {
      children: ['path', 'shown', 'length', ''].map((t) => element('th', { text: t })),
    }),
  );
  const body = element('tbody');
  table.append(head, body);
  const ride = (kind: SurfacePathKind): void => {
    const result = useSurfacePath(context.store.scene, kind, context.getSelection().objectId);
    if (result === null) context.notify('This path cannot be followed.', 'error');
    else if (context.store.commit(result.scene).ok) {
      context.notify(`The object rides the ${kind} path, standing on the surface.`);
    }
  };
  return {
    element: table,
    show(view: SurfaceView) {
      body.replaceChildren(
        ...(view.rows ?? []).map((row) => {
          const swatch = element('span', { className: 'ml-swatch' });
          swatch.style.setProperty('--swatch', row.color);
          const shown = checkbox((on) =>
            context.store.update((scene) => togglePath(scene, row.kind, on)),
          );
          shown.checked = row.shown;
          shown.setAttribute('aria-label', `show ${row.name}`);
          const rideButton = button(
            'Ride',
            `The object follows the ${row.name}`,
            () => ride(row.kind),
            PANEL_BUTTON,
          );
          rideButton.disabled = !row.available;
          return element('tr', {
            data: { path: row.kind },
            children: [
              element('th', { attributes: { scope: 'row' }, children: [swatch, row.name] }),
              element('td', { children: [shown] }),
              element('td', { text: row.length, data: { role: 'length' } }),
              element('td', { children: [rideButton] }),
            ],
          });
        }),
      );
    },
  };
}

export function mountSurfacePanel(
  container: HTMLElement,
  context: AppContext,
  tracker: SurfacePathsTracker = sharedSurfacePathsTracker(),
): Panel {
  const store = context.store;
  const root = element('section', { className: 'ml-panel ml-surface-panel' });
  root.setAttribute('aria-label', 'Paths on a surface');
  const kind = select(SURFACE_CHOICES, (choice: SurfaceChoice) =>
    store.update((scene) => {
      const base = scene.surface ? scene : withSurface(scene, DEFAULT_SURFACE);
      return setSurfaceSpec(
        base,
        choice === 'expression'
          ? { kind: 'expression', text: DEFAULT_FORMULA }
          : SURFACE_PRESETS[choice]!,
      );
    }),
  );
  kind.dataset.field = 'surface-kind';
  const formula = element('input', {
    attributes: { type: 'text', spellcheck: 'false' },
    data: { field: 'surface-formula' },
  });
  formula.addEventListener('change', () =>
    store.update((scene) => setSurfaceSpec(scene, { kind: 'expression', text: formula.value })),
  );
  const formulaLabel = labelled('y =', formula, PANEL_LABEL);
  const error = element('pre', { className: 'ml-error', data: { role: 'formula-error' } });
  error.setAttribute('role', 'alert');
  const status = element('p', { className: 'ml-note', data: { role: 'surface-status' } });
  const a = endpointRow(context, 'a');
  const b = endpointRow(context, 'b');
  const paths = pathTable(context);
  const show = button(
    'Show surface',
    'Two hills with a valley between them',
    () => store.update((scene) => withSurface(scene, scene.surface ?? DEFAULT_SURFACE)),
    PANEL_BUTTON,
  );
  const hide = button(
    'Hide surface',
    '',
    () => store.update((scene) => withSurface(scene, null)),
    PANEL_BUTTON,
  );
  root.append(
    element('div', {
      className: 'ml-row',
      children: [labelled('surface', kind, PANEL_LABEL), show, hide],
    }),
    formulaLabel,
    error,
    a.element,
    b.element,
    status,
    element('div', { className: 'ml-scroll', children: [paths.element] }),
  );
  container.append(root);

  const render = (): void => {
    const state = tracker.stateOf(store.scene.surface ?? null);
    const view = surfaceView(store.scene, state.kind === 'ready' ? state.outcome : null);
    kind.value = view.choice;
    formulaLabel.hidden = view.choice !== 'expression';
    setInputValue(formula, view.formula);
    error.textContent = view.error ? `${view.error.message}\n${view.error.caret}` : '';
    status.textContent = store.scene.surface
      ? (view.failure ??
        (state.kind === 'computing'
          ? `Computing the paths…${state.progress > 0 ? ` ${Math.round(100 * state.progress)} %` : ''}`
          : 'Lengths on the surface, scene units.'))
      : 'No surface in the scene: choose one or press Show surface.';
    root.setAttribute('aria-busy', String(state.kind === 'computing'));
    a.show(view);
    b.show(view);
    paths.show(view);
  };
  // Each edit asks the tracker for the new surface's paths (a worker job, the superseded one
  // cancelled); its progress and its result draw the panel again.
  render();
  const unsubscribe = store.subscribe(render);
  const unTracker = tracker.subscribe(render);
  const unTool = pointerTool.onChange(render);
  return {
    dispose() {
      unsubscribe();
      unTracker();
      unTool();
      if (pointerTool.mode.startsWith('pick')) pointerTool.set('none');
      root.remove();
    },
  };
}
