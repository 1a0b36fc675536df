/**
 * The fitting panel: the lecture's "Curve fitting to position–time pairs". The user places timed
 * points (from the moving object at the current frame, by typing in the table, or the lecture's
 * example), chooses the order k, the number n of control points and the solver, and sees the
 * least-squares B-spline P(t) = Σ Bᵢ Nᵢ,ₖ(t): its residuals (table and plot), the condition
 * number of N, a clear message when the samples cannot determine the control points, and the
 * lecture's trade-off "the higher the order, the higher the wiggling" as a table over k = 2…6.
 * The 3D view draws the fitted curve and its control points (scene/fitting/fit-layer.ts).
 *
 * Every change goes through the store (undoable, in the link). Sample times are in frames.
 */
import { fittedPosition, type BSplineFit } from '../../core/fitting/bspline-fit';
import type { FitSpec } from '../../sim/scene';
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
import { createPlot, type PlotMarker, type PlotPoint } from '../plot/plot';
import { formatValue } from '../plot/ticks';
import {
  addSample,
  EMPTY_FIT,
  editSample,
  fitOf,
  illConditionedFit,
  lectureFit,
  removeSample,
  setShape,
  solverDifference,
  wiggleTable,
  withFit,
} from '../../sim/fitting/edits';

const AXIS_COLORS = ['#d6336c', '#2f9e44', '#1c7ed6'] as const;
const AXIS_NAMES = ['x', 'y', 'z'] as const;
const CURVE_SAMPLES = 200;
/**
 * m · n² above which the comparison fits (the other solver, k = 2…6) are skipped: a dense QR costs
 * ~2mn² flops, and 5e7 keeps the extra fits near 0.1 s on a slow machine.
 */
const COMPARISON_WORK_LIMIT = 5e7;
const tooLargeToCompare = (spec: FitSpec): boolean =>
  spec.samples.length * Math.max(spec.controlPoints, 6) ** 2 > COMPARISON_WORK_LIMIT;

export function mountFittingPanel(container: HTMLElement, context: AppContext): Panel {
  const store = context.store;

  const root = element('section', { className: 'ml-panel ml-fitting-panel' });
  root.setAttribute('aria-label', 'Curve fitting to position–time pairs');
  const intro = element('p', {
    text:
      'Fit a B-spline P(t) = Σ Bᵢ Nᵢ,ₖ(t) to timed points (Pⱼ, tⱼ) by least squares: P = N B, ' +
      'solved through the normal equations NᵀN B = NᵀP (the lecture’s pseudoinverse) or by QR. ' +
      'Times are frames.',
    className: 'ml-note',
  });

  const sourceRow = element('div', { className: 'ml-row' });
  sourceRow.append(
    button(
      'Load lecture example',
      'Seven position–time pairs, k = 4, n = 5',
      () => loadLecture(),
      PANEL_BUTTON,
    ),
    button(
      'Load ill-conditioned example',
      'Samples that starve two knot spans: κ(N) ≈ 2e7, the normal equations break down, QR fits',
      () => store.update((scene) => withFit(scene, illConditionedFit())),
      PANEL_BUTTON,
    ),
    button(
      'Add object position',
      'The moving object at the current frame',
      () => addFromObject(),
      PANEL_BUTTON,
    ),
    button('Add row', '', () => addRow(), PANEL_BUTTON),
    button('Clear', '', () => store.update((scene) => withFit(scene, null)), PANEL_BUTTON),
  );

  const shapeRow = element('div', { className: 'ml-row' });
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
  const solverSelect = element('select');
  solverSelect.dataset.field = 'solver';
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
  shapeRow.append(
    orderField.element,
    countField.element,
    labelled('solver', solverSelect, PANEL_LABEL),
  );

  const message = element('p', { className: 'ml-error' });
  message.setAttribute('role', 'alert');
  const stats = element('p', { className: 'ml-note' });
  stats.setAttribute('aria-live', 'polite');

  const sampleTable = element('table');
  sampleTable.setAttribute('aria-label', 'Timed samples and residuals');
  const sampleHead = element('thead');
  fillTable(sampleHead, [['#', 't (frame)', 'x', 'y', 'z', '|residual|', '']], true);
  const sampleBody = element('tbody');
  sampleTable.append(sampleHead, sampleBody);
  const tableScroll = element('div', { className: 'ml-scroll' });
  tableScroll.append(sampleTable);

  const plotHost = element('div');
  const componentsPlot = createPlot(plotHost, {
    title: 'Fitted P(t) by coordinate, samples as dots',
    x: { label: 't', unit: 'frames' },
    y: { label: 'coordinate', unit: 'scene units' },
    height: 170,
  });
  const residualPlot = createPlot(plotHost, {
    title: 'Residuals |Pⱼ − P(tⱼ)|',
    x: { label: 't', unit: 'frames' },
    y: { label: '|residual|', unit: 'scene units', min: 0 },
    height: 140,
  });

  const wiggleHeading = element('h3', { text: 'Higher order, more wiggle' });
  const wiggleNote = element('p', {
    text:
      'The same samples fitted with k = 2…6 (n raised to k where needed): how far the curve ' +
      'strays from the straight lines between consecutive samples, how much longer it is than ' +
      'they are, and how much it turns in all (∫|κ| ds).',
    className: 'ml-note',
  });
  const wiggleTableElement = element('table');
  wiggleTableElement.setAttribute('aria-label', 'Deviation between samples by order');
  const wiggleHead = element('thead');
  fillTable(
    wiggleHead,
    [['order k', 'n', 'rms residual', 'max deviation from chords', 'extra length', 'turning', '']],
    true,
  );
  const wiggleBody = element('tbody');
  wiggleTableElement.append(wiggleHead, wiggleBody);

  root.append(
    intro,
    sourceRow,
    shapeRow,
    message,
    stats,
    tableScroll,
    plotHost,
    wiggleHeading,
    wiggleNote,
    wiggleTableElement,
  );
  container.append(root);

  // ---- edits -------------------------------------------------------------------------------

  function change(edit: (fit: FitSpec) => FitSpec): CommitResult {
    return store.update((scene) => withFit(scene, edit(scene.fit ?? EMPTY_FIT)));
  }

  function loadLecture(): void {
    const solver = store.scene.fit?.solver ?? 'qr';
    store.update((scene) => withFit(scene, lectureFit(scene.timeline.fps, solver)));
  }

  function addFromObject(): void {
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
  }

  function addRow(): void {
    const fit = store.scene.fit ?? EMPTY_FIT;
    const last = fit.samples[fit.samples.length - 1];
    const t = last ? last.t + 10 : 0;
    change((f) => addSample(f, { t, p: last ? last.p : [0, 0, 0] }));
  }

  // ---- drawing -----------------------------------------------------------------------------

  const draw = frameThrottle(() => render());

  function render(): void {
    const spec = store.scene.fit;
    orderField.show(spec?.order ?? EMPTY_FIT.order);
    countField.show(spec?.controlPoints ?? EMPTY_FIT.controlPoints);
    solverSelect.value = spec?.solver ?? EMPTY_FIT.solver;
    const samples = spec?.samples ?? [];
    let fit: BSplineFit | null = null;
    let progress: number | null = null;
    if (spec && samples.length > 0) {
      try {
        const state = context.fits?.stateOf(spec);
        if (state?.kind === 'computing') progress = state.progress;
        else fit = state?.kind === 'ready' ? state.fit : fitOf(spec);
      } catch (error) {
        message.textContent = `The samples cannot be fitted: ${String(error)}`;
      }
    }
    renderMessage(spec, fit);
    if (progress !== null) {
      // A large fit runs in the worker; the view keeps rendering and this says how far it is.
      message.textContent = `Computing the fit… ${Math.round(progress * 100)} %`;
    }
    renderTable(samples, fit);
    renderPlots(samples, fit);
    renderWiggle(spec, fit);
    const frame = context.getFrame();
    componentsPlot.setCursor(frame);
    residualPlot.setCursor(frame);
  }

  function renderMessage(spec: FitSpec | null, fit: BSplineFit | null): void {
    if (!spec || spec.samples.length === 0) {
      message.textContent = '';
      stats.textContent = 'No samples yet: load the lecture’s example or add points.';
      return;
    }
    if (!fit) return;
    if (!fit.ok) {
      const lead: Record<typeof fit.reason, string> = {
        'invalid-order': 'Order and control points do not fit together',
        'too-few-samples': 'Too few points',
        'too-few-distinct-times': 'Too few different times',
        'schoenberg-whitney': 'Rank deficient',
        'numerically-singular': 'Rank deficient (numerically)',
      };
      const normalEquations =
        fit.reason === 'numerically-singular' && /normal equations/.test(fit.message);
      message.textContent = `${normalEquations ? 'The normal equations fail' : lead[fit.reason]}: ${fit.message}.`;
      stats.textContent = '';
      return;
    }
    message.textContent = '';
    const kappa = fit.conditionNumber;
    const difference = tooLargeToCompare(spec) ? null : solverDifference(spec);
    const parts = [
      `κ(N) = ${formatValue(kappa)}; the normal equations solve with κ(NᵀN) = κ² = ${formatValue(kappa * kappa)}.`,
      `rms residual ${formatValue(fit.rmsResidual)}, largest ${formatValue(fit.maxResidual)} scene units.`,
    ];
    if (difference !== null) {
      parts.push(
        `Normal equations and QR differ by ${formatValue(difference)} in the control points.`,
      );
    }
    if (fit.duplicateTimes.length > 0) {
      parts.push(
        `Samples ${fit.duplicateTimes.map((g) => g.map((j) => j + 1).join(' and ')).join('; ')} share a time: their positions are averaged.`,
      );
    }
    stats.textContent = parts.join(' ');
  }

  /** The number fields of each sample row (t, x, y, z). */
  const sampleFields: NumberField[][] = [];

  function renderTable(samples: FitSpec['samples'], fit: BSplineFit | null): void {
    if (sampleBody.rows.length !== samples.length) {
      sampleFields.length = 0;
      sampleBody.replaceChildren(...samples.map((_, i) => sampleRow(i)));
    }
    samples.forEach((sample, i) => {
      const row = sampleBody.rows[i]!;
      const values = [sample.t, sample.p[0], sample.p[1], sample.p[2]];
      sampleFields[i]?.forEach((field, c) => field.show(values[c] ?? null));
      row.cells[5]!.textContent = fit?.ok ? formatValue(fit.residualLengths[i]!) : '—';
    });
  }

  function sampleRow(index: number): HTMLTableRowElement {
    const row = element('tr');
    row.append(element('th', { text: String(index + 1) }));
    const fields = ['t', 0, 1, 2] as const;
    const rowFields: NumberField[] = [];
    fields.forEach((field, c) => {
      const name = `sample ${index + 1} ${field === 't' ? 'time (frame)' : AXIS_NAMES[c - 1]}`;
      const numberField = createNumberField({
        label: name,
        hiddenLabel: true,
        apply: (value) => change((fit) => editSample(fit, index, field, value)),
      });
      numberField.input.setAttribute('aria-label', name);
      rowFields.push(numberField);
      row.append(element('td', { children: [numberField.element] }));
    });
    sampleFields[index] = rowFields;
    row.append(element('td'));
    const remove = element('td');
    const removeButton = button(
      '×',
      '',
      () => change((fit) => removeSample(fit, index)),
      PANEL_BUTTON,
    );
    removeButton.setAttribute('aria-label', `remove sample ${index + 1}`);
    remove.append(removeButton);
    row.append(remove);
    return row;
  }

  function renderPlots(samples: FitSpec['samples'], fit: BSplineFit | null): void {
    const markers: PlotMarker[] = [];
    for (const s of samples) {
      for (let c = 0; c < 3; c++) markers.push({ x: s.t, y: s.p[c]!, color: AXIS_COLORS[c]! });
    }
    componentsPlot.setMarkers(markers);
    if (!fit?.ok) {
      componentsPlot.setSeries([]);
      residualPlot.setSeries([]);
      return;
    }
    const [start, end] = fit.timeRange;
    const curve: PlotPoint[][] = [[], [], []];
    for (let i = 0; i <= CURVE_SAMPLES; i++) {
      const t = start + ((end - start) * i) / CURVE_SAMPLES;
      const p = fittedPosition(fit, t);
      for (let c = 0; c < 3; c++) curve[c]!.push([t, p[c]!]);
    }
    componentsPlot.setSeries(
      curve.map((points, c) => ({
        id: AXIS_NAMES[c]!,
        label: `${AXIS_NAMES[c]}(t)`,
        color: AXIS_COLORS[c]!,
        points,
      })),
    );
    residualPlot.setSeries([
      {
        id: 'residuals',
        label: '|Pⱼ − P(tⱼ)|',
        color: '#c92a2a',
        style: 'points',
        width: 3.5,
        points: samples.map((s, j): PlotPoint => [s.t, fit.residualLengths[j]!]),
      },
    ]);
  }

  function renderWiggle(spec: FitSpec | null, fit: BSplineFit | null): void {
    if (!spec || !fit || tooLargeToCompare(spec)) {
      wiggleBody.replaceChildren();
      wiggleNote.hidden = spec !== null && tooLargeToCompare(spec);
      return;
    }
    wiggleNote.hidden = false;
    const rows = wiggleTable(spec);
    wiggleBody.replaceChildren(
      ...rows.map((row) => {
        const tr = element('tr');
        if (row.order === spec.order) tr.setAttribute('aria-current', 'true');
        tr.append(
          element('th', { text: String(row.order) }),
          element('td', { text: String(row.controlPoints) }),
          element('td', { text: row.fit.ok ? formatValue(row.fit.rmsResidual) : '—' }),
          element('td', {
            text: row.deviation !== null ? formatValue(row.deviation) : row.fit.ok ? '—' : 'no fit',
          }),
        );
        const use = element('td');
        use.append(
          button(
            'Use',
            `Fit with k = ${row.order}`,
            () => change((f) => setShape(f, row.order, row.controlPoints)),
            PANEL_BUTTON,
          ),
        );
        tr.append(use);
        return tr;
      }),
    );
  }

  const unsubscribeStore = store.subscribe((scene, previous) => {
    if (scene.fit !== previous.fit || scene.timeline !== previous.timeline) draw.schedule();
  });
  const unsubscribeFits = context.fits?.subscribe(() => draw.schedule()) ?? (() => {});
  const unsubscribeFrame = context.onFrame((frame) => {
    componentsPlot.setCursor(frame);
    residualPlot.setCursor(frame);
  });
  render();

  return {
    dispose() {
      draw.cancel();
      unsubscribeStore();
      unsubscribeFits();
      unsubscribeFrame();
      componentsPlot.dispose();
      residualPlot.dispose();
      root.remove();
    },
  };
}
