/**
 * The orientation panel's view model, plain TypeScript (tested in Node, tests/ui/orientation):
 * the key list's labels, the plots' hint, the readout of every ghost method's angle at a frame,
 * and what 'Add key' and 'Delete key' do (the Scene edit from sim/orientation/edits.ts, the key
 * selected afterwards and the note). The DOM part is panel.ts.
 */
import { evaluateObject } from '../../sim/evaluate';
import type { MovingObject, OrientationSpec, Scene } from '../../sim/scene';
import { clampFrame } from '../../sim/timeline';
import { GHOST_METHODS, METHOD_LABELS } from '../../sim/orientation/palette';
import { angleFrom } from '../../core/rotation/rotation-vector';
import { orientationAt } from '../../sim/orientation/paths';
import { putKey, removeKey, setField } from '../../sim/orientation/edits';

const DEGREES_PER_RADIAN = 180 / Math.PI;

/** A key in the list: its frame and its label (the angle from the first key in degrees). */
export interface KeyItem {
  readonly frame: number;
  readonly label: string;
}

export const keyItems = (spec: OrientationSpec): readonly KeyItem[] =>
  spec.keys.map((key, i) => {
    const angle = angleFrom(spec.keys[0]!.q, key.q) * DEGREES_PER_RADIAN;
    return {
      frame: key.frame,
      label: `frame ${key.frame}${i === 0 ? ' (first key)' : ` · ${angle.toFixed(1)}° from the first`}`,
    };
  });

/** The selected frame if a key is still there, else null. */
export const keptSelection = (spec: OrientationSpec, selected: number | null): number | null =>
  selected !== null && spec.keys.some((k) => k.frame === selected) ? selected : null;

/** The line above the plots: what they compare, or what is missing for a comparison. */
export const plotHint = (spec: OrientationSpec): string =>
  spec.mode !== 'keys'
    ? 'The object faces along the path; switch the mode to keys (or add a key) to interpolate.'
    : spec.keys.length < 2
      ? 'Add at least two keys to compare the methods.'
      : 'All methods on the same keys; the object itself uses the method chosen above.';

/** The readout at frame `at` (clamped by the caller): each ghost method's angle and lerp's |q|. */
export function readoutText(spec: OrientationSpec, at: number): string {
  const first = spec.keys[0]!.q;
  const parts = GHOST_METHODS.map((method) => {
    const state = orientationAt(spec, at, method)!;
    return `${METHOD_LABELS[method]} ${(angleFrom(first, state.rotation) * DEGREES_PER_RADIAN).toFixed(1)}°`;
  });
  const lerp = orientationAt(spec, at, 'lerp')!;
  return `Frame ${at.toFixed(0)}, angle from the first key: ${parts.join(', ')}; |q| of lerp ${lerp.norm.toFixed(3)}.`;
}

/** An input's effect: the spec edit, the key selected after it, and the note to show. */
export interface KeyAction {
  readonly edit: (spec: OrientationSpec) => OrientationSpec;
  readonly selected: number | null;
  readonly note: string;
}

/**
 * 'Add key at current frame': a key at the rounded, clamped frame holding the object's
 * orientation now (interpolated between its keys, or facing along the path), mode set to keys.
 */
export function addKeyAction(scene: Scene, object: MovingObject, currentFrame: number): KeyAction {
  const frame = Math.round(clampFrame(scene.timeline, currentFrame));
  const spec = object.orientation;
  const keyed = spec.mode === 'keys' && spec.keys.length > 0;
  const q = keyed
    ? orientationAt(spec, frame, spec.method)!.rotation
    : evaluateObject(scene, object, frame).orientation;
  const existed = spec.keys.some((k) => k.frame === frame);
  return {
    edit: (current) => setField(putKey(current, { frame, q }), 'mode', 'keys'),
    selected: frame,
    note: existed
      ? `Key at frame ${frame} set to the orientation now.`
      : `Key added at frame ${frame}.`,
  };
}

/** 'Delete selected key': null without a selected key; the next key (else the previous) selected. */
export function deleteKeyAction(spec: OrientationSpec, selected: number | null): KeyAction | null {
  if (selected === null) return null;
  const keys = spec.keys;
  const index = keys.findIndex((k) => k.frame === selected);
  if (index < 0) return null;
  return {
    edit: (current) => removeKey(current, selected),
    selected: keys[index + 1]?.frame ?? keys[index - 1]?.frame ?? null,
    note: `Key at frame ${selected} deleted.`,
  };
}
