/**
 * The arc-length panel: the lecture's "Curve length" and "Finding u given s" on the user's own
 * curve, updated while the user drags (at most once per animation frame).
 *
 * - A table of every arc-length method of the core: length, error against a high-accuracy
 *   reference, the method's own error estimate, curve evaluations and time (µs), each with its
 *   explanation in the lecture's words.
 * - A table of the methods for u given s at a chosen distance along the curve (Newton–Raphson,
 *   bisection, Newton with subdivision, table lookups), with the reason when one fails.
 * - Plots of s = G(u) and of the speed |P′(u)| against u, with the beads at equal Δu and equal Δs
 *   marked: equal Δu are evenly spaced in u; equal Δs bunch up in u where the curve is fast.
 */
import type { ArcLengthParametrization } from '../../core/arc-length/parametrization';
import type { Curve } from '../../core/curves/curve';
import { arcLength, parameter } from '../../core/units';
import { curveOf, parametrizationOf } from '../../sim/build-curve';
import type { CurveSpec, Scene } from '../../sim/scene';
import { EQUAL_S_COLOR, EQUAL_U_COLOR } from '../../sim/arc-length/palette';
import type { AppContext, Panel } from '../context';
import { element, fillTable, frameThrottle, labelled, PANEL_LABEL } from '../dom';
import { createNumberField } from '../fields/number-field';
import { createPlot, type PlotMarker, type PlotPoint } from '../plot/plot';
import { formatValue } from '../plot/ticks';
import {
  arcLengthMethods,
  DEFAULT_METHOD_OPTIONS,
  parameterMethods,
  type MethodOptions,
} from './methods';

/** Samples of the two plots (plus every breakpoint of the curve). */
const PLOT_SAMPLES = 300;
/** The largest forward-difference table and Gauss rule the panel computes. */
const MAXIMUM_INTERVALS = 4096;
const MAXIMUM_GAUSS_POINTS = 24;
const G_COLOR = '#1f6feb';
const SPEED_COLOR = '#0c8599';
const TABLE_COLOR = '#868e96';

/** A table row for one method: its name as the row header (explanation on hover), then `cells`. */
function methodRow(
  row: { readonly id: string; readonly name: string; readonly explanation: string },
  ...cells: HTMLElement[]
): HTMLTableRowElement {
  const tr = element('tr');
  tr.dataset.method = row.id;
  tr.title = row.explanation;
  const name = element('th', { text: row.name });
  name.setAttribute('scope', 'row');
  tr.append(name, ...cells);
  return tr;
}

/** The curve the panel measures: the selected one, else the first with at least two points. */
function measuredCurve(scene: Scene, context: AppContext): CurveSpec | null {
  const selected = context.getSelection().curveId;
  return (
    scene.curves.find((c) => c.id === selected && c.points.length >= 2) ??
    scene.curves.find((c) => c.points.length >= 2) ??
    null
  );
}

const speedAt = (curve: Curve, u: number): number => {
  const d = curve.firstDerivative(u);
  return Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
};

export function mountArcLengthPanel(container: HTMLElement, context: AppContext): Panel {
  const store = context.store;
  let options: MethodOptions = DEFAULT_METHOD_OPTIONS;
  let queryFraction = 0.5;

  const root = element('section', { className: 'ml-panel ml-arc-length-panel' });
  root.setAttribute('aria-label', 'Arc length: methods and plots');
  const heading = element('p', { className: 'ml-note' });
  const empty = element('p', {
    text: 'Draw a curve with at least two points to measure its length.',
  });

  const settings = element('div', { className: 'ml-row' });
  const intervalsField = createNumberField({
    label: 'forward-difference steps',
    field: 'intervals',
    min: 1,
    max: MAXIMUM_INTERVALS,
    integer: true,
    apply: (value) => {
      options = { ...options, intervals: value };
      draw.schedule();
    },
  });
  const gaussField = createNumberField({
    label: 'Gauss points',
    field: 'gauss-points',
    min: 2,
    max: MAXIMUM_GAUSS_POINTS,
    integer: true,
    apply: (value) => {
      options = { ...options, gaussPoints: value };
      draw.schedule();
    },
  });
  settings.append(intervalsField.element, gaussField.element);

  const methodTable = element('table');
  methodTable.setAttribute('aria-label', 'Arc-length methods');
  const methodHead = element('thead');
  fillTable(
    methodHead,
    [['method', 'length', 'error', 'estimate', 'evaluations', 'time (µs)']],
    true,
  );
  const methodBody = element('tbody');
  const methodCaption = element('caption', { className: 'ml-note' });
  methodTable.append(methodCaption, methodHead, methodBody);
  const explanations = element('ul', { className: 'ml-note' });

  const queryRow = element('div', { className: 'ml-row' });
  const querySlider = element('input');
  querySlider.type = 'range';
  querySlider.min = '0';
  querySlider.max = '1';
  querySlider.step = '0.01';
  querySlider.value = String(queryFraction);
  querySlider.dataset.field = 'query';
  const queryLabel = element('span');
  querySlider.addEventListener('input', () => {
    queryFraction = Number(querySlider.value);
    draw.schedule();
  });
  queryRow.append(labelled('u given s at', querySlider, PANEL_LABEL), queryLabel);
  const rootTable = element('table');
  rootTable.setAttribute('aria-label', 'Methods for u given s');
  const rootHead = element('thead');
  fillTable(rootHead, [['method', 'u', 'error', 'iterations', 'evaluations', 'time (µs)']], true);
  const rootBody = element('tbody');
  rootTable.append(rootHead, rootBody);
  const rootNotes = element('ul', { className: 'ml-note' });

  const plotHost = element('div');
  const lengthPlot = createPlot(plotHost, {
    title: 'Arc length s = G(u)',
    x: { label: 'u', min: 0, max: 1 },
    y: { label: 's', unit: 'scene units', min: 0 },
    height: 190,
  });
  const speedPlot = createPlot(plotHost, {
    title: 'Speed |P′(u)| = ds/du',
    x: { label: 'u', min: 0, max: 1 },
    y: { label: '|P′(u)|', unit: 'units / u', min: 0 },
    height: 170,
  });
  const beadNote = element('p', {
    text:
      'Orange: beads at equal Δu. Blue: beads at equal Δs. Equal steps of u are not equal steps ' +
      'of arc length: the blue beads crowd in u where the speed is high.',
    className: 'ml-note',
  });

  const tables = element('div');
  const methodWrap = element('div', { className: 'ml-table-wrap' });
  methodWrap.append(methodTable);
  const rootWrap = element('div', { className: 'ml-table-wrap' });
  rootWrap.append(rootTable);
  tables.append(
    element('h3', { text: 'Curve length' }),
    settings,
    methodWrap,
    explanations,
    element('h3', { text: 'Finding u given s' }),
    queryRow,
    rootWrap,
    rootNotes,
  );
  root.append(heading, empty, plotHost, beadNote, tables);
  container.append(root);

  const draw = frameThrottle(() => render());
  // Measuring every method costs a few milliseconds: a hidden panel (another tab) waits until it
  // is shown again.
  let stale = false;
  const visibility = new IntersectionObserver((entries) => {
    if (stale && entries.some((e) => e.isIntersecting)) draw.schedule();
  });
  visibility.observe(root);

  function render(): void {
    if (root.isConnected && root.offsetParent === null && root.getClientRects().length === 0) {
      stale = true;
      return;
    }
    stale = false;
    const scene = store.scene;
    const spec = measuredCurve(scene, context);
    empty.hidden = spec !== null;
    plotHost.hidden = beadNote.hidden = tables.hidden = spec === null;
    intervalsField.show(options.intervals);
    gaussField.show(options.gaussPoints);
    if (!spec) {
      heading.textContent = '';
      return;
    }
    let curve: Curve;
    let parametrization: ArcLengthParametrization;
    try {
      curve = curveOf(spec);
      parametrization = parametrizationOf(spec);
    } catch (error) {
      heading.textContent = `This curve cannot be measured: ${String(error)}`;
      return;
    }
    const fallback = (curve as { fallback?: string | null }).fallback;
    heading.textContent =
      `${spec.name} (${curve.kind}), ${spec.points.length} points` +
      (fallback ? ` — ${fallback}` : '');
    renderMethods(curve, spec, parametrization);
    renderRoots(curve, parametrization);
    renderPlots(curve, parametrization, scene);
  }

  function renderMethods(curve: Curve, spec: CurveSpec, parametrization: ArcLengthParametrization) {
    const { rows, reference } = arcLengthMethods(curve, spec, parametrization, options);
    methodCaption.textContent = `Reference length ${reference.toPrecision(15)} (adaptive Gauss, 10 points, tolerance 1e-15).`;
    const dash = '—';
    methodBody.replaceChildren(
      ...rows.map((row) =>
        methodRow(
          row,
          element('td', { text: row.value === null ? 'n/a' : row.value.toPrecision(10) }),
          element('td', { text: row.error === null ? dash : formatValue(row.error, 2) }),
          element('td', {
            text: row.errorEstimate === null ? dash : formatValue(row.errorEstimate, 2),
          }),
          element('td', { text: row.evaluations === null ? dash : String(row.evaluations) }),
          element('td', {
            text: row.microseconds === null ? dash : formatValue(row.microseconds, 3),
          }),
        ),
      ),
    );
    explanations.replaceChildren(
      ...rows.map((row) => {
        const item = element('li');
        item.append(
          element('strong', { text: `${row.name}: ` }),
          document.createTextNode(row.explanation),
        );
        if (row.note) item.append(document.createTextNode(` (${row.note})`));
        return item;
      }),
    );
  }

  function renderRoots(curve: Curve, parametrization: ArcLengthParametrization) {
    const s = queryFraction * parametrization.length;
    queryLabel.textContent = `s = ${formatValue(s)} (${Math.round(queryFraction * 100)} % of L)`;
    const { rows } = parameterMethods(curve, parametrization, s, options);
    const dash = '—';
    rootBody.replaceChildren(
      ...rows.map((row) =>
        methodRow(
          row,
          element('td', { text: row.u === null ? `fails: ${row.note}` : row.u.toPrecision(12) }),
          element('td', { text: row.error === null ? dash : formatValue(row.error, 2) }),
          element('td', { text: row.iterations === null ? dash : String(row.iterations) }),
          element('td', { text: String(row.evaluations) }),
          element('td', { text: formatValue(row.microseconds, 3) }),
        ),
      ),
    );
    rootNotes.replaceChildren(
      ...rows.map((row) => {
        const item = element('li');
        item.append(
          element('strong', { text: `${row.name}: ` }),
          document.createTextNode(row.explanation),
        );
        if (row.note && row.u !== null) item.append(document.createTextNode(` (${row.note})`));
        return item;
      }),
    );
  }

  function renderPlots(curve: Curve, parametrization: ArcLengthParametrization, scene: Scene) {
    const us: number[] = [];
    for (let i = 0; i <= PLOT_SAMPLES; i++) us.push(i / PLOT_SAMPLES);
    us.push(...curve.breakpoints);
    us.sort((a, b) => a - b);
    const g: PlotPoint[] = us.map((u) => [u, parametrization.arcLengthAt(parameter(u))]);
    const speed: PlotPoint[] = us.map((u) => [u, speedAt(curve, u)]);
    // The forward-difference table itself: its polyline is what the lookups interpolate.
    const steps = Math.min(options.intervals, 512);
    const table: PlotPoint[] = [];
    let sum = 0;
    let previous = curve.point(0);
    table.push([0, 0]);
    for (let i = 1; i <= steps; i++) {
      const p = curve.point(i / steps);
      sum += Math.sqrt(
        (p[0] - previous[0]) ** 2 + (p[1] - previous[1]) ** 2 + (p[2] - previous[2]) ** 2,
      );
      table.push([i / steps, sum]);
      previous = p;
    }
    const { count, equalU, equalS } = scene.view.beads;
    const beadCount = Math.max(count, 2);
    const L = parametrization.length;
    const uBeads: number[] = [];
    const sBeads: number[] = [];
    for (let i = 0; i < beadCount; i++) {
      const fraction = i / (beadCount - 1);
      uBeads.push(fraction);
      sBeads.push(parametrization.parameterAtArcLength(arcLength(fraction * L)));
    }
    const markersOn = (value: (u: number) => number): PlotMarker[] => [
      ...(equalU
        ? uBeads.map((u): PlotMarker => ({ x: u, y: value(u), color: EQUAL_U_COLOR, size: 3.5 }))
        : []),
      ...(equalS
        ? sBeads.map((u): PlotMarker => ({
            x: u,
            y: value(u),
            color: EQUAL_S_COLOR,
            size: 3,
            shape: 'diamond',
          }))
        : []),
    ];
    lengthPlot.setSeries([
      { id: 'g', label: 'G(u)', color: G_COLOR, points: g },
      {
        id: 'table',
        label: `forward-difference table (${steps} steps)`,
        color: TABLE_COLOR,
        points: table,
        width: 1,
        dash: [4, 3],
      },
    ]);
    lengthPlot.setMarkers(markersOn((u) => parametrization.arcLengthAt(parameter(u))));
    speedPlot.setSeries([{ id: 'speed', label: '|P′(u)|', color: SPEED_COLOR, points: speed }]);
    speedPlot.setMarkers(markersOn((u) => speedAt(curve, u)));
  }

  const unsubscribeStore = store.subscribe((scene, previous) => {
    if (scene.curves !== previous.curves || scene.view.beads !== previous.view.beads) {
      draw.schedule();
    }
  });
  const unsubscribeSelection = context.onSelection(() => draw.schedule());
  render();

  return {
    dispose() {
      draw.cancel();
      visibility.disconnect();
      unsubscribeStore();
      unsubscribeSelection();
      lengthPlot.dispose();
      speedPlot.dispose();
      root.remove();
    },
  };
}
