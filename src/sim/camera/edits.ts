/**
 * Camera edits as pure Scene → Scene functions (same value back when nothing changes). One view
 * is shown at a time: showing a camera's view turns the others' off.
 */
import { deepEqual } from '../sharing/compact';
import { SCENE_LIMITS } from '../limits';
import type { CameraSpec, Scene } from '../scene';

/**
 * The first `camera-n` (n = 1, 2, …) not taken: default-scene.ts `nextId`, repeated here because
 * default-scene.ts imports this file for its examples.
 */
function nextCameraId(taken: Iterable<string>): string {
  const used = new Set(taken);
  for (let n = 1; ; n++) if (!used.has(`camera-${n}`)) return `camera-${n}`;
}

/**
 * A camera on `curveId` at constant speed looking at the origin, world up, 50° field of view,
 * its view in the inset. The id is the next free `camera-n`.
 */
export function createCamera(
  curveId: string,
  fields: Partial<Omit<CameraSpec, 'curveId'>> = {},
  takenIds: Iterable<string> = [],
): CameraSpec {
  const id = fields.id ?? nextCameraId(takenIds);
  return {
    id,
    name: fields.name ?? `Camera ${id.replace(/^camera-/, '')}`,
    curveId,
    speed: fields.speed ?? { kind: 'constant' },
    centerOfInterest: fields.centerOfInterest ?? { kind: 'fixed', point: [0, 0, 0] },
    up: fields.up ?? { kind: 'world-y' },
    tiltDegrees: fields.tiltDegrees ?? 0,
    damping: fields.damping ?? 0,
    fovDegrees: fields.fovDegrees ?? 50,
    view: fields.view ?? 'inset',
  };
}

/** Add a camera on a curve (null when the scene holds the most cameras a link may carry). */
export function addCamera(
  scene: Scene,
  curveId: string,
): { readonly scene: Scene; readonly cameraId: string } | null {
  const cameras = scene.cameras ?? [];
  if (cameras.length >= SCENE_LIMITS.cameras) return null;
  const camera = createCamera(
    curveId,
    { view: cameras.some((c) => c.view !== 'off') ? 'off' : 'inset' },
    cameras.map((c) => c.id),
  );
  return { scene: { ...scene, cameras: [...cameras, camera] }, cameraId: camera.id };
}

export function removeCamera(scene: Scene, cameraId: string): Scene {
  const cameras = scene.cameras ?? [];
  if (!cameras.some((c) => c.id === cameraId)) return scene;
  return { ...scene, cameras: cameras.filter((c) => c.id !== cameraId) };
}

/** Change fields of one camera (showing its view turns the others' off). */
export function setCamera(
  scene: Scene,
  cameraId: string,
  change: Partial<Omit<CameraSpec, 'id'>>,
): Scene {
  const cameras = scene.cameras ?? [];
  const camera = cameras.find((c) => c.id === cameraId);
  if (camera === undefined) return scene;
  const next = { ...camera, ...change };
  if (deepEqual(next, camera)) return scene;
  const shows = change.view !== undefined && change.view !== 'off';
  return {
    ...scene,
    cameras: cameras.map((c) =>
      c.id === cameraId ? next : shows && c.view !== 'off' ? { ...c, view: 'off' as const } : c,
    ),
  };
}
