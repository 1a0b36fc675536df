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
 *
 * What the tables and plots show is model.ts and methods.ts (plain TypeScript, tested in Node);
 * this file builds the DOM and redraws it (at most once per animation frame).
 */
import type { ArcLengthParametrization } from '../../core/arc-length/parametrization';
import type { Curve } from '../../core/curves/curve';
import { curveOf, parametrizationOf } from '../../sim/build-curve';
import type { CurveSpec, Scene } from '../../sim/scene';
import type { AppContext, Panel } from '../context';
import { element, fillTable, frameThrottle, labelled, PANEL_LABEL, text } from '../dom';
import { createNumberField } from '../fields/number-field';
import { createPlot, type Plot } from '../plot/plot';
import {
  arcLengthMethods,
  DEFAULT_METHOD_OPTIONS,
  parameterMethods,
  type MethodOptions,
} from './methods';
import {
  arcLengthPlots,
  curveHeading,
  measuredCurve,
  methodCells,
  queryText,
  rootCells,
} from './model';

/** The largest forward-difference table and Gauss rule the panel computes. */
const MAXIMUM_INTERVALS = 4096;
const MAXIMUM_GAUSS_POINTS = 24;
const G_COLOR = '#1f6feb';
const SPEED_COLOR = '#0c8599';
const TABLE_COLOR = '#868e96';

/** A table row for one method: its name as the row header (explanation on hover), then `cells`. */
function methodRow(
  row: { readonly id: string; readonly name: string; readonly explanation: string },
  cells: readonly string[],
): HTMLTableRowElement {
  return element('tr', {
    attributes: { title: row.explanation },
    data: { method: row.id },
    children: [
      element('th', { text: row.name, attributes: { scope: 'row' } }),
      ...cells.map((cell) => element('td', { text: cell })),
    ],
  });
}

/** The list under a table: each method's explanation in the lecture's words, and its note. */
function explanationItems<R extends { name: string; explanation: string; note: string }>(
  rows: readonly R[],
  withNote: (row: R) => boolean,
): HTMLLIElement[] {
  return rows.map((row) =>
    element('li', {
      children: [
        element('strong', { text: `${row.name}: ` }),
        text(row.explanation),
        withNote(row) ? text(` (${row.note})`) : null,
      ],
    }),
  );
}

function table(label: string, head: readonly string[]) {
  const headSection = element('thead');
  fillTable(headSection, [head], true);
  const body = element('tbody');
  const caption = element('caption', { className: 'ml-note' });
  const node = element('table', {
    attributes: { 'aria-label': label },
    children: [caption, headSection, body],
  });
  return { wrap: element('div', { className: 'ml-table-wrap', children: [node] }), body, caption };
}

interface PanelState {
  options: MethodOptions;
  queryFraction: number;
}

function buildPanel(state: PanelState, schedule: () => void) {
  const root = element('section', {
    className: 'ml-panel ml-arc-length-panel',
    attributes: { 'aria-label': 'Arc length: methods and plots' },
  });
  const heading = element('p', { className: 'ml-note' });
  const empty = element('p', {
    text: 'Draw a curve with at least two points to measure its length.',
  });
  const intervals = createNumberField({
    label: 'forward-difference steps',
    field: 'intervals',
    min: 1,
    max: MAXIMUM_INTERVALS,
    integer: true,
    apply: (value) => {
      state.options = { ...state.options, intervals: value };
      schedule();
    },
  });
  const gauss = createNumberField({
    label: 'Gauss points',
    field: 'gauss-points',
    min: 2,
    max: MAXIMUM_GAUSS_POINTS,
    integer: true,
    apply: (value) => {
      state.options = { ...state.options, gaussPoints: value };
      schedule();
    },
  });
  const methods = table('Arc-length methods', [
    'method',
    'length',
    'error',
    'estimate',
    'evaluations',
    'time (µs)',
  ]);
  const explanations = element('ul', { className: 'ml-note' });
  const querySlider = element('input', {
    attributes: { type: 'range', min: '0', max: '1', step: '0.01' },
    data: { field: 'query' },
  });
  querySlider.value = String(state.queryFraction);
  const queryLabel = element('span');
  querySlider.addEventListener('input', () => {
    state.queryFraction = Number(querySlider.value);
    schedule();
  });
  const roots = table('Methods for u given s', [
    'method',
    'u',
    'error',
    'iterations',
    'evaluations',
    'time (µs)',
  ]);
  roots.caption.remove();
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
  const tables = element('div', {
    children: [
      element('h3', { text: 'Curve length' }),
      element('div', { className: 'ml-row', children: [intervals.element, gauss.element] }),
      methods.wrap,
      explanations,
      element('h3', { text: 'Finding u given s' }),
      element('div', {
        className: 'ml-row',
        children: [labelled('u given s at', querySlider, PANEL_LABEL), queryLabel],
      }),
      roots.wrap,
      rootNotes,
    ],
  });
  root.append(heading, empty, plotHost, beadNote, tables);
  return {
    root,
    heading,
    empty,
    intervals,
    gauss,
    methods,
    explanations,
    queryLabel,
    roots,
    rootNotes,
    plotHost,
    lengthPlot,
    speedPlot,
    beadNote,
    tables,
  };
}

type Parts = ReturnType<typeof buildPanel>;

function renderMethods(
  parts: Parts,
  state: PanelState,
  curve: Curve,
  spec: CurveSpec,
  parametrization: ArcLengthParametrization,
): void {
  const { rows, reference } = arcLengthMethods(curve, spec, parametrization, state.options);
  parts.methods.caption.textContent = `Reference length ${reference.toPrecision(15)} (adaptive Gauss, 10 points, tolerance 1e-15).`;
  parts.methods.body.replaceChildren(...rows.map((row) => methodRow(row, methodCells(row))));
  parts.explanations.replaceChildren(...explanationItems(rows, (row) => row.note !== ''));
}

function renderRoots(
  parts: Parts,
  state: PanelState,
  curve: Curve,
  parametrization: ArcLengthParametrization,
): void {
  const s = state.queryFraction * parametrization.length;
  parts.queryLabel.textContent = queryText(state.queryFraction, parametrization.length);
  const { rows } = parameterMethods(curve, parametrization, s, state.options);
  parts.roots.body.replaceChildren(...rows.map((row) => methodRow(row, rootCells(row))));
  parts.rootNotes.replaceChildren(
    ...explanationItems(rows, (row) => row.note !== '' && row.u !== null),
  );
}

function renderPlots(
  parts: Parts,
  state: PanelState,
  curve: Curve,
  parametrization: ArcLengthParametrization,
  scene: Scene,
): void {
  const data = arcLengthPlots(curve, parametrization, scene.view.beads, state.options.intervals);
  parts.lengthPlot.setSeries([
    { id: 'g', label: 'G(u)', color: G_COLOR, points: data.length },
    {
      id: 'table',
      label: `forward-difference table (${data.tableSteps} steps)`,
      color: TABLE_COLOR,
      points: data.table,
      width: 1,
      dash: [4, 3],
    },
  ]);
  parts.lengthPlot.setMarkers(data.lengthMarkers);
  parts.speedPlot.setSeries([
    { id: 'speed', label: '|P′(u)|', color: SPEED_COLOR, points: data.speed },
  ]);
  parts.speedPlot.setMarkers(data.speedMarkers);
}

export function mountArcLengthPanel(container: HTMLElement, context: AppContext): Panel {
  const store = context.store;
  const state: PanelState = { options: DEFAULT_METHOD_OPTIONS, queryFraction: 0.5 };
  const draw = frameThrottle(() => render());
  const parts = buildPanel(state, () => draw.schedule());
  container.append(parts.root);
  const plots: Plot[] = [parts.lengthPlot, parts.speedPlot];

  // Measuring every method costs a few milliseconds: a hidden panel (another tab) waits until it
  // is shown again.
  let stale = false;
  const visibility = new IntersectionObserver((entries) => {
    if (stale && entries.some((e) => e.isIntersecting)) draw.schedule();
  });
  visibility.observe(parts.root);

  function render(): void {
    const root = parts.root;
    if (root.isConnected && root.offsetParent === null && root.getClientRects().length === 0) {
      stale = true;
      return;
    }
    stale = false;
    const scene = store.scene;
    const spec = measuredCurve(scene, context.getSelection().curveId);
    parts.empty.hidden = spec !== null;
    parts.plotHost.hidden = parts.beadNote.hidden = parts.tables.hidden = spec === null;
    parts.intervals.show(state.options.intervals);
    parts.gauss.show(state.options.gaussPoints);
    if (!spec) {
      parts.heading.textContent = '';
      return;
    }
    let curve: Curve;
    let parametrization: ArcLengthParametrization;
    try {
      curve = curveOf(spec);
      parametrization = parametrizationOf(spec);
    } catch (error) {
      parts.heading.textContent = `This curve cannot be measured: ${String(error)}`;
      return;
    }
    parts.heading.textContent = curveHeading(spec, curve);
    renderMethods(parts, state, curve, spec, parametrization);
    renderRoots(parts, state, curve, parametrization);
    renderPlots(parts, state, curve, parametrization, scene);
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
      for (const plot of plots) plot.dispose();
      parts.root.remove();
    },
  };
}
