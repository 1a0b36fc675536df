// The one number field in Chromium: after a commit it shows the value in use, with the reason
// when that is not what was typed; words restore the value in use; a refusal from the store's
// gate is shown at the field and the kept value comes back.
import { afterEach, describe, expect, it } from 'vitest';
import { createNumberField, type ApplyResult } from '../../../../src/ui/fields/number-field';

afterEach(() => document.body.replaceChildren());

function mount(apply: (value: number) => ApplyResult = () => undefined) {
  const applied: number[] = [];
  const field = createNumberField({
    label: 'Gauss points',
    field: 'gauss-points',
    min: 2,
    max: 24,
    integer: true,
    apply: (value) => {
      applied.push(value);
      return apply(value);
    },
  });
  document.body.append(field.element);
  field.show(5);
  const type = (text: string) => {
    field.input.focus();
    field.input.value = text;
    field.input.dispatchEvent(new Event('input'));
    field.input.dispatchEvent(new Event('change'));
  };
  return { field, applied, type };
}

describe('number field', () => {
  it('is a labelled text input showing the value in use', () => {
    const { field } = mount();
    expect(field.input.type).toBe('text');
    expect(field.input.labels?.[0]?.textContent).toContain('Gauss points');
    expect(field.input.value).toBe('5');
    expect(field.input.dataset.field).toBe('gauss-points');
  });

  it('100000 is replaced by 24, applied, and the message says why', () => {
    const { field, applied, type } = mount();
    type('100000');
    expect(applied).toEqual([24]);
    expect(field.input.value).toBe('24');
    expect(field.message.textContent).toBe('Gauss points: at most 24; using 24');
    expect(field.message.dataset.kind).toBe('clamped');
    expect(field.input.hasAttribute('aria-invalid')).toBe(false);
    expect(field.input.getAttribute('aria-describedby')).toBe(field.message.id);
  });

  it.each(['NaN', '', 'twelve'])('“%s” applies nothing and restores the value in use', (text) => {
    const { field, applied, type } = mount();
    type(text);
    expect(applied).toEqual([]);
    expect(field.input.value).toBe('5');
    expect(field.message.textContent).toMatch(/^Gauss points: .*; kept 5$/);
    expect(field.input.getAttribute('aria-invalid')).toBe('true');
  });

  it('a value the store refuses shows the refusal and the kept value', () => {
    const { field, applied, type } = mount((value) =>
      value > 10 ? { ok: false, message: 'must be at most 10' } : { ok: true },
    );
    type('12');
    expect(applied).toEqual([12]);
    expect(field.input.value).toBe('5');
    expect(field.message.textContent).toBe('Gauss points: refused, must be at most 10; kept 5');
    expect(field.message.dataset.kind).toBe('refused');
    type('8');
    expect(field.input.value).toBe('8');
    expect(field.message.textContent).toBe('');
    expect(field.input.hasAttribute('aria-invalid')).toBe(false);
  });

  it('does not overwrite what the user is typing, and shows the value in use after the commit', () => {
    const { field } = mount();
    field.input.focus();
    field.input.value = '1';
    field.input.dispatchEvent(new Event('input'));
    field.show(7);
    expect(field.input.value).toBe('1');
    field.input.dispatchEvent(new Event('change'));
    field.show(9);
    expect(field.input.value).toBe('9');
  });

  it('limits can change (t₁ bounded by t₂) and name their reason', () => {
    const { field, type } = mount();
    field.setLimits({ min: 0, max: 18, maxReason: 't₂' });
    type('20');
    expect(field.input.value).toBe('18');
    expect(field.message.textContent).toBe('Gauss points: at most 18 (t₂); using 18');
  });
});
