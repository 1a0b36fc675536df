/**
 * The one number field of every panel (issue 13, item 5): after a commit (Enter or leaving the
 * field) it shows the value actually in use. A clamped or rounded value replaces the text, with
 * a short message saying why; empty, NaN or words restore the value in use, with a message; an
 * edit the store's gate refuses (sim/store.ts, issue 13 item 4) shows the schema's message here,
 * at the field that caused it, and the field shows the kept value. The rules are
 * number-entry.ts (plain TypeScript, tested in Node); this is only their DOM.
 *
 * A text input (inputmode decimal), not type="number": the browser would hand over an empty
 * string for "abc" and the user would not learn why nothing happened.
 */
import { element } from '../dom';
import {
  formatFieldNumber,
  readNumberEntry,
  refusalMessage,
  type NumberLimits,
} from './number-entry';

/** What applying a value did: nothing to say, or the store's refusal (a CommitResult fits). */
export type ApplyResult =
  void | { readonly ok: true } | { readonly ok: false; readonly message: string };

export interface NumberFieldOptions extends NumberLimits {
  /** The visible label. */
  readonly label: string;
  /** The name in messages (default: the label). */
  readonly quantity?: string;
  /** `data-field`, how tests and the e2e suite find the input. */
  readonly field?: string;
  readonly id?: string;
  /** Class of the label (default 'ml-label', the panels'; 'field' in the app's bars). */
  readonly labelClass?: string;
  readonly inputClass?: string;
  /** The label is read by assistive technology but not shown (a table cell's field). */
  readonly hiddenLabel?: boolean;
  readonly digits?: number;
  readonly apply: (value: number) => ApplyResult;
}

export interface NumberField {
  /** The label (text and input) and the message under them. */
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  readonly message: HTMLElement;
  /** Show the value in use (null: empty). Ignored while the user is typing in the field. */
  show(value: number | null): void;
  setLimits(limits: NumberLimits): void;
  setDisabled(disabled: boolean): void;
  setPlaceholder(text: string): void;
  /** Show a message at the field (e.g. a refusal found after the commit). */
  say(text: string, kind: 'clamped' | 'invalid' | 'refused'): void;
  clearMessage(): void;
}

let fieldCount = 0;

export function createNumberField(options: NumberFieldOptions): NumberField {
  const quantity = options.quantity ?? options.label;
  const id = options.id ?? `number-field-${++fieldCount}`;
  let limits: NumberLimits = options;
  let inUse: number | null = null;
  let typing = false;

  const input = element('input', {
    className: options.inputClass ?? 'number-field__input',
    attributes: {
      type: 'text',
      inputmode: 'decimal',
      autocomplete: 'off',
      spellcheck: 'false',
      id,
      'aria-describedby': `${id}-message`,
    },
    data: options.field ? { field: options.field } : {},
  });
  const message = element('span', {
    className: 'number-field__message',
    attributes: { id: `${id}-message`, role: 'status', 'aria-live': 'polite' },
  });
  const labelClass = options.labelClass ?? 'ml-label';
  const label = element('label', {
    className: labelClass,
    attributes: { for: id },
    children: [
      element('span', {
        className: options.hiddenLabel ? 'ml-visually-hidden' : `${labelClass}__label`,
        text: options.label,
      }),
      input,
    ],
  });
  const root = element('span', { className: 'number-field', children: [label, message] });

  const write = (value: number | null): void => {
    input.value = value === null ? '' : formatFieldNumber(value, options.digits);
  };
  const say = (text: string, kind: 'clamped' | 'invalid' | 'refused'): void => {
    message.textContent = text;
    message.dataset.kind = kind;
    if (kind === 'clamped') input.removeAttribute('aria-invalid');
    else input.setAttribute('aria-invalid', 'true');
  };
  const clearMessage = (): void => {
    message.textContent = '';
    delete message.dataset.kind;
    input.removeAttribute('aria-invalid');
  };

  input.addEventListener('input', () => {
    typing = true;
  });
  input.addEventListener('change', () => {
    typing = false;
    const previous = inUse;
    const entry = readNumberEntry(input.value, quantity, limits, previous);
    if (entry.kind === 'invalid') {
      write(previous);
      say(entry.message, 'invalid');
      return;
    }
    // Shown before applying, so a panel that re-renders at once shows the value in use.
    inUse = entry.value;
    write(entry.value);
    const result = options.apply(entry.value);
    if (result && !result.ok) {
      inUse = previous;
      write(previous);
      say(refusalMessage(quantity, result.message, previous), 'refused');
      return;
    }
    if (entry.message !== null) say(entry.message, 'clamped');
    else clearMessage();
  });

  return {
    element: root,
    input,
    message,
    show(value) {
      inUse = value;
      if (typing && document.activeElement === input) return;
      typing = false;
      const text = value === null ? '' : formatFieldNumber(value, options.digits);
      if (input.value !== text) input.value = text;
    },
    setLimits(next) {
      limits = { integer: options.integer, ...next };
    },
    setDisabled(disabled) {
      input.disabled = disabled;
    },
    setPlaceholder(text) {
      input.placeholder = text;
    },
    say,
    clearMessage,
  };
}
