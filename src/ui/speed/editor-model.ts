/**
 * The view model of the speed panel's editor: what the s(t) plot, the key row and the warning
 * show for a distance–time function, and the SpeedSpec each gesture gives (drag a key, a tangent,
 * a split time or a CSS control point). Plain TypeScript, no DOM; tested in Node
 * (tests/ui/speed/editor-model.test.ts). The panel (panel.ts) draws these and commits the specs.
 */
import type { BackwardInterval } from '../../core/speed/backward-motion';
import type { DistanceTime } from '../../core/speed/distance-time';
import { parseCssEasing } from '../../core/speed/css-text';
import { SPEED_PRESETS, type SpeedPreset } from '../../core/speed/presets';
import { SCENE_LIMITS } from '../../sim/limits';
import type { Scene, SpeedKey, SpeedSpec } from '../../sim/scene';
import {
  backwardIntervals,
  moveKey,
  resolvedVelocities,
  sceneSpeedSpec,
  setKeyVelocity,
  snapToFrame,
  withSpeed,
} from '../../sim/speed/edits';
import type { PlotHandle, PlotPoint, PlotSeries } from '../plot/plot';
import { formatValue } from '../plot/ticks';
import { describeSpeed, sameSpeedSpec, unitScale, type VelocityUnit } from './model';

/** Length of a tangent handle in the editor's unit square (t and s both in [0, 1]). */
const TANGENT_HANDLE_LENGTH = 0.08;
/** Samples per plotted curve (plus both sides of every breakpoint). */
const PLOT_SAMPLES = 240;
export const SPEED_COLORS = {
  curve: '#1f6feb',
  key: '#212529',
  tangent: '#ae3ec9',
  split: '#2f9e44',
  backward: '#d9480f',
  velocity: '#0c8599',
  acceleration: '#e67700',
} as const;

/** Samples of f over [0, 1] with both sides of every breakpoint (a jump is drawn vertical). */
export function sampleTimes(breakpoints: readonly number[]): number[] {
  const times: number[] = [];
  for (let i = 0; i <= PLOT_SAMPLES; i++) times.push(i / PLOT_SAMPLES);
  for (const b of breakpoints) {
    if (b > 0) times.push(b - 1e-9);
    times.push(b);
  }
  return times.filter((t) => t >= 0 && t <= 1).sort((a, b) => a - b);
}

/** Which preset buttons are pressed: the presets equal to `spec`, else those of its kind. */
export function pressedPresets(spec: SpeedSpec, frames: number): ReadonlySet<string> {
  const matching = SPEED_PRESETS.filter(
    (p) =>
      sameSpeedSpec(sceneSpeedSpec(p.spec), spec) && (p.frames === null || p.frames === frames),
  );
  const pressed = SPEED_PRESETS.filter((preset) =>
    matching.length > 0
      ? matching.includes(preset)
      : preset.spec.kind === spec.kind && spec.kind !== 'css',
  );
  return new Set(pressed.map((p) => p.id));
}

export interface EditorView {
  readonly series: readonly PlotSeries[];
  readonly handles: readonly PlotHandle[];
  readonly yRange: { readonly min: number; readonly max: number };
  readonly summary: string;
}

function splitHandles(spec: SpeedSpec, ease: DistanceTime, F: number): PlotHandle[] {
  if (spec.kind !== 'sine-cruise' && spec.kind !== 'parabolic') return [];
  return (['t1', 't2'] as const).map((which) => {
    const t = spec[which];
    return {
      id: which,
      x: t * F,
      y: ease.position(t),
      color: SPEED_COLORS.split,
      shape: 'diamond',
      label: `${which === 't1' ? 't₁' : 't₂'} at frame ${formatValue(t * F)}`,
    };
  });
}

function cssHandles(spec: SpeedSpec, F: number): PlotHandle[] {
  if (spec.kind !== 'css') return [];
  return [
    {
      id: 'p1',
      x: spec.x1 * F,
      y: spec.y1,
      color: SPEED_COLORS.tangent,
      shape: 'square',
      anchor: [0, 0],
      label: 'first control point',
    },
    {
      id: 'p2',
      x: spec.x2 * F,
      y: spec.y2,
      color: SPEED_COLORS.tangent,
      shape: 'square',
      anchor: [F, 1],
      label: 'second control point',
    },
  ];
}

function keyHandles(spec: SpeedSpec, F: number, selectedKey: number | null): PlotHandle[] {
  if (spec.kind !== 'keys') return [];
  const handles: PlotHandle[] = [];
  const velocities = resolvedVelocities(spec);
  spec.keys.forEach((key, i) => {
    const v = velocities[i] ?? 0;
    const side = i === spec.keys.length - 1 ? -1 : 1;
    const dt = (side * TANGENT_HANDLE_LENGTH) / Math.sqrt(1 + v * v);
    handles.push({
      id: `tangent-${i}`,
      x: (key.t + dt) * F,
      y: key.s + v * dt,
      color: SPEED_COLORS.tangent,
      shape: 'square',
      anchor: [key.t * F, key.s],
      label: `tangent of key ${i + 1}${key.v === null ? ' (automatic)' : ''}`,
    });
  });
  spec.keys.forEach((key, i) =>
    handles.push({
      id: `key-${i}`,
      x: key.t * F,
      y: key.s,
      color: SPEED_COLORS.key,
      selected: i === selectedKey,
      label: `key ${i + 1} at frame ${formatValue(key.t * F)}, ${formatValue(key.s * 100)} % of the path`,
    }),
  );
  return handles;
}

/** The s(t) editor: the curve, the backward stretches, the handles, the range and a summary. */
export function editorView(
  spec: SpeedSpec,
  ease: DistanceTime,
  F: number,
  selectedKey: number | null,
): EditorView {
  const times = sampleTimes(ease.breakpoints);
  const curve: PlotPoint[] = times.map((t) => [t * F, ease.position(t)]);
  const backward = backwardIntervals(spec);
  const series: PlotSeries[] = [
    { id: 's', label: 's(t)', color: SPEED_COLORS.curve, points: curve },
    ...backward.map((interval, i) => ({
      id: `backward-${i}`,
      label: i === 0 ? 'runs backwards' : '',
      color: SPEED_COLORS.backward,
      width: 4,
      points: times
        .filter((t) => t >= interval.start && t <= interval.end)
        .map((t): PlotPoint => [t * F, ease.position(t)]),
    })),
  ];
  const handles = [
    ...splitHandles(spec, ease, F),
    ...cssHandles(spec, F),
    ...keyHandles(spec, F, selectedKey),
  ];
  let low = 0;
  let high = 1;
  for (const [, y] of curve) {
    if (Number.isFinite(y)) {
      low = Math.min(low, y);
      high = Math.max(high, y);
    }
  }
  for (const h of handles) {
    low = Math.min(low, h.y);
    high = Math.max(high, h.y);
  }
  const pad = 0.04 * (high - low);
  const summary =
    `Distance–time curve of ${describeSpeed(spec, F)}: s goes from ${formatValue(ease.position(0))} ` +
    `at frame 0 to ${formatValue(ease.position(1))} at frame ${F}. ${handles.length} handles.` +
    (backward.length > 0 ? ` Runs backwards in ${backward.length} interval(s).` : '');
  return { series, handles, yRange: { min: low - pad, max: high + pad }, summary };
}

/** v(t) and a(t) in the chosen unit (vertical tangents of a CSS ease give ±Infinity: a break). */
export function linkedPoints(
  ease: DistanceTime,
  unit: VelocityUnit,
  F: number,
  fps: number,
  length: number,
): { readonly velocity: PlotPoint[]; readonly acceleration: PlotPoint[] } {
  const times = sampleTimes(ease.breakpoints);
  const scale = unitScale(unit, F, fps, length);
  return {
    velocity: times.map((t) => [t * F, ease.velocity(t) * scale.velocity]),
    acceleration: times.map((t) => [t * F, ease.acceleration(t) * scale.acceleration]),
  };
}

/** The key a handle id names: "key-2" and "tangent-2" both select key 2; null for others. */
export function keyOfHandle(id: string): number | null {
  const match = /^(?:key|tangent)-(\d+)$/.exec(id);
  return match ? Number(match[1]) : null;
}

/**
 * The spec a drag of handle `id` to (t, y) gives (t a fraction of the timeline of F frames), and
 * the key it selects; null when the handle does not belong to this kind of spec.
 */
export function draggedSpec(
  spec: SpeedSpec,
  id: string,
  t: number,
  y: number,
  F: number,
  snap: boolean,
): { readonly spec: SpeedSpec; readonly selectedKey?: number } | null {
  const clampT = (x: number) => Math.min(1, Math.max(0, snap ? snapToFrame(x, F) : x));
  if (spec.kind === 'sine-cruise' || spec.kind === 'parabolic') {
    if (id === 't1') return { spec: { ...spec, t1: Math.min(clampT(t), spec.t2) } };
    if (id === 't2') return { spec: { ...spec, t2: Math.max(clampT(t), spec.t1) } };
    return null;
  }
  if (spec.kind === 'css') {
    const x = Math.min(1, Math.max(0, t));
    const yy = Math.round(y * 1e4) / 1e4;
    if (id === 'p1') return { spec: { ...spec, x1: Math.round(x * 1e4) / 1e4, y1: yy } };
    if (id === 'p2') return { spec: { ...spec, x2: Math.round(x * 1e4) / 1e4, y2: yy } };
    return null;
  }
  if (spec.kind !== 'keys') return null;
  const keyMatch = /^key-(\d+)$/.exec(id);
  if (keyMatch) {
    const index = Number(keyMatch[1]);
    return {
      spec: { ...spec, keys: moveKey(spec.keys, index, t, y, F, snap) },
      selectedKey: index,
    };
  }
  const tangentMatch = /^tangent-(\d+)$/.exec(id);
  if (!tangentMatch) return null;
  const index = Number(tangentMatch[1]);
  const key = spec.keys[index];
  if (!key) return null;
  const side = index === spec.keys.length - 1 ? -1 : 1;
  // The handle only sets a direction: keep it on its side of the key, never vertical.
  let dt = t - key.t;
  if (dt * side < 1e-3) dt = side * 1e-3;
  const v = (y - key.s) / dt;
  return { spec: { ...spec, keys: setKeyVelocity(spec.keys, index, Math.round(v * 1e6) / 1e6) } };
}

/** The split-time field's edit: t₁ ≤ t₂ kept, frames rounded when snapping. */
export function splitSpec(
  spec: SpeedSpec,
  which: 't1' | 't2',
  frame: number,
  F: number,
  snap: boolean,
): SpeedSpec | null {
  if (spec.kind !== 'sine-cruise' && spec.kind !== 'parabolic') return null;
  const t = Math.min(1, Math.max(0, (snap ? Math.round(frame) : frame) / F));
  const t1 = which === 't1' ? Math.min(t, spec.t2) : spec.t1;
  const t2 = which === 't2' ? Math.max(t, spec.t1) : spec.t2;
  return { ...spec, t1, t2 };
}

/** The key fields' edit of key `index`: its frame, its s, or its velocity. */
export function keyFieldSpec(
  spec: SpeedSpec,
  index: number | null,
  change: { readonly frame?: number; readonly s?: number; readonly v?: number },
  F: number,
  snap: boolean,
): SpeedSpec | null {
  if (spec.kind !== 'keys' || index === null) return null;
  const key = spec.keys[index];
  if (!key) return null;
  if (change.v !== undefined) {
    return { ...spec, keys: setKeyVelocity(spec.keys, index, change.v) };
  }
  const t = change.frame !== undefined ? change.frame / F : key.t;
  const s = change.s !== undefined ? change.s : key.s;
  return { ...spec, keys: moveKey(spec.keys, index, t, s, F, snap) };
}

export interface KeyRowView {
  readonly label: string;
  /** The selected key's frame, s and resolved velocity, rounded to 1e-6; null: none selected. */
  readonly values: { readonly frame: number; readonly s: number; readonly v: number } | null;
  readonly automatic: boolean;
}

export function keyRowView(spec: SpeedSpec, F: number, selectedKey: number | null): KeyRowView {
  if (spec.kind !== 'keys') return { label: '', values: null, automatic: false };
  const key: SpeedKey | undefined = selectedKey === null ? undefined : spec.keys[selectedKey];
  if (!key || selectedKey === null) {
    return {
      label: `${spec.keys.length} keys; select one to edit it:`,
      values: null,
      automatic: false,
    };
  }
  const round = (x: number) => Math.round(x * 1e6) / 1e6;
  const velocities = resolvedVelocities(spec);
  return {
    label: `Key ${selectedKey + 1} of ${spec.keys.length}:`,
    values: {
      frame: round(key.t * F),
      s: round(key.s),
      v: round(velocities[selectedKey] ?? 0),
    },
    automatic: key.v === null,
  };
}

/** The warning when the object runs backwards, and whether the monotone fix is offered. */
export function backwardWarning(
  spec: SpeedSpec,
  F: number,
): { readonly text: string; readonly offerFix: boolean } | null {
  const intervals: readonly BackwardInterval[] = backwardIntervals(spec);
  if (intervals.length === 0) return null;
  const frame = (t: number) => formatValue(t * F, 3);
  const parts = intervals.map((i) => `between frames ${frame(i.start)} and ${frame(i.end)}`);
  const byKeys = intervals.some((i) => i.cause === 'keys');
  const byVelocities = intervals.some((i) => i.cause === 'velocities');
  let text = `The object runs backwards ${parts.join(', ')}.`;
  if (byKeys) text += ' Some keys go back in distance: move them up, no tangent can avoid it.';
  if (byVelocities) text += ' The tangents overshoot:';
  return { text, offerFix: byVelocities };
}

/**
 * The scene a preset button gives for object `objectId`: its spec (switching between the two
 * split-time eases keeps the user's t₁ and t₂), and for a preset that speaks of frames (the
 * lecture's 20, 35, 60) the timeline of that length in the same step, with the notice to show.
 */
export function presetScene(
  scene: Scene,
  objectId: string,
  preset: SpeedPreset,
): { readonly scene: Scene; readonly notice: string | null } {
  const current = scene.objects.find((o) => o.id === objectId)?.speed;
  let spec: SpeedSpec = sceneSpeedSpec(preset.spec);
  if (
    preset.frames === null &&
    (spec.kind === 'sine-cruise' || spec.kind === 'parabolic') &&
    (current?.kind === 'sine-cruise' || current?.kind === 'parabolic')
  ) {
    spec = { kind: spec.kind, t1: current.t1, t2: current.t2 };
  }
  const frames = preset.frames;
  if (frames === null || frames === scene.timeline.frames) {
    return { scene: withSpeed(scene, objectId, spec), notice: null };
  }
  return {
    scene: withSpeed(
      {
        ...scene,
        timeline: { ...scene.timeline, frames, frame: Math.min(scene.timeline.frame, frames) },
      },
      objectId,
      spec,
    ),
    notice: `The timeline is now ${frames} frames long, as the preset “${preset.name}” needs`,
  };
}

/** The CSS text field's import: a cubic-bezier spec, or why the text is refused. */
export function importedCss(
  text: string,
):
  | { readonly ok: true; readonly spec: SpeedSpec }
  | { readonly ok: false; readonly message: string } {
  const parsed = parseCssEasing(text.trim().replace(/;$/, ''));
  if (!parsed.ok) return { ok: false, message: parsed.message };
  const limit = SCENE_LIMITS.cssBezierY;
  if (Math.abs(parsed.points.y1) > limit || Math.abs(parsed.points.y2) > limit) {
    return { ok: false, message: `y1 and y2 must lie in [−${limit}, ${limit}]` };
  }
  return { ok: true, spec: { kind: 'css', ...parsed.points } };
}
