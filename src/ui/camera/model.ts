/**
 * The Camera panel's view model (plain TypeScript, tested in Node): the cameras, the chosen one's
 * modes and options, its status at the current frame in words (the core's fallbacks: "view along
 * up — keeping the previous roll"), and the view's angular speed (°/s) over time for every camera
 * (the fly-near effect; the chosen one drawn wider), with the chosen one's peak.
 */
import { angularSpeedSeries, CAMERA_STATUS_TEXT, evaluateCamera } from '../../sim/camera/evaluate';
import type { CameraSpec, Scene } from '../../sim/scene';
import type { PlotSeries } from '../plot/plot';

export const CAMERA_COLORS = ['#3d405b', '#e07a5f', '#81b29a', '#f2cc8f', '#5c6bc0', '#a23b72'];

export const COI_CHOICES = [
  { value: 'fixed', label: 'a fixed point' },
  { value: 'object', label: 'an object' },
  { value: 'ahead', label: 'a point ahead (δs)' },
  { value: 'barycenter', label: 'barycenter of K points ahead' },
  { value: 'path', label: 'a COI path' },
] as const;

export const UP_CHOICES = [
  { value: 'world-y', label: 'world y' },
  { value: 'vector', label: 'a given vector' },
  { value: 'path', label: 'an up path' },
] as const;

export const VIEW_CHOICES = [
  { value: 'off', label: 'not shown' },
  { value: 'inset', label: 'inset (picture in picture)' },
  { value: 'main', label: 'main view' },
] as const;

export interface CameraPanelModel {
  readonly cameras: readonly { id: string; name: string }[];
  readonly camera: CameraSpec | null;
  readonly status: string;
  readonly statusOk: boolean;
  readonly curves: readonly { id: string; name: string }[];
  readonly objects: readonly { id: string; name: string }[];
  readonly angularSpeed: readonly PlotSeries[];
  /** "peak 123.4 °/s at 2.10 s" for the chosen camera. */
  readonly peak: string;
}

export function cameraPanelModel(
  scene: Scene,
  selectedCameraId: string | null,
  frame: number,
): CameraPanelModel {
  const cameras = scene.cameras ?? [];
  const camera = cameras.find((c) => c.id === selectedCameraId) ?? cameras[0] ?? null;
  const evaluated = camera ? evaluateCamera(scene, camera, frame) : null;
  const angularSpeed = cameras.map((c, i) => ({
    id: c.id,
    label: c.name,
    color: CAMERA_COLORS[i % CAMERA_COLORS.length]!,
    width: c === camera ? 3 : 1.5,
    points: angularSpeedSeries(scene, c).map((p) => [p.time, p.degreesPerSecond] as const),
  }));
  let peak = '';
  if (camera) {
    const series = angularSpeedSeries(scene, camera);
    const top = series.reduce(
      (best, p) => (p.degreesPerSecond > best.degreesPerSecond ? p : best),
      series[0] ?? { time: 0, degreesPerSecond: 0 },
    );
    peak = `peak ${top.degreesPerSecond.toFixed(1)} °/s at ${top.time.toFixed(2)} s`;
  }
  return {
    cameras: cameras.map((c) => ({ id: c.id, name: c.name })),
    camera,
    status: evaluated ? CAMERA_STATUS_TEXT[evaluated.status] : '',
    statusOk: evaluated?.status === 'ok',
    curves: scene.curves.map((c) => ({ id: c.id, name: c.name })),
    objects: scene.objects.map((o) => ({ id: o.id, name: o.name })),
    angularSpeed,
    peak,
  };
}

/** The default COI of a kind, keeping what can be kept from the current one. */
export function centerOfInterestOfKind(
  kind: CameraSpec['centerOfInterest']['kind'],
  scene: Scene,
): CameraSpec['centerOfInterest'] {
  switch (kind) {
    case 'fixed':
      return { kind, point: [0, 0, 0] };
    case 'object':
      return { kind, objectId: scene.objects[0]?.id ?? '' };
    case 'ahead':
      return { kind, lookAhead: 1 };
    case 'barycenter':
      return { kind, spacing: 0.5, count: 6 };
    case 'path':
      return { kind, curveId: scene.curves[0]?.id ?? '', speed: { kind: 'sine' } };
  }
}

export function upOfKind(kind: CameraSpec['up']['kind'], scene: Scene): CameraSpec['up'] {
  if (kind === 'world-y') return { kind };
  if (kind === 'vector') return { kind, up: [0, 1, 0] };
  return { kind, curveId: scene.curves[0]?.id ?? '' };
}
