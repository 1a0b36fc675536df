/**
 * The ease-curve editor's edits, as pure functions of the scene value: every one returns a new
 * SpeedSpec or Scene, so the panel only commits results to the store (undo and the link follow).
 *
 * Times in a SpeedSpec are fractions of the timeline (t ∈ [0, 1]) and distances fractions of the
 * path (s ∈ [0, 1]); the editor shows frames on the horizontal axis, t · frames.
 */
import { findBackwardMotion, type BackwardInterval } from '../../core/speed/backward-motion';
import type { DistanceTime } from '../../core/speed/distance-time';
import { generalDistanceTime } from '../../core/speed/general-distance-time';
import { monotoneKeys } from '../../core/speed/monotone-fix';
import type { SpeedFunctionSpec } from '../../core/speed/speed-function';
import type { Scene, SpeedKey, SpeedSpec } from '../scene';
import { SCENE_LIMITS } from '../schema';
import { distanceTimeOf } from '../build-curve';

type KeysSpec = Extract<SpeedSpec, { kind: 'keys' }>;

/** Keys closer than this in t (a fraction of the timeline) are one key: 1e-9 of any timeline. */
const SAME_TIME = 1e-9;

/** Replace the speed of one object. */
export function withSpeed(scene: Scene, objectId: string, speed: SpeedSpec): Scene {
  return {
    ...scene,
    objects: scene.objects.map((o) => (o.id === objectId ? { ...o, speed } : o)),
  };
}

/** Show or hide the motion trail of one object (the trail shows the spacing of its speed). */
export function setTrail(scene: Scene, objectId: string, trail: boolean): Scene {
  const object = scene.objects.find((o) => o.id === objectId);
  if (object === undefined || object.trail === trail) return scene;
  return {
    ...scene,
    objects: scene.objects.map((o) => (o.id === objectId ? { ...o, trail } : o)),
  };
}

/**
 * Keys that reproduce a speed function: for a keyed spec its own keys; otherwise exact samples
 * ⟨t, s(t), v(t)⟩ at the function's breakpoints (and the middle, when there is no inner
 * breakpoint), so turning a preset into editable keys keeps the start, the splits and the end
 * exactly and the motion close to the preset.
 */
export function keysOf(spec: SpeedSpec): readonly SpeedKey[] {
  if (spec.kind === 'keys') return spec.keys;
  const ease = distanceTimeOf(spec);
  const times = ease.breakpoints.length > 2 ? [...ease.breakpoints] : [0, 0.5, 1];
  // A split at 0 or 1 (t₁ = 0) would repeat an end: keep times strictly increasing.
  const unique = times.filter((t, i) => i === 0 || t - times[i - 1]! > SAME_TIME);
  return unique.map((t) => ({ t, s: clamp01(ease.position(t)), v: velocityAt(ease, t) }));
}

/**
 * v(t) as a key velocity. A CSS ease with a vertical end tangent (x1 = 0 or x2 = 1) has an
 * infinite velocity there, which no key can hold (the scene schema caps |v|): the key is left
 * free (null) and the spline chooses its tangent; a finite value past the cap is clamped.
 */
function velocityAt(ease: DistanceTime, t: number): number | null {
  const v = ease.velocity(t);
  if (!Number.isFinite(v)) return null;
  const cap = SCENE_LIMITS.speedKeyVelocity;
  return v > cap ? cap : v < -cap ? -cap : v;
}

const clamp01 = (x: number): number => (x < 0 ? 0 : x > 1 ? 1 : x);

/** The keys of a spec as a keyed spec (presets are converted; the monotone flag is kept). */
export function asKeys(spec: SpeedSpec): KeysSpec {
  return spec.kind === 'keys' ? spec : { kind: 'keys', keys: keysOf(spec), monotone: false };
}

/** Snap a time fraction to the nearest whole frame. */
export function snapToFrame(t: number, frames: number): number {
  return Math.round(t * frames) / frames;
}

/**
 * Insert a key at (t, s) with an automatic tangent, or move the key already at t there.
 * Returns the keys and the index of the new key.
 */
export function addKey(
  keys: readonly SpeedKey[],
  t: number,
  s: number,
): { keys: readonly SpeedKey[]; index: number } {
  const time = clamp01(t);
  const key: SpeedKey = { t: time, s: clamp01(s), v: null };
  const existing = keys.findIndex((k) => Math.abs(k.t - time) <= SAME_TIME);
  if (existing >= 0) {
    return { keys: keys.map((k, i) => (i === existing ? { ...k, s: key.s } : k)), index: existing };
  }
  const index = keys.findIndex((k) => k.t > time);
  const at = index < 0 ? keys.length : index;
  return { keys: [...keys.slice(0, at), key, ...keys.slice(at)], index: at };
}

/** Remove key `index`; null when only two keys remain (a curve needs a start and an end). */
export function deleteKey(keys: readonly SpeedKey[], index: number): readonly SpeedKey[] | null {
  if (keys.length <= 2 || index < 0 || index >= keys.length) return null;
  return keys.filter((_, i) => i !== index);
}

/**
 * Move key `index` to (t, s): s clamped to [0, 1]; t clamped to [0, 1], snapped to a whole frame
 * if asked, and kept at least one frame (or 1e-6 of the timeline without snapping) away from its
 * neighbours so the keys stay in strictly increasing time.
 */
export function moveKey(
  keys: readonly SpeedKey[],
  index: number,
  t: number,
  s: number,
  frames: number,
  snap: boolean,
): readonly SpeedKey[] {
  const gap = snap ? 1 / frames : 1e-6;
  const before = keys[index - 1];
  const after = keys[index + 1];
  let time = snap ? snapToFrame(clamp01(t), frames) : clamp01(t);
  if (before !== undefined && time < before.t + gap) time = before.t + gap;
  if (after !== undefined && time > after.t - gap) time = after.t - gap;
  if ((before !== undefined && time <= before.t) || (after !== undefined && time >= after.t)) {
    // No room between the neighbours (they are one step apart): only s moves.
    time = keys[index]!.t;
  }
  return keys.map((k, i) => (i === index ? { ...k, t: time, s: clamp01(s) } : k));
}

/** Set the velocity of key `index` (path fractions per timeline); null = automatic tangent. */
export function setKeyVelocity(
  keys: readonly SpeedKey[],
  index: number,
  v: number | null,
): readonly SpeedKey[] {
  return keys.map((k, i) => (i === index ? { ...k, v } : k));
}

/** Velocities (path fractions per timeline) of the keys as the curve uses them. */
export function resolvedVelocities(spec: KeysSpec): readonly number[] {
  const curve = distanceTimeOf(spec);
  return 'keys' in curve
    ? (curve as { keys: readonly { v: number }[] }).keys.map((k) => k.v)
    : spec.keys.map(() => 0);
}

/**
 * "Pin position at frame": put a key at `frame` with the distance `fraction` of the path, so the
 * distance–time curve is fitted through every pin (cubic Hermite through the keys, automatic
 * tangents at the new key). A preset speed becomes keys first (see `keysOf`). Returns the scene
 * unchanged when the object does not exist.
 */
export function pinSpeedKey(
  scene: Scene,
  objectId: string,
  frame: number,
  fraction: number,
): Scene {
  const object = scene.objects.find((o) => o.id === objectId);
  if (!object || !Number.isFinite(frame) || !Number.isFinite(fraction)) return scene;
  const spec = asKeys(object.speed);
  const t = clamp01(frame / scene.timeline.frames);
  const { keys } = addKey(spec.keys, t, fraction);
  return withSpeed(scene, objectId, {
    ...spec,
    keys: keys.map((k) => (k.t === t ? { ...k, v: null } : k)),
  });
}

/** Where the curve of a keyed spec runs backwards, or [] for any other spec. */
export function backwardIntervals(spec: SpeedSpec): readonly BackwardInterval[] {
  if (spec.kind !== 'keys') return [];
  const curve = spec.monotone
    ? generalDistanceTime(monotoneKeys(spec.keys))
    : generalDistanceTime(spec.keys);
  return findBackwardMotion(curve);
}

/**
 * The one-click fix: Fritsch–Carlson velocities for every key (the core's `monotoneKeys`),
 * written into the keys so the user sees the new tangents, and the monotone flag set so later
 * edits stay monotone.
 */
export function makeMonotone(spec: KeysSpec): KeysSpec {
  const fixed = monotoneKeys(spec.keys);
  return { kind: 'keys', monotone: true, keys: fixed.map((k) => ({ t: k.t, s: k.s, v: k.v })) };
}

/**
 * A core speed description (presets) as the scene stores it: keys carry t, s and v (null for an
 * automatic tangent); the scene has no per-key acceleration, so a given aᵢ is dropped.
 */
export function sceneSpeedSpec(spec: SpeedFunctionSpec): SpeedSpec {
  if (spec.kind !== 'keys') return spec;
  return {
    kind: 'keys',
    monotone: spec.monotone,
    keys: spec.keys.map((k) => ({ t: k.t, s: k.s, v: k.v ?? null })),
  };
}
