/**
 * Small DOM helpers shared by the panels around the plots: elements with text (never HTML, so
 * names and notes from a link cannot inject markup), labelled inputs, buttons, tables, and one
 * style sheet for the panels' layout.
 */

const STYLE_ID = 'ml-panel-style';
const STYLE = `
.ml-panel { font: 0.85rem/1.4 system-ui, sans-serif; display: flex; flex-direction: column;
  gap: 0.5rem; min-width: 0; }
.ml-panel h3 { font-size: 0.9rem; margin: 0.4rem 0 0; }
.ml-panel .ml-row { display: flex; flex-wrap: wrap; gap: 0.35rem 0.6rem; align-items: center; }
.ml-panel button { font: inherit; padding: 0.15rem 0.5rem; cursor: pointer; }
.ml-panel button[aria-pressed='true'] { font-weight: 600; outline: 2px solid #1f6feb; }
.ml-panel input[type='number'] { width: 5.5em; font: inherit; }
.ml-panel input[type='text'] { font: inherit; min-width: 14em; flex: 1; }
.ml-panel label { display: inline-flex; gap: 0.3rem; align-items: center; }
.ml-panel .ml-note { color: #666; font-size: 0.78rem; margin: 0; }
.ml-panel .ml-warning { border-left: 4px solid #d9480f; background: rgba(217, 72, 15, 0.08);
  padding: 0.35rem 0.5rem; margin: 0; }
.ml-panel .ml-warning:empty { display: none; }
.ml-panel .ml-error { border-left: 4px solid #c92a2a; background: rgba(201, 42, 42, 0.08);
  padding: 0.35rem 0.5rem; margin: 0; }
.ml-panel .ml-error:empty { display: none; }
.ml-panel table { border-collapse: collapse; font-variant-numeric: tabular-nums; width: 100%;
  font-size: 0.78rem; }
.ml-panel .ml-table-wrap { overflow-x: auto; max-width: 100%; }
.ml-panel td input[type='number'] { width: 4.6em; }
.ml-panel th, .ml-panel td { padding: 0.15rem 0.35rem; text-align: right;
  border-bottom: 1px solid rgba(128, 128, 128, 0.25); }
.ml-panel th:first-child, .ml-panel td:first-child { text-align: left; }
.ml-panel .ml-scroll { max-height: 16rem; overflow: auto; max-width: 100%; }
.ml-panel caption { caption-side: bottom; text-align: left; padding-top: 0.2rem; }
`;

export function ensurePanelStyle(): void {
  if (document.getElementById(STYLE_ID)) return;
  const style = document.createElement('style');
  style.id = STYLE_ID;
  style.textContent = STYLE;
  document.head.append(style);
}

/** An element with text content and optional class. */
export function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  text = '',
  className = '',
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (text !== '') node.textContent = text;
  if (className !== '') node.className = className;
  return node;
}

export function button(text: string, onClick: () => void, title = ''): HTMLButtonElement {
  const node = element('button', text);
  node.type = 'button';
  if (title !== '') node.title = title;
  node.addEventListener('click', onClick);
  return node;
}

/** A `<label>` holding its text and the input, so the input has an accessible name. */
export function labelled(text: string, input: HTMLElement): HTMLLabelElement {
  const label = element('label');
  label.append(document.createTextNode(text), input);
  return label;
}

export function numberInput(
  step: number,
  onChange: (value: number) => void,
  limits: { min?: number; max?: number } = {},
): HTMLInputElement {
  const input = element('input');
  input.type = 'number';
  input.step = String(step);
  if (limits.min !== undefined) input.min = String(limits.min);
  if (limits.max !== undefined) input.max = String(limits.max);
  input.addEventListener('change', () => {
    const value = Number(input.value);
    if (input.value.trim() !== '' && Number.isFinite(value)) onChange(value);
  });
  return input;
}

export function checkbox(onChange: (checked: boolean) => void): HTMLInputElement {
  const input = element('input');
  input.type = 'checkbox';
  input.addEventListener('change', () => onChange(input.checked));
  return input;
}

/** Set an input's value only when it is not being edited (keeps the caret while typing). */
export function setInputValue(input: HTMLInputElement, value: string): void {
  if (document.activeElement !== input && input.value !== value) input.value = value;
}

/** Replace a table body with rows of cells (text only). */
export function fillTable(
  body: HTMLTableSectionElement,
  rows: readonly (readonly string[])[],
  header = false,
): void {
  body.replaceChildren(
    ...rows.map((cells) => {
      const row = element('tr');
      cells.forEach((text, i) => {
        const cell = element(header || i === 0 ? 'th' : 'td', text);
        if (!header && i === 0) cell.setAttribute('scope', 'row');
        row.append(cell);
      });
      return row;
    }),
  );
}

/** Run `draw` at most once per animation frame, however often `schedule` is called. */
export function frameThrottle(draw: () => void): { schedule(): void; cancel(): void } {
  let pending = 0;
  return {
    schedule() {
      if (pending === 0)
        pending = requestAnimationFrame(() => {
          pending = 0;
          draw();
        });
    },
    cancel() {
      if (pending !== 0) cancelAnimationFrame(pending);
      pending = 0;
    },
  };
}
