/**
 * The Frames panel's view model (plain TypeScript, tested in Node): for the selected object (else
 * the first) its frame mode and the options that mode uses, the status at the current frame
 * (bank, tilt, the core's fallback), and for the frame lab its curve, methods, the seam angle of a
 * closed curve, what is marked in red, and the twist of each method against s for the plot.
 */
import { evaluateObject } from '../../sim/evaluate';
import { FRAME_METHOD_COLORS, FRAME_METHOD_LABELS, frameLabData } from '../../sim/frames/lab';
import type { FrameLabMethod, FrameModeKind, FrameSpec, Scene } from '../../sim/scene';
import type { PlotSeries } from '../plot/plot';
import type { FrameModeStatus } from '../../core/frames';

export type FrameModeChoice = FrameModeKind | 'facing';

export const FRAME_MODE_CHOICES: readonly { value: FrameModeChoice; label: string }[] = [
  { value: 'facing', label: 'Face along the path (original)' },
  { value: 'frenet', label: 'Tangent / Frenet' },
  { value: 'rotation-method', label: 'Rotation method' },
  { value: 'rotation-minimizing', label: 'Rotation-minimizing' },
  { value: 'up-vector', label: 'Up vector' },
  { value: 'banked', label: 'Banked' },
  { value: 'anticipating', label: 'Anticipating' },
];

export const LAB_METHODS: readonly FrameLabMethod[] = [
  'frenet',
  'rotation-method',
  'rotation-minimizing',
  'up-vector',
];

const STATUS_TEXT: Readonly<Record<FrameModeStatus, string>> = {
  ok: '',
  'frenet-undefined': 'Frenet is undefined here (straight or inflection): the interpolated fix',
  'tangent-parallel-to-up': 'tangent along up — keeping the previous roll',
  'target-at-object': 'the point ahead is at the object — keeping the tangent',
};

export interface FramesObjectModel {
  readonly id: string;
  readonly name: string;
  readonly mode: FrameModeChoice;
  /** The spec, when the object has a frame mode. */
  readonly spec: FrameSpec | null;
  /** Keys are used instead (orientation mode 'keys'): frame modes apply in 'tangent' mode. */
  readonly usesKeys: boolean;
  readonly shows: {
    readonly up: boolean;
    readonly bank: boolean;
    readonly lookAhead: boolean;
    readonly extraTurns: boolean;
    readonly tilt: boolean;
  };
  /** Constant tilt in degrees (the first key), and whether the tilt is keyed (> 1 key). */
  readonly tiltDegrees: number;
  readonly tiltKeyed: boolean;
  /** "bank 23.4° · tilt 0°" and the fallback in words, at the current frame. */
  readonly status: string;
}

export interface FrameLabModel {
  readonly on: boolean;
  readonly curveId: string | null;
  readonly curves: readonly { id: string; name: string }[];
  readonly methods: readonly {
    method: FrameLabMethod;
    label: string;
    color: string;
    shown: boolean;
  }[];
  readonly display: 'ribbons' | 'ticks';
  readonly steps: number;
  /** "seam 85.3° (closed curve)" or ''. */
  readonly seam: string;
  /** "1 Frenet flip, 0 undefined runs, 2 curvature jumps (red)". */
  readonly flaws: string;
  /** Twist (degrees) against s of each shown method, relative to the RMF. */
  readonly twist: readonly PlotSeries[];
}

export interface FramesPanelModel {
  readonly object: FramesObjectModel | null;
  readonly lab: FrameLabModel;
}

const plural = (n: number, word: string): string => `${n} ${word}${n === 1 ? '' : 's'}`;

function objectModel(
  scene: Scene,
  objectId: string | null,
  frame: number,
): FramesObjectModel | null {
  const object = scene.objects.find((o) => o.id === objectId) ?? scene.objects[0];
  if (object === undefined) return null;
  const spec = object.frame ?? null;
  const mode: FrameModeChoice = spec?.mode ?? 'facing';
  const evaluated = spec ? evaluateObject(scene, object, frame) : null;
  const framing = evaluated?.framing;
  const parts: string[] = [];
  if (framing) {
    if (mode === 'banked') parts.push(`bank ${framing.bankDegrees.toFixed(1)}°`);
    parts.push(`tilt ${framing.tiltDegrees.toFixed(1)}°`);
    const fallback = STATUS_TEXT[framing.status];
    if (fallback !== '') parts.push(fallback);
  }
  return {
    id: object.id,
    name: object.name,
    mode,
    spec,
    usesKeys: object.orientation.mode === 'keys',
    shows: {
      up: mode === 'up-vector' || mode === 'banked' || mode === 'anticipating',
      bank: mode === 'banked',
      lookAhead: mode === 'anticipating',
      extraTurns: mode === 'rotation-minimizing',
      tilt: spec !== null,
    },
    tiltDegrees: spec?.tilt[0]?.degrees ?? 0,
    tiltKeyed: (spec?.tilt.length ?? 0) > 1,
    status: parts.join(' · '),
  };
}

function labModel(scene: Scene): FrameLabModel {
  const lab = scene.frameLab ?? null;
  const data = frameLabData(scene);
  const curves = scene.curves.map((c) => ({ id: c.id, name: c.name }));
  const methods = LAB_METHODS.map((method) => ({
    method,
    label: FRAME_METHOD_LABELS[method],
    color: FRAME_METHOD_COLORS[method],
    shown: lab?.methods.includes(method) ?? false,
  }));
  const twist: PlotSeries[] =
    data?.methods.map((m) => ({
      id: m.method,
      label: FRAME_METHOD_LABELS[m.method],
      color: FRAME_METHOD_COLORS[m.method],
      points: m.frames.map((f, i) => [f.s, (m.twist[i]! * 180) / Math.PI] as const),
    })) ?? [];
  return {
    on: lab !== null,
    curveId: lab?.curveId ?? null,
    curves,
    methods,
    display: lab?.display ?? 'ribbons',
    steps: lab?.steps ?? 128,
    seam:
      data?.seamAngle !== null && data?.seamAngle !== undefined
        ? `seam ${((data.seamAngle * 180) / Math.PI).toFixed(2)}° (closed curve: spread by arc length)`
        : '',
    flaws: data
      ? `${plural(data.flips.length, 'Frenet flip')}, ${plural(data.undefinedRuns.length, 'undefined run')}, ` +
        `${plural(data.curvatureJumps.length, 'curvature jump')} (red)`
      : '',
    twist,
  };
}

export function framesPanelModel(
  scene: Scene,
  selectedObjectId: string | null,
  frame: number,
): FramesPanelModel {
  return { object: objectModel(scene, selectedObjectId, frame), lab: labModel(scene) };
}
