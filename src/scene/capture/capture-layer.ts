/**
 * The Capture panel's picture in 3D: the raw samples as instanced dots (one draw call for
 * thousands), the truth of a generated capture as a thin grey line, and each smoother's output
 * as a line in its colour, side by side. Rebuilt only when `scene.capture` changes; dot sizes
 * follow the camera like the beads.
 */
import {
  BufferGeometry,
  Float32BufferAttribute,
  Group,
  Line,
  LineBasicMaterial,
  SphereGeometry,
  type PerspectiveCamera,
  type Vector3,
} from 'three';
import type { Vec3 } from '../../core/vector';
import { captureData, smootherResults } from '../../sim/capture/edits';
import type { CaptureSpec, Scene } from '../../sim/scene';
import { InstancedPoints } from '../instanced-points';
import type { LayerContext, SceneLayer } from '../layer';
import { screenUnit } from '../screen-scale';

export const RAW_SAMPLE_COLOR = '#495057';
const TRUTH_COLOR = '#adb5bd';

export interface CaptureLayerState {
  readonly raw: readonly Vec3[];
  readonly truth: readonly Vec3[];
  /** Each smoother's drawn line by smoother id. */
  readonly smoothed: Readonly<Record<string, readonly Vec3[]>>;
}

export interface CaptureLayer extends SceneLayer {
  beforeRender(camera: PerspectiveCamera, target: Vector3): void;
  state(): CaptureLayerState;
}

function line(points: readonly Vec3[], color: string, name: string): Line {
  const flat = new Float32Array(points.length * 3);
  points.forEach((p, i) => flat.set(p, i * 3));
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(flat, 3));
  const result = new Line(geometry, new LineBasicMaterial({ color }));
  result.name = name;
  return result;
}

export function createCaptureLayer(): CaptureLayer {
  const object = new Group();
  object.name = 'capture';
  const lines = new Group();
  object.add(lines);
  const dot = new SphereGeometry(1, 8, 6);
  const raw = new InstancedPoints(object, dot, RAW_SAMPLE_COLOR, 'capture samples');
  let shown: CaptureSpec | null | undefined;
  let drawn: CaptureLayerState = { raw: [], truth: [], smoothed: {} };

  function clear(): void {
    for (const child of lines.children) {
      (child as Line).geometry.dispose();
      ((child as Line).material as LineBasicMaterial).dispose();
    }
    lines.clear();
  }

  function rebuild(capture: CaptureSpec | null): void {
    clear();
    if (!capture) {
      raw.setCentres([]);
      drawn = { raw: [], truth: [], smoothed: {} };
      return;
    }
    const data = captureData(capture);
    raw.setCentres(data.points);
    const truth = data.truth ?? [];
    if (truth.length > 1) lines.add(line(truth, TRUTH_COLOR, 'capture truth'));
    const smoothed: Record<string, readonly Vec3[]> = {};
    for (const result of smootherResults(capture)) {
      if (!result.outcome.ok) continue;
      const points = result.outcome.smoothing.points;
      lines.add(line(points, result.smoother.color, `smoothed ${result.smoother.id}`));
      smoothed[result.smoother.id] = points;
    }
    drawn = { raw: data.points, truth, smoothed };
  }

  return {
    object,
    update(scene: Scene, _frame: number, _context: LayerContext) {
      const capture = scene.capture ?? null;
      if (capture === shown) return;
      shown = capture;
      rebuild(capture);
    },
    beforeRender(camera, target) {
      raw.place(0.25 * screenUnit(camera, target));
    },
    state: () => drawn,
    dispose() {
      clear();
      raw.dispose();
      dot.dispose();
    },
  };
}
