/**
 * A small helper for building the DOM: elements, attributes and text only. Text always goes in
 * through `textContent`, never `innerHTML`, so a scene title from a link is shown, not run.
 */
type Child = Node | string | null | undefined | false;

export interface ElementOptions {
  readonly className?: string;
  readonly text?: string;
  readonly attributes?: Readonly<Record<string, string>>;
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
  for (const child of options.children ?? []) {
    if (child === null || child === undefined || child === false) continue;
    node.append(child);
  }
  return node;
}

/** A button with a visible label, an accessible name and a tooltip naming its shortcut. */
export function button(
  label: string,
  title: string,
  onClick: (event: MouseEvent) => void,
  options: { readonly className?: string; readonly ariaLabel?: string } = {},
): HTMLButtonElement {
  const node = element('button', {
    className: options.className ?? 'button',
    text: label,
    attributes: { type: 'button', title, 'aria-label': options.ariaLabel ?? title },
  });
  node.addEventListener('click', onClick);
  return node;
}

/** A labelled form control: `<label>` text next to the control, linked by id. */
export function labelled(text: string, control: HTMLElement, id: string): HTMLLabelElement {
  control.id = id;
  const label = element('label', { className: 'field', attributes: { for: id } });
  label.append(element('span', { className: 'field__label', text }), control);
  return label;
}

export function select<T extends string>(
  options: readonly { readonly value: T; readonly label: string }[],
  onChange: (value: T) => void,
): HTMLSelectElement {
  const node = element('select', { className: 'select' });
  for (const option of options) {
    node.append(element('option', { text: option.label, attributes: { value: option.value } }));
  }
  node.addEventListener('change', () => onChange(node.value as T));
  return node;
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
