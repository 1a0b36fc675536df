/**
 * The Capture panel: the lecture's "Smoothing paths" on a capture — generated (seeded, so the
 * link reproduces it), imported from a CSV (pasted, dropped or chosen; bad rows listed with their
 * line and problem, the rest kept) or recorded with the pointer on the work plane. Two or more
 * smoothers side by side, each in its colour, their readouts in a table, their frequency
 * response in a plot, and "use as path" to make one's output a curve the object follows. The
 * 3D view draws the raw samples and each smoothed path (scene/capture/capture-layer.ts).
 * The numbers come from the view model (model.ts); this file only draws them and sends edits.
 */
import type { SmootherSpec } from '../../core/smoothing/smoother';
import {
  addSmoother,
  importCsv,
  removeSmoother,
  setGenerator,
  setSmoother,
  SMOOTHER_DEFAULTS,
  useSmoothedAsPath,
  withCapture,
} from '../../sim/capture/edits';
import { DEFAULT_CAPTURE } from '../../sim/capture/edits';
import { sceneToJsonText } from '../../sim/sharing/codec';
import type { AppContext, Panel } from '../context';
import { button, element, fillTable, PANEL_BUTTON, select } from '../dom';
import { createNumberField, type NumberField } from '../fields/number-field';
import { createPlot } from '../plot/plot';
import {
  captureView,
  METHOD_NAMES,
  parameterFields,
  READOUT_HEADERS,
  withParameter,
  type CaptureView,
} from './model';
import { pointerTool } from './pointer-tool';

type GeneratorKey = 'seed' | 'noiseSigma' | 'rate' | 'duration';

function generatorFields(context: AppContext): {
  element: HTMLElement;
  show(view: CaptureView): void;
} {
  const row = element('div', { className: 'ml-row' });
  const specs: readonly [GeneratorKey, string, number, number, boolean][] = [
    ['seed', 'seed', 0, 2 ** 32 - 1, true],
    ['noiseSigma', 'noise σ', 0, 10, false],
    ['rate', 'rate (Hz)', 1, 1000, false],
    ['duration', 'duration (s)', 0.1, 60, false],
  ];
  const fields = specs.map(([key, label, min, max, integer]) => {
    const field = createNumberField({
      label,
      field: `capture-${key}`,
      min,
      max,
      integer,
      apply: (value) => context.store.update((scene) => setGenerator(scene, { [key]: value })),
    });
    row.append(field.element);
    return [key, field] as const;
  });
  return {
    element: row,
    show(view) {
      const source = view.capture.source;
      row.hidden = source.kind !== 'generator';
      if (source.kind !== 'generator') return;
      for (const [key, field] of fields) field.show(source.generator[key]);
    },
  };
}

function importControls(context: AppContext, problems: HTMLElement): HTMLElement {
  const box = element('div', { className: 'ml-stack' });
  const text = element('textarea', {
    attributes: {
      rows: '3',
      'aria-label': 'CSV text: t, x, y, z per line',
      placeholder: 't,x,y,z',
    },
    data: { field: 'capture-csv' },
  });
  const load = (csv: string, name: string): void => {
    const outcome = importCsv(context.store.scene, csv, name);
    const lines = outcome.problems.map((p) => `line ${p.line}: ${p.message}`);
    problems.replaceChildren(...lines.map((line) => element('li', { text: line })));
    problems.hidden = lines.length === 0;
    if (outcome.scene === null) {
      context.notify(outcome.message ?? 'Nothing could be imported.', 'error');
      return;
    }
    const result = context.store.commit(outcome.scene);
    if (!result.ok) return;
    const dropped = outcome.problems.length;
    context.notify(
      `Imported ${outcome.kept} samples from ${name}` +
        (dropped > 0 ? `; ${dropped} bad row${dropped === 1 ? '' : 's'} left out (listed).` : '.'),
    );
  };
  const file = element('input', {
    attributes: { type: 'file', accept: '.csv,text/csv,text/plain', 'aria-label': 'CSV file' },
    data: { field: 'capture-file' },
  });
  file.addEventListener('change', () => {
    const chosen = file.files?.[0];
    if (chosen) void chosen.text().then((csv) => load(csv, chosen.name));
  });
  text.addEventListener('dragover', (event) => event.preventDefault());
  text.addEventListener('drop', (event) => {
    const dropped = event.dataTransfer?.files[0];
    if (!dropped) return;
    event.preventDefault();
    void dropped.text().then((csv) => load(csv, dropped.name));
  });
  const row = element('div', { className: 'ml-row' });
  row.append(
    button('Import pasted CSV', '', () => load(text.value, 'pasted CSV'), PANEL_BUTTON),
    file,
  );
  box.append(text, row);
  return box;
}

function smootherEditor(context: AppContext, id: string, spec: SmootherSpec): HTMLElement {
  const row = element('div', { className: 'ml-row', data: { smoother: id } });
  const change = (next: SmootherSpec) =>
    context.store.update((scene) => setSmoother(scene, id, next));
  const method = select(
    Object.entries(METHOD_NAMES).map(([value, label]) => ({
      value: value as SmootherSpec['method'],
      label,
    })),
    (value) => change(SMOOTHER_DEFAULTS[value]),
  );
  method.value = spec.method;
  method.setAttribute('aria-label', 'method');
  row.append(method);
  const fields: NumberField[] = parameterFields(spec).map((p) => {
    const field = createNumberField({
      label: p.label,
      field: `smoother-${p.key}`,
      min: p.min,
      max: p.max,
      integer: p.integer,
      apply: (value) => change(withParameter(spec, p.key, value)),
    });
    field.show(p.value);
    return field;
  });
  row.append(...fields.map((f) => f.element));
  row.append(
    button(
      'Use as path',
      'The smoothed path as a curve the object follows',
      () => {
        const result = useSmoothedAsPath(context.store.scene, id, context.getSelection().objectId);
        if (result === null) context.notify('This smoother has no output to use.', 'error');
        else if (context.store.commit(result.scene).ok) {
          context.notify(`The object now follows the smoothed path (${result.curveId}).`);
        }
      },
      PANEL_BUTTON,
    ),
    button(
      'Remove',
      '',
      () => context.store.update((scene) => removeSmoother(scene, id)),
      PANEL_BUTTON,
    ),
  );
  return row;
}

function downloadScene(context: AppContext): void {
  const blob = new Blob([sceneToJsonText(context.store.scene)], { type: 'application/json' });
  const link = element('a', { attributes: { download: 'motion-lab-scene.json' } });
  link.href = URL.createObjectURL(blob);
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}

export function mountCapturePanel(container: HTMLElement, context: AppContext): Panel {
  const store = context.store;
  const root = element('section', { className: 'ml-panel ml-capture-panel' });
  root.setAttribute('aria-label', 'Captured motion and smoothing');
  const summary = element('p', { className: 'ml-note', data: { role: 'capture-summary' } });
  const problems = element('ul', { className: 'ml-error', data: { role: 'csv-problems' } });
  problems.setAttribute('aria-label', 'Rows left out of the import');
  problems.hidden = true;
  const linkNote = element('p', { className: 'ml-warning', data: { role: 'capture-link' } });
  const download = button(
    'Download scene file',
    'The scene as a JSON file',
    () => downloadScene(context),
    PANEL_BUTTON,
  );
  const generator = generatorFields(context);
  const sourceRow = element('div', { className: 'ml-row' });
  const record = button(
    'Record with the pointer',
    'Press and drag on the work plane',
    () => pointerTool.set(pointerTool.mode === 'record' ? 'none' : 'record'),
    PANEL_BUTTON,
  );
  sourceRow.append(
    button(
      'Generated capture',
      'The seeded noisy capture',
      () =>
        store.update((scene) =>
          setGenerator(withCapture(scene, scene.capture ?? DEFAULT_CAPTURE), {}),
        ),
      PANEL_BUTTON,
    ),
    record,
  );
  const smoothers = element('div', { className: 'ml-stack', data: { role: 'smoothers' } });
  const addMethod = select(
    Object.entries(METHOD_NAMES).map(([value, label]) => ({
      value: value as SmootherSpec['method'],
      label,
    })),
    () => undefined,
  );
  addMethod.setAttribute('aria-label', 'smoother to add');
  const addRow = element('div', { className: 'ml-row' });
  addRow.append(
    addMethod,
    button(
      'Add smoother',
      '',
      () =>
        store.update((scene) =>
          addSmoother(scene, SMOOTHER_DEFAULTS[addMethod.value as SmootherSpec['method']]),
        ),
      PANEL_BUTTON,
    ),
  );
  const table = element('table', { data: { role: 'smoother-readouts' } });
  table.setAttribute('aria-label', 'Smoother readouts');
  const head = element('thead');
  fillTable(head, [READOUT_HEADERS], true);
  const body = element('tbody');
  table.append(head, body);
  const plotHost = element('div');
  const plot = createPlot(plotHost, {
    title: 'Frequency response |H(f)|',
    x: { label: 'f', unit: 'cycles / sample', min: 0, max: 0.5 },
    y: { label: '|H|' },
    height: 160,
  });
  root.append(
    element('p', {
      className: 'ml-note',
      text: 'Smooth a noisy capture: compare filters by their error, lag and response.',
    }),
    sourceRow,
    generator.element,
    importControls(context, problems),
    problems,
    summary,
    linkNote,
    download,
    smoothers,
    addRow,
    element('div', { className: 'ml-scroll', children: [table] }),
    plotHost,
  );
  container.append(root);

  let shown: CaptureView['capture'] | null = null;
  const render = (): void => {
    const view = captureView(store.scene);
    record.setAttribute('aria-pressed', String(pointerTool.mode === 'record'));
    if (view.capture === shown) return;
    shown = view.capture;
    summary.textContent = view.summary;
    linkNote.textContent = view.linkMessage ?? '';
    download.hidden = view.linkMessage === null;
    generator.show(view);
    smoothers.replaceChildren(...view.rows.map((row) => smootherEditor(context, row.id, row.spec)));
    fillTable(
      body,
      view.rows.map((row) => [row.label, ...row.cells]),
    );
    view.rows.forEach((row, i) => {
      const swatch = element('span', { className: 'ml-swatch' });
      swatch.style.setProperty('--swatch', row.color);
      body.rows[i]?.cells[0]?.prepend(swatch);
      if (row.message) body.rows[i]?.cells[1]?.append(` (${row.message})`);
    });
    plot.setSeries(
      view.rows.map((row) => ({
        id: row.id,
        label: row.label,
        color: row.color,
        points: row.response,
      })),
    );
  };
  render();
  const unsubscribe = store.subscribe(render);
  const unTool = pointerTool.onChange(render);
  return {
    dispose() {
      unsubscribe();
      unTool();
      if (pointerTool.mode === 'record') pointerTool.set('none');
      plot.dispose();
      root.remove();
    },
  };
}
