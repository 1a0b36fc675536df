/**
 * Numeric entry of the selected orientation key: its frame, its rotation as Euler angles in
 * degrees (any of the six orders, three.js's conventions) and as axis–angle in degrees. Each
 * form applies on Enter or its button; invalid text (empty, words, NaN, a zero axis, a frame
 * taken by another key) shows an inline message and changes nothing. The fields show the stored
 * key again after every change, so what the user sees is what the link holds.
 */
import { fromAxisAngle, toAxisAngle } from '../../core/rotation/axis-angle';
import { EULER_ORDERS, fromEuler, toEuler, type EulerOrder } from '../../core/rotation/euler';
import { degrees, radians, toDegrees, toRadians } from '../../core/units';
import type { OrientationKey, Quaternion } from '../../sim/scene';
import { element, labelled, PANEL_LABEL, setInputValue } from '../dom';
import { parseFiniteNumbers, parseKeyFrame } from './input';

export interface KeyEditorActions {
  /** Move the key; returns a message when it cannot (another key is there). */
  moveKey(from: number, to: number): string | null;
  setRotation(frame: number, q: Quaternion): void;
}

export interface KeyEditor {
  readonly element: HTMLElement;
  /** Show `key` (null: nothing selected, the forms are disabled) on a timeline of `frames`. */
  show(key: OrientationKey | null, frames: number): void;
  /** The inline message (empty when the last entry was fine). */
  readonly message: HTMLElement;
}

const format = (value: number, digits: number): string => {
  const rounded = Number(value.toFixed(digits));
  return String(Object.is(rounded, -0) ? 0 : rounded);
};

const numberField = (label: string, name: string): HTMLInputElement => {
  const input = element('input');
  input.type = 'text';
  input.inputMode = 'decimal';
  input.name = name;
  input.size = 7;
  input.setAttribute('aria-label', label);
  input.autocomplete = 'off';
  return input;
};

export function createKeyEditor(actions: KeyEditorActions): KeyEditor {
  const root = element('div', { className: 'orientation-key-editor' });
  const title = element('h3', { text: 'Selected key' });
  const message = element('p', { className: 'ml-error' });
  message.setAttribute('role', 'alert');
  message.id = 'orientation-key-message';

  let key: OrientationKey | null = null;
  let frames = 1;
  let order: EulerOrder = 'XYZ';
  let shown: { frame: number; q: Quaternion; order: EulerOrder } | null = null;
  const inputs: HTMLInputElement[] = [];

  const fail = (text: string, field: HTMLInputElement | null): void => {
    message.textContent = text;
    for (const input of inputs) input.removeAttribute('aria-invalid');
    if (field) {
      field.setAttribute('aria-invalid', 'true');
      field.setAttribute('aria-describedby', message.id);
    }
  };
  const succeed = (): void => fail('', null);

  // Frame.
  const frameInput = numberField('Key frame', 'frame');
  const frameForm = element('form', { className: 'ml-row' });
  frameForm.append(element('strong', { text: 'Frame' }), frameInput, submit('Move key'));
  frameForm.addEventListener('submit', (event) => {
    event.preventDefault();
    if (!key) return;
    const parsed = parseKeyFrame(frameInput.value, frames);
    if (!parsed.ok) return fail(parsed.message, frameInput);
    const problem = actions.moveKey(key.frame, parsed.value);
    if (problem !== null) return fail(problem, frameInput);
    succeed();
  });

  // Euler angles.
  const orderSelect = element('select');
  orderSelect.setAttribute('aria-label', 'Euler order');
  for (const value of EULER_ORDERS) {
    const option = element('option', { text: value });
    option.value = value;
    orderSelect.append(option);
  }
  orderSelect.addEventListener('change', () => {
    order = orderSelect.value as EulerOrder;
    shown = null;
    fill();
  });
  const eulerInputs = (['x', 'y', 'z'] as const).map((axis) =>
    numberField(`Euler ${axis} (degrees)`, `euler-${axis}`),
  );
  const eulerForm = element('form');
  eulerForm.append(
    row(
      element('strong', { text: 'Euler angles (°)' }),
      labelled('order ', orderSelect, PANEL_LABEL),
    ),
    row(
      ...eulerInputs.map((input, i) => labelled(`${'xyz'[i]} `, input, PANEL_LABEL)),
      submit('Set Euler angles'),
    ),
  );
  eulerForm.addEventListener('submit', (event) => {
    event.preventDefault();
    if (!key) return;
    const parsed = parseFiniteNumbers(
      eulerInputs.map((input, i) => ({ text: input.value, name: `Euler ${'xyz'[i]}` })),
    );
    if (!parsed.ok) {
      const index = eulerInputs.findIndex((input) =>
        parsed.message.startsWith(`Euler ${input.name.slice(-1)}`),
      );
      return fail(parsed.message, eulerInputs[index] ?? null);
    }
    const [x, y, z] = parsed.value.map((d) => toRadians(degrees(d)));
    succeed();
    actions.setRotation(key.frame, fromEuler({ x: x!, y: y!, z: z!, order }));
  });

  // Axis–angle.
  const axisInputs = (['x', 'y', 'z'] as const).map((axis) =>
    numberField(`Axis ${axis}`, `axis-${axis}`),
  );
  const angleInput = numberField('Angle (degrees)', 'angle');
  const axisForm = element('form');
  axisForm.append(
    row(
      element('strong', { text: 'Axis–angle' }),
      ...axisInputs.map((input, i) => labelled(`${'xyz'[i]} `, input, PANEL_LABEL)),
    ),
    row(labelled('angle (°) ', angleInput, PANEL_LABEL), submit('Set axis–angle')),
  );
  axisForm.addEventListener('submit', (event) => {
    event.preventDefault();
    if (!key) return;
    const fields = [...axisInputs, angleInput];
    const names = ['Axis x', 'Axis y', 'Axis z', 'Angle'];
    const parsed = parseFiniteNumbers(
      fields.map((input, i) => ({ text: input.value, name: names[i]! })),
    );
    if (!parsed.ok) {
      const index = names.findIndex((name) => parsed.message.startsWith(name));
      return fail(parsed.message, fields[index] ?? null);
    }
    const [x, y, z, angle] = parsed.value as [number, number, number, number];
    const length = Math.sqrt(x * x + y * y + z * z);
    if (!(length > 0) || !Number.isFinite(length))
      return fail('The axis must not be zero: give it a direction, e.g. 0, 1, 0.', axisInputs[0]!);
    succeed();
    actions.setRotation(key.frame, fromAxisAngle([x, y, z], toRadians(degrees(angle))));
  });

  inputs.push(frameInput, ...eulerInputs, ...axisInputs, angleInput);
  const note = element('p', {
    text: 'Euler angles about the fixed x, y, z axes, applied in the chosen order (three.js convention). Axis–angle: any non-zero axis, right-hand rule.',
    className: 'ml-note',
  });
  root.append(title, frameForm, eulerForm, axisForm, message, note);

  function fill(): void {
    const controls = [...inputs, orderSelect, ...root.querySelectorAll('button')];
    for (const control of controls) (control as HTMLInputElement).disabled = key === null;
    if (key === null) {
      title.textContent = 'Selected key: none (add or pick a key above)';
      shown = null;
      return;
    }
    if (shown && shown.frame === key.frame && shown.q === key.q && shown.order === order) return;
    shown = { frame: key.frame, q: key.q, order };
    title.textContent = `Selected key at frame ${key.frame}`;
    setInputValue(frameInput, String(key.frame));
    const euler = toEuler(key.q, order);
    [euler.x, euler.y, euler.z].forEach((angle, i) =>
      setInputValue(eulerInputs[i]!, format(toDegrees(radians(angle)), 3)),
    );
    const axisAngle = toAxisAngle(key.q);
    axisAngle.axis.forEach((value, i) => setInputValue(axisInputs[i]!, format(value, 4)));
    setInputValue(angleInput, format(toDegrees(axisAngle.angle), 3));
  }

  return {
    element: root,
    message,
    show(next, nextFrames) {
      if (next?.frame !== key?.frame) succeed();
      key = next;
      frames = nextFrames;
      fill();
    },
  };
}

function row(...children: HTMLElement[]): HTMLElement {
  const node = element('div', { className: 'ml-row' });
  node.append(...children);
  return node;
}

function submit(text: string): HTMLButtonElement {
  const node = element('button', { text: text });
  node.type = 'submit';
  return node;
}
