/**
 * The fitting panel: the lecture's "Curve fitting to position–time pairs". The user places timed
 * points (from the moving object at the current frame, by typing in the table, or the lecture's
 * example), chooses the order k, the number n of control points and the solver, and sees the
 * least-squares B-spline P(t) = Σ Bᵢ Nᵢ,ₖ(t): its residuals (table and plot), the condition
 * number of N, a clear message when the samples cannot determine the control points, and the
 * lecture's trade-off "the higher the order, the higher the wiggling" as a table over k = 2…6.
 * The 3D view draws the fitted curve and its control points (scene/fitting/fit-layer.ts).
 *
 * This file is the DOM part: small builders over the one DOM kit and the one number field; what
 * to show and what each input does is the view model, model.ts. Every change goes through the
 * store (undoable, in the link). Sample times are in frames.
 */
import type { BSplineFit } from '../../core/fitting/bspline-fit';
import type { FitSpec, Scene } from '../../sim/scene';
import type { CommitResult } from '../../sim/store';
import { SCENE_LIMITS } from '../../sim/schema';
import { evaluateObject } from '../../sim/evaluate';
import type { AppContext, Panel } from '../context';
import {
  button,
  element,
  fillTable,
  frameThrottle,
  labelled,
  PANEL_BUTTON,
  PANEL_LABEL,
} from '../dom';
import { createNumberField, type NumberField } from '../fields/number-field';
import { createPlot, type Plot } from '../plot/plot';
import {
  addSample,
  EMPTY_FIT,
  editSample,
  illConditionedFit,
  removeSample,
  setShape,
  withFit,
} from '../../sim/fitting/edits';
import {
  addRowEdit,
  changeFit,
  componentSeries,
  fitView,
  loadLectureEdit,
  residualSeries,
  residualText,
  sampleFieldName,
  sampleMarkers,
  wiggleView,
} from './model';

/** Applies a fit edit through the store. */
type ChangeFit = (edit: (fit: FitSpec) => FitSpec) => CommitResult;

function sourceRow(context: AppContext, change: ChangeFit): HTMLElement {
  const store = context.store;
  const update = (edit: (scene: Scene) => Scene) => () => store.update(edit);
  const addFromObject = (): void => {
    const scene = store.scene;
    const selected = context.getSelection().objectId;
    const object = scene.objects.find((o) => o.id === selected) ?? scene.objects[0];
    if (!object) {
      context.notify('There is no moving object to take a position from', 'error');
      return;
    }
    const frame = context.getFrame();
    const position = evaluateObject(scene, object, frame).position;
    change((fit) => addSample(fit, { t: frame, p: position }));
  };
  return element('div', {
    className: 'ml-row',
    children: [
      button(
        'Load lecture example',
        'Seven position–time pairs, k = 4, n = 5',
        update(loadLectureEdit),
        PANEL_BUTTON,
      ),
      button(
        'Load ill-conditioned example',
        'Samples that starve two knot spans: κ(N) ≈ 2e7, the normal equations break down, QR fits',
        update((scene) => withFit(scene, illConditionedFit())),
        PANEL_BUTTON,
      ),
      button(
        'Add object position',
        'The moving object at the current frame',
        addFromObject,
        PANEL_BUTTON,
      ),
      button('Add row', '', () => change(addRowEdit), PANEL_BUTTON),
      button(
        'Clear',
        '',
        update((scene) => withFit(scene, null)),
        PANEL_BUTTON,
      ),
    ],
  });
}

interface ShapeRow {
  readonly element: HTMLElement;
  show(spec: FitSpec | null): void;
}

function shapeRow(change: ChangeFit): ShapeRow {
  const orderField = createNumberField({
    label: 'order k',
    quantity: 'Order k',
    field: 'order',
    min: SCENE_LIMITS.orderMin,
    max: SCENE_LIMITS.orderMax,
    integer: true,
    apply: (k) => change((fit) => setShape(fit, k, fit.controlPoints)),
  });
  const countField = createNumberField({
    label: 'control points n',
    quantity: 'Control points n',
    field: 'control-points',
    min: SCENE_LIMITS.orderMin,
    max: SCENE_LIMITS.fitControlPoints,
    integer: true,
    apply: (n) => change((fit) => setShape(fit, fit.order, n)),
  });
  const solverSelect = element('select', { data: { field: 'solver' } });
  for (const [value, label] of [
    ['normal-equations', 'normal equations (NᵀN) B = NᵀP'],
    ['qr', 'QR (Householder)'],
  ] as const) {
    const option = element('option', { text: label });
    option.value = value;
    solverSelect.append(option);
  }
  solverSelect.addEventListener('change', () =>
    change((fit) => ({ ...fit, solver: solverSelect.value as FitSpec['solver'] })),
  );
  return {
    element: element('div', {
      className: 'ml-row',
      children: [
        orderField.element,
        countField.element,
        labelled('solver', solverSelect, PANEL_LABEL),
      ],
    }),
    show(spec) {
      orderField.show(spec?.order ?? EMPTY_FIT.order);
      countField.show(spec?.controlPoints ?? EMPTY_FIT.controlPoints);
      solverSelect.value = spec?.solver ?? EMPTY_FIT.solver;
    },
  };
}

interface SampleTable {
  readonly element: HTMLElement;
  show(samples: FitSpec['samples'], fit: BSplineFit | null): void;
}

function sampleRow(index: number, change: ChangeFit, fields: NumberField[]): HTMLTableRowElement {
  const row = element('tr', { children: [element('th', { text: String(index + 1) })] });
  for (const field of ['t', 0, 1, 2] as const) {
    const name = sampleFieldName(index, field);
    const numberField = createNumberField({
      label: name,
      hiddenLabel: true,
      apply: (value) => change((fit) => editSample(fit, index, field, value)),
    });
    numberField.input.setAttribute('aria-label', name);
    fields.push(numberField);
    row.append(element('td', { children: [numberField.element] }));
  }
  const removeButton = button(
    '×',
    '',
    () => change((fit) => removeSample(fit, index)),
    PANEL_BUTTON,
  );
  removeButton.setAttribute('aria-label', `remove sample ${index + 1}`);
  row.append(element('td'), element('td', { children: [removeButton] }));
  return row;
}

function sampleTable(change: ChangeFit): SampleTable {
  const table = element('table', {
    attributes: { 'aria-label': 'Timed samples and residuals' },
  });
  const head = element('thead');
  fillTable(head, [['#', 't (frame)', 'x', 'y', 'z', '|residual|', '']], true);
  const body = element('tbody');
  table.append(head, body);
  /** The number fields of each sample row (t, x, y, z). */
  const sampleFields: NumberField[][] = [];
  return {
    element: element('div', { className: 'ml-scroll', children: [table] }),
    show(samples, fit) {
      if (body.rows.length !== samples.length) {
        sampleFields.length = 0;
        body.replaceChildren(
          ...samples.map((_, i) => sampleRow(i, change, (sampleFields[i] = []))),
        );
      }
      samples.forEach((sample, i) => {
        const values = [sample.t, sample.p[0], sample.p[1], sample.p[2]];
        sampleFields[i]?.forEach((field, c) => field.show(values[c] ?? null));
        body.rows[i]!.cells[5]!.textContent = residualText(fit, i);
      });
    },
  };
}

interface WiggleSection {
  readonly elements: readonly HTMLElement[];
  show(spec: FitSpec | null, fit: BSplineFit | null): void;
}

function wiggleSection(change: ChangeFit): WiggleSection {
  const heading = element('h3', { text: 'Higher order, more wiggle' });
  const note = element('p', {
    text:
      'The same samples fitted with k = 2…6 (n raised to k where needed): how far the curve ' +
      'strays from the straight lines between consecutive samples, how much longer it is than ' +
      'they are, and how much it turns in all (∫|κ| ds).',
    className: 'ml-note',
  });
  const table = element('table', {
    attributes: { 'aria-label': 'Deviation between samples by order' },
  });
  const head = element('thead');
  fillTable(
    head,
    [['order k', 'n', 'rms residual', 'max deviation from chords', 'extra length', 'turning', '']],
    true,
  );
  const body = element('tbody');
  table.append(head, body);
  return {
    elements: [heading, note, table],
    show(spec, fit) {
      const view = wiggleView(spec, fit);
      note.hidden = view.noteHidden;
      body.replaceChildren(
        ...view.rows.map((row) => {
          const use = button(
            'Use',
            `Fit with k = ${row.order}`,
            () => change((f) => setShape(f, row.order, row.controlPoints)),
            PANEL_BUTTON,
          );
          const tr = element('tr', {
            children: [
              element('th', { text: String(row.order) }),
              element('td', { text: String(row.controlPoints) }),
              element('td', { text: row.rms }),
              element('td', { text: row.deviation }),
              element('td', { children: [use] }),
            ],
          });
          if (row.current) tr.setAttribute('aria-current', 'true');
          return tr;
        }),
      );
    },
  };
}

function fitPlots(host: HTMLElement): { readonly components: Plot; readonly residuals: Plot } {
  return {
    components: createPlot(host, {
      title: 'Fitted P(t) by coordinate, samples as dots',
      x: { label: 't', unit: 'frames' },
      y: { label: 'coordinate', unit: 'scene units' },
      height: 170,
    }),
    residuals: createPlot(host, {
      title: 'Residuals |Pⱼ − P(tⱼ)|',
      x: { label: 't', unit: 'frames' },
      y: { label: '|residual|', unit: 'scene units', min: 0 },
      height: 140,
    }),
  };
}

export function mountFittingPanel(container: HTMLElement, context: AppContext): Panel {
  const store = context.store;
  const change: ChangeFit = (edit) => store.update(changeFit(edit));

  const intro = element('p', {
    text:
      'Fit a B-spline P(t) = Σ Bᵢ Nᵢ,ₖ(t) to timed points (Pⱼ, tⱼ) by least squares: P = N B, ' +
      'solved through the normal equations NᵀN B = NᵀP (the lecture’s pseudoinverse) or by QR. ' +
      'Times are frames.',
    className: 'ml-note',
  });
  const shape = shapeRow(change);
  const message = element('p', { className: 'ml-error', attributes: { role: 'alert' } });
  const stats = element('p', { className: 'ml-note', attributes: { 'aria-live': 'polite' } });
  const samples = sampleTable(change);
  const plotHost = element('div');
  const plots = fitPlots(plotHost);
  const wiggle = wiggleSection(change);

  const root = element('section', {
    className: 'ml-panel ml-fitting-panel',
    attributes: { 'aria-label': 'Curve fitting to position–time pairs' },
    children: [
      intro,
      sourceRow(context, change),
      shape.element,
      message,
      stats,
      samples.element,
      plotHost,
      ...wiggle.elements,
    ],
  });
  container.append(root);

  const setCursor = (frame: number): void => {
    plots.components.setCursor(frame);
    plots.residuals.setCursor(frame);
  };

  function render(): void {
    const spec = store.scene.fit;
    shape.show(spec);
    const view = fitView(spec, context.fits);
    message.textContent = view.message;
    if (view.stats !== null) stats.textContent = view.stats;
    const sampleList = spec?.samples ?? [];
    samples.show(sampleList, view.fit);
    plots.components.setMarkers(sampleMarkers(sampleList));
    plots.components.setSeries(componentSeries(view.fit));
    plots.residuals.setSeries(residualSeries(sampleList, view.fit));
    wiggle.show(spec, view.fit);
    setCursor(context.getFrame());
  }

  const draw = frameThrottle(() => render());
  const unsubscribeStore = store.subscribe((scene, previous) => {
    if (scene.fit !== previous.fit || scene.timeline !== previous.timeline) draw.schedule();
  });
  const unsubscribeFits = context.fits?.subscribe(() => draw.schedule()) ?? (() => {});
  const unsubscribeFrame = context.onFrame(setCursor);
  render();

  return {
    dispose() {
      draw.cancel();
      unsubscribeStore();
      unsubscribeFits();
      unsubscribeFrame();
      plots.components.dispose();
      plots.residuals.dispose();
      root.remove();
    },
  };
}
