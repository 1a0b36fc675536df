/**
 * The DOM of "Copy as CSS" (the rules and errors are css-export.ts): two buttons, the copied text
 * in a read-only field that stays visible (the fallback when the clipboard is refused: it is
 * selected, ready for Ctrl+C), and the error of that text.
 */
import type { DistanceTime } from '../../core/speed/distance-time';
import { button, element, labelled, PANEL_BUTTON, PANEL_LABEL, select } from '../dom';
import {
  cubicBezierExport,
  LINEAR_TOLERANCES,
  linearExport,
  type CssExport,
  type LinearTolerance,
} from './css-export';

export interface CssCopy {
  readonly element: HTMLElement;
  /** Forget the last copy (the function changed). */
  reset(): void;
}

export function createCssCopy(
  currentEase: () => DistanceTime | null,
  notify: (message: string, kind?: 'info' | 'error') => void,
): CssCopy {
  let tolerance: LinearTolerance = 1e-3;
  const output = element('textarea', {
    className: 'css-copy__text',
    attributes: { readonly: '', rows: '2', spellcheck: 'false', 'aria-label': 'CSS easing text' },
    data: { field: 'css-copy' },
  });
  const summary = element('p', {
    className: 'ml-note',
    attributes: { 'aria-live': 'polite' },
    data: { test: 'css-copy-error' },
  });
  const result = element('div', { children: [output, summary] });
  result.hidden = true;

  const copy = (make: (ease: DistanceTime) => CssExport): void => {
    const ease = currentEase();
    if (ease === null) return;
    const exported = make(ease);
    output.value = exported.text;
    summary.textContent = exported.summary;
    result.hidden = false;
    const fallback = (): void => {
      output.focus();
      output.select();
      notify('Could not copy: the text is selected, press Ctrl+C (⌘C) to copy it', 'error');
    };
    if (!navigator.clipboard) return fallback();
    navigator.clipboard
      .writeText(exported.text)
      .then(() =>
        notify(`Copied ${exported.text.length > 60 ? 'the linear() easing' : exported.text}`),
      )
      .catch(fallback);
  };

  const tolerances = select(
    LINEAR_TOLERANCES.map((value) => ({
      value: String(value),
      label: `${value * 100} % of the path`,
    })),
    (value) => {
      tolerance = Number(value) as LinearTolerance;
    },
    '',
  );
  tolerances.value = String(tolerance);
  const root = element('div', {
    className: 'css-copy',
    children: [
      element('h3', { text: 'Copy as CSS' }),
      element('div', {
        className: 'ml-row',
        children: [
          button(
            'Copy as cubic-bezier()',
            'The nearest CSS cubic-bezier() to this distance–time function (least squares)',
            () => copy(cubicBezierExport),
            PANEL_BUTTON,
          ),
          button(
            'Copy as linear()',
            'A CSS linear() easing with enough stops for the error chosen',
            () => copy((ease) => linearExport(ease, tolerance)),
            PANEL_BUTTON,
          ),
          labelled('linear() error at most', tolerances, PANEL_LABEL),
        ],
      }),
      result,
    ],
  });
  return {
    element: root,
    reset() {
      result.hidden = true;
      output.value = '';
      summary.textContent = '';
    },
  };
}
