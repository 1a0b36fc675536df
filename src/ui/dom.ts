/**
 * The one DOM kit of every panel, bar and plot: elements, text, buttons, labelled controls,
 * selects, checkboxes, tables, and a once-per-frame scheduler. Text always goes in through
 * `textContent` or text nodes, never `innerHTML`, so a scene title or note from a link is shown,
 * not run. Styles are CSS classes of src/styles (app.css for the app's frame, panels.css for the
 * panels and plots); nothing here writes a style attribute or a `<style>` element.
 */
import '../styles/panels.css';

type Child = Node | string | null | undefined | false;

export interface ElementOptions {
  readonly className?: string;
  readonly text?: string;
  readonly attributes?: Readonly<Record<string, string>>;
  /** `data-*` attributes, e.g. `{ field: 'gauss-points' }` for `data-field`. */
  readonly data?: Readonly<Record<string, string>>;
  readonly children?: readonly Child[];
}

export function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  options: ElementOptions = {},
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (options.className) node.className = options.className;
  if (options.text !== undefined) node.textContent = options.text;
  for (const [name, value] of Object.entries(options.attributes ?? {})) {
    node.setAttribute(name, value);
  }
  for (const [name, value] of Object.entries(options.data ?? {})) node.dataset[name] = value;
  for (const child of options.children ?? []) {
    if (child === null || child === undefined || child === false) continue;
    node.append(child);
  }
  return node;
}

/** A text node (for mixing text and elements in one parent). */
export const text = (content: string): Text => document.createTextNode(content);

export interface ButtonOptions {
  /** Default 'button' (the app's button style); '' for the panels' plain buttons. */
  readonly className?: string;
  /** The accessible name: default the title; null keeps the visible label as the name. */
  readonly ariaLabel?: string | null;
}

/** A button with a visible label and a tooltip (naming its shortcut where it has one). */
export function button(
  label: string,
  title: string,
  onClick: (event: MouseEvent) => void,
  options: ButtonOptions = {},
): HTMLButtonElement {
  const node = element('button', {
    className: options.className ?? 'button',
    text: label,
    attributes: { type: 'button' },
  });
  if (title !== '') node.title = title;
  const name = options.ariaLabel === undefined ? title : options.ariaLabel;
  if (name !== null && name !== '') node.setAttribute('aria-label', name);
  node.addEventListener('click', onClick);
  return node;
}

/** The panels' buttons: plain style, the visible label as the accessible name. */
export const PANEL_BUTTON: ButtonOptions = { className: '', ariaLabel: null };

export interface LabelOptions {
  /** The control's id (the label points at it with `for`). */
  readonly id?: string;
  /** Default 'field' (the app's bars); the panels pass 'ml-label'. */
  readonly className?: string;
}

/** A `<label>` holding its text and the control, so the control has an accessible name. */
export function labelled(
  labelText: string,
  control: HTMLElement,
  options: LabelOptions = {},
): HTMLLabelElement {
  const className = options.className ?? 'field';
  const label = element('label', { className });
  if (options.id !== undefined) {
    control.id = options.id;
    label.htmlFor = options.id;
  }
  label.append(element('span', { className: `${className}__label`, text: labelText }), control);
  return label;
}

/** The panels' labels. */
export const PANEL_LABEL: LabelOptions = { className: 'ml-label' };

export function select<T extends string>(
  options: readonly { readonly value: T; readonly label: string }[],
  onChange: (value: T) => void,
  className = 'select',
): HTMLSelectElement {
  const node = element('select', { className });
  for (const option of options) {
    node.append(element('option', { text: option.label, attributes: { value: option.value } }));
  }
  node.addEventListener('change', () => onChange(node.value as T));
  return node;
}

export function checkbox(onChange: (checked: boolean) => void): HTMLInputElement {
  const input = element('input', { attributes: { type: 'checkbox' } });
  input.addEventListener('change', () => onChange(input.checked));
  return input;
}

/** Set an input's value only when it is not being edited (keeps the caret while typing). */
export function setInputValue(input: HTMLInputElement, value: string): void {
  if (document.activeElement !== input && input.value !== value) input.value = value;
}

/** Replace a table section with rows of cells (text only); the first cell is the row header. */
export function fillTable(
  body: HTMLTableSectionElement,
  rows: readonly (readonly string[])[],
  header = false,
): void {
  body.replaceChildren(
    ...rows.map((cells) =>
      element('tr', {
        children: cells.map((content, i) =>
          element(header || i === 0 ? 'th' : 'td', {
            text: content,
            attributes: !header && i === 0 ? { scope: 'row' } : {},
          }),
        ),
      }),
    ),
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

/** True when keyboard input is going into a text field (shortcuts must not fire then). */
export function isTyping(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  if (target instanceof HTMLInputElement) {
    return !['checkbox', 'radio', 'button', 'submit', 'reset'].includes(target.type);
  }
  return false;
}
