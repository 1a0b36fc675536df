/**
 * Edits of an object's frame mode and of the frame lab, as pure Scene → Scene functions: each
 * returns a new value sharing what did not change, or the same scene when nothing changes (the
 * store ignores it). The store's schema is the gate for the values they write.
 */
import type {
  FrameLabSpec,
  FrameModeKind,
  FrameSpec,
  MovingObject,
  Scene,
  TiltKey,
} from '../scene';
import { deepEqual } from '../sharing/compact';

/** The options a new frame mode starts with: world up, no tilt, physical inward bank ≤ 60°. */
export const DEFAULT_FRAME_SPEC: FrameSpec = {
  mode: 'up-vector',
  up: [0, 1, 0],
  tilt: [],
  bank: { scale: 1, limitDegrees: 60, direction: 'inward', lookAhead: 0 },
  lookAhead: 1,
  extraTurns: 0,
};

/** The frame lab's start: Frenet, rotation method and RMF as ribbons at 128 steps. */
export const DEFAULT_FRAME_LAB: Omit<FrameLabSpec, 'curveId'> = {
  methods: ['frenet', 'rotation-method', 'rotation-minimizing'],
  display: 'ribbons',
  steps: 128,
};

function withObject(
  scene: Scene,
  objectId: string,
  change: (object: MovingObject) => MovingObject,
): Scene {
  const index = scene.objects.findIndex((o) => o.id === objectId);
  if (index < 0) return scene;
  const object = scene.objects[index]!;
  const next = change(object);
  if (next === object) return scene;
  const objects = scene.objects.slice();
  objects[index] = next;
  return { ...scene, objects };
}

/**
 * Give an object a frame mode ('facing' is the original facing along the path: the field is
 * removed). Also switches its orientation to 'tangent', where frame modes apply (its keys stay).
 */
export function setFrameMode(
  scene: Scene,
  objectId: string,
  mode: FrameModeKind | 'facing',
): Scene {
  return withObject(scene, objectId, (object) => {
    const tangent =
      object.orientation.mode === 'tangent'
        ? object.orientation
        : { ...object.orientation, mode: 'tangent' as const };
    if (mode === 'facing') {
      if (object.frame === undefined && tangent === object.orientation) return object;
      const { frame: _dropped, ...rest } = object;
      return { ...rest, orientation: tangent };
    }
    if (object.frame?.mode === mode && tangent === object.orientation) return object;
    return {
      ...object,
      orientation: tangent,
      frame: { ...(object.frame ?? DEFAULT_FRAME_SPEC), mode },
    };
  });
}

type FrameOptions = Partial<Omit<FrameSpec, 'mode' | 'bank'>> & {
  readonly bank?: Partial<FrameSpec['bank']>;
};

/** Change options of an object's frame mode (no-op without a frame mode). */
export function setFrameOptions(scene: Scene, objectId: string, change: FrameOptions): Scene {
  return withObject(scene, objectId, (object) => {
    const frame = object.frame;
    if (frame === undefined) return object;
    const next: FrameSpec = {
      ...frame,
      ...change,
      bank: { ...frame.bank, ...(change.bank ?? {}) },
    };
    return deepEqual(next, frame) ? object : { ...object, frame: next };
  });
}

/** A constant tilt in degrees (one key at frame 0; 0 removes the tilt). */
export function setConstantTilt(scene: Scene, objectId: string, degrees: number): Scene {
  const tilt: TiltKey[] = degrees === 0 ? [] : [{ frame: 0, degrees }];
  return setFrameOptions(scene, objectId, { tilt });
}

/** Turn the frame lab on for a curve (keeping its methods), change it, or turn it off (null). */
export function setFrameLab(scene: Scene, change: Partial<FrameLabSpec> | null): Scene {
  if (change === null) {
    if (scene.frameLab === undefined || scene.frameLab === null) return scene;
    return { ...scene, frameLab: null };
  }
  const base = scene.frameLab ?? null;
  const curveId = change.curveId ?? base?.curveId ?? scene.curves[0]?.id;
  if (curveId === undefined) return scene;
  const next: FrameLabSpec = { ...DEFAULT_FRAME_LAB, ...(base ?? {}), ...change, curveId };
  return base !== null && deepEqual(next, base) ? scene : { ...scene, frameLab: next };
}

/** Show or hide one method in the frame lab. */
export function toggleFrameLabMethod(
  scene: Scene,
  method: FrameLabSpec['methods'][number],
  shown: boolean,
): Scene {
  const lab = scene.frameLab;
  if (!lab) return scene;
  const has = lab.methods.includes(method);
  if (has === shown) return scene;
  const order = ['frenet', 'rotation-method', 'rotation-minimizing', 'up-vector'] as const;
  const methods = order.filter((m) => (m === method ? shown : lab.methods.includes(m)));
  return { ...scene, frameLab: { ...lab, methods } };
}
