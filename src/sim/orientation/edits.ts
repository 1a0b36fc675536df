/**
 * The edits the orientation panel makes, as pure functions from a scene to the next scene. Each
 * returns the same scene object when nothing changes (so the store records no empty undo step),
 * and keeps the object's keys sorted by frame with at most one key per frame.
 */
import type { MovingObject, OrientationKey, OrientationSpec, Quaternion, Scene } from '../scene';

/** The object the panel edits: the selected one, else the first; null in a scene without any. */
export function panelObject(scene: Scene, selectedId: string | null): MovingObject | null {
  return scene.objects.find((o) => o.id === selectedId) ?? scene.objects[0] ?? null;
}

/** Replace one object's orientation spec; unknown ids and identical specs leave the scene as is. */
export function withOrientation(
  scene: Scene,
  objectId: string,
  change: (spec: OrientationSpec) => OrientationSpec,
): Scene {
  const index = scene.objects.findIndex((o) => o.id === objectId);
  const object = scene.objects[index];
  if (!object) return scene;
  const next = change(object.orientation);
  if (next === object.orientation) return scene;
  const objects = scene.objects.slice();
  objects[index] = { ...object, orientation: next };
  return { ...scene, objects };
}

export const sortKeys = (keys: readonly OrientationKey[]): OrientationKey[] =>
  keys.slice().sort((a, b) => a.frame - b.frame);

/** Add a key, or replace the orientation of the key already at that frame. */
export function putKey(spec: OrientationSpec, key: OrientationKey): OrientationSpec {
  const others = spec.keys.filter((k) => k.frame !== key.frame);
  return { ...spec, keys: sortKeys([...others, key]) };
}

export function removeKey(spec: OrientationSpec, frame: number): OrientationSpec {
  if (!spec.keys.some((k) => k.frame === frame)) return spec;
  return { ...spec, keys: spec.keys.filter((k) => k.frame !== frame) };
}

/**
 * Set key `frame` of object `objectId` to `q` (what the rotate gizmo does); the same scene when
 * the object or the key does not exist or `q` is the key's own value.
 */
export const setObjectKeyRotation = (
  scene: Scene,
  objectId: string,
  frame: number,
  q: Quaternion,
): Scene => withOrientation(scene, objectId, (spec) => setKeyRotation(spec, frame, q));

/** Set the orientation of the key at `frame`; no key there leaves the spec unchanged. */
export function setKeyRotation(
  spec: OrientationSpec,
  frame: number,
  q: Quaternion,
): OrientationSpec {
  const index = spec.keys.findIndex((k) => k.frame === frame);
  const key = spec.keys[index];
  if (!key || sameQuaternion(key.q, q)) return spec;
  const keys = spec.keys.slice();
  keys[index] = { frame, q };
  return { ...spec, keys };
}

/**
 * Move the key at `from` to frame `to`. Null when another key already sits at `to` (the caller
 * tells the user), the unchanged spec when `from` has no key or `from` = `to`.
 */
export function moveKey(spec: OrientationSpec, from: number, to: number): OrientationSpec | null {
  if (from === to) return spec;
  const key = spec.keys.find((k) => k.frame === from);
  if (!key) return spec;
  if (spec.keys.some((k) => k.frame === to)) return null;
  return {
    ...spec,
    keys: sortKeys([...spec.keys.filter((k) => k !== key), { frame: to, q: key.q }]),
  };
}

/** Set one of the spec's plain fields; the same value returns the same spec. */
export function setField<K extends 'mode' | 'method' | 'longPath' | 'ghosts'>(
  spec: OrientationSpec,
  field: K,
  value: OrientationSpec[K],
): OrientationSpec {
  return spec[field] === value ? spec : { ...spec, [field]: value };
}

const sameQuaternion = (a: Quaternion, b: Quaternion): boolean =>
  a[0] === b[0] && a[1] === b[1] && a[2] === b[2] && a[3] === b[3];
