/**
 * The user's curves as the editor shows them: each curve as a line, its control polygon, and a
 * handle per point (one InstancedMesh for all handles, the selected one highlighted). Geometry is
 * rebuilt only when a curve's spec changes (specs are immutable values, so identity says it).
 */
import {
  BufferGeometry,
  Color,
  DynamicDrawUsage,
  Float32BufferAttribute,
  Group,
  InstancedMesh,
  Line,
  LineBasicMaterial,
  LineLoop,
  Matrix4,
  MeshLambertMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
  type PerspectiveCamera,
} from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import type { CurveSpec, Scene } from '../sim/scene';
import { curveOf } from '../sim/build-curve';
import type { LayerContext } from './layer';
import type { CameraAwareLayer } from './viewport';
import { screenUnit } from './screen-scale';

export const CURVE_COLOR = 0x1f2a44;
export const POLYGON_COLOR = 0x8a94a6;
export const HANDLE_COLOR = 0x3a4a6b;
export const SELECTED_HANDLE_COLOR = 0xe0245e;

/** Samples per curve segment for the drawn line; enough that a cubic looks smooth at 4K. */
const SAMPLES_PER_SEGMENT = 48;
const MAX_SAMPLES = 8192;

export interface CurveLayer extends CameraAwareLayer {
  /** Highlights one handle (UI selection, not part of the scene). */
  setSelectedPoint(curveId: string | null, pointIndex: number | null): void;
  /** The drawn sample count of a curve's line (for tests). */
  sampleCount(curveId: string): number;
  /** The drawn samples of a curve's line, x y z per sample (for tests). */
  linePositions(curveId: string): Float32Array;
}

/** The curve is drawn 3 CSS pixels wide, so it reads on a lecture-hall projector. */
const CURVE_WIDTH_PIXELS = 3;

interface CurveVisual {
  spec: CurveSpec;
  readonly line: Line2;
  positions: Float32Array;
  polygon: Line;
  samples: number;
}

const matrix = new Matrix4();
const position = new Vector3();
const scale = new Vector3();
const identity = new Quaternion();
const color = new Color();

function positionsOfCurve(spec: CurveSpec): Float32Array {
  if (spec.points.length === 0) return new Float32Array(0);
  if (spec.points.length === 1) return new Float32Array(spec.points[0]!);
  const curve = curveOf(spec);
  const segments = Math.max(1, spec.points.length - (spec.closed ? 0 : 1));
  const samples = Math.min(MAX_SAMPLES, SAMPLES_PER_SEGMENT * segments);
  const out = new Float32Array((samples + 1) * 3);
  for (let i = 0; i <= samples; i += 1) {
    const p = curve.point(i / samples);
    out[i * 3] = p[0];
    out[i * 3 + 1] = p[1];
    out[i * 3 + 2] = p[2];
  }
  return out;
}

function positionsOfPolygon(spec: CurveSpec): Float32Array {
  const out = new Float32Array(spec.points.length * 3);
  spec.points.forEach((p, i) => out.set(p, i * 3));
  return out;
}

export function createCurveLayer(): CurveLayer {
  const object = new Group();
  object.name = 'curves';
  const visuals = new Map<string, CurveVisual>();
  const lineMaterial = new LineMaterial({ color: CURVE_COLOR, linewidth: CURVE_WIDTH_PIXELS });
  const polygonMaterial = new LineBasicMaterial({
    color: POLYGON_COLOR,
    transparent: true,
    opacity: 0.8,
  });
  const handleGeometry = new SphereGeometry(1, 16, 12);
  const handleMaterial = new MeshLambertMaterial({ color: 0xffffff });
  let handles = new InstancedMesh(handleGeometry, handleMaterial, 16);
  handles.instanceMatrix.setUsage(DynamicDrawUsage);
  handles.name = 'handles';
  handles.frustumCulled = false;
  object.add(handles);

  let scene: Scene | null = null;
  let showPolygon = true;
  let selected: { curveId: string | null; pointIndex: number | null } = {
    curveId: null,
    pointIndex: null,
  };
  let lastUnit = -1;
  let handlesDirty = true;

  const ensureCapacity = (count: number): void => {
    if (count <= handles.instanceMatrix.count) return;
    object.remove(handles);
    handles.dispose();
    handles = new InstancedMesh(handleGeometry, handleMaterial, Math.max(count, handles.count * 2));
    handles.instanceMatrix.setUsage(DynamicDrawUsage);
    handles.name = 'handles';
    handles.frustumCulled = false;
    object.add(handles);
  };

  const refreshHandles = (unit: number): void => {
    if (scene === null) return;
    const total = scene.curves.reduce((n, c) => n + c.points.length, 0);
    ensureCapacity(total);
    let index = 0;
    const size = unit * 0.9;
    for (const curve of scene.curves) {
      curve.points.forEach((p, i) => {
        const isSelected = curve.id === selected.curveId && i === selected.pointIndex;
        const s = isSelected ? size * 1.35 : size;
        position.set(p[0], p[1], p[2]);
        scale.set(s, s, s);
        handles.setMatrixAt(index, matrix.compose(position, identity, scale));
        handles.setColorAt(index, color.setHex(isSelected ? SELECTED_HANDLE_COLOR : HANDLE_COLOR));
        index += 1;
      });
    }
    handles.count = index;
    handles.instanceMatrix.needsUpdate = true;
    if (handles.instanceColor) handles.instanceColor.needsUpdate = true;
  };

  const setGeometry = (line: Line, positions: Float32Array): void => {
    line.geometry.dispose();
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    line.geometry = geometry;
  };

  const syncCurves = (next: Scene): void => {
    const alive = new Set<string>();
    for (const spec of next.curves) {
      alive.add(spec.id);
      let visual = visuals.get(spec.id);
      if (visual === undefined) {
        visual = {
          spec,
          line: new Line2(new LineGeometry(), lineMaterial),
          positions: new Float32Array(0),
          polygon: new Line(new BufferGeometry(), polygonMaterial),
          samples: 0,
        };
        visual.line.name = `curve ${spec.id}`;
        visual.polygon.name = `control polygon ${spec.id}`;
        object.add(visual.line, visual.polygon);
        visuals.set(spec.id, visual);
      } else if (visual.spec === spec) {
        continue;
      }
      visual.spec = spec;
      const curvePositions = positionsOfCurve(spec);
      visual.line.geometry.dispose();
      const geometry = new LineGeometry();
      // Line2 needs at least one segment; a single point has no line to draw.
      if (curvePositions.length >= 6) geometry.setPositions(curvePositions);
      visual.line.geometry = geometry;
      visual.line.visible = curvePositions.length >= 6;
      visual.positions = curvePositions;
      visual.samples = curvePositions.length / 3;
      // A closed curve's polygon closes too: LineLoop draws the last edge back to the start.
      object.remove(visual.polygon);
      visual.polygon.geometry.dispose();
      visual.polygon = spec.closed
        ? new LineLoop(new BufferGeometry(), polygonMaterial)
        : new Line(new BufferGeometry(), polygonMaterial);
      visual.polygon.name = `control polygon ${spec.id}`;
      object.add(visual.polygon);
      setGeometry(visual.polygon, positionsOfPolygon(spec));
    }
    for (const [id, visual] of visuals) {
      if (alive.has(id)) continue;
      object.remove(visual.line, visual.polygon);
      visual.line.geometry.dispose();
      visual.polygon.geometry.dispose();
      visuals.delete(id);
    }
  };

  return {
    object,
    update(next: Scene, _frame: number, _context: LayerContext) {
      if (next === scene) return;
      const curvesChanged = scene === null || next.curves !== scene.curves;
      scene = next;
      if (curvesChanged) {
        syncCurves(next);
        handlesDirty = true;
      }
      showPolygon = next.view.controlPolygon;
      for (const visual of visuals.values()) {
        visual.polygon.visible = showPolygon && visual.spec.points.length > 1;
      }
    },
    setSelectedPoint(curveId, pointIndex) {
      if (selected.curveId === curveId && selected.pointIndex === pointIndex) return;
      selected = { curveId, pointIndex };
      handlesDirty = true;
    },
    sampleCount: (curveId) => visuals.get(curveId)?.samples ?? 0,
    linePositions: (curveId) => visuals.get(curveId)?.positions ?? new Float32Array(0),
    beforeRender(camera: PerspectiveCamera, target: Vector3) {
      const unit = screenUnit(camera, target);
      if (!handlesDirty && unit === lastUnit) return;
      lastUnit = unit;
      handlesDirty = false;
      refreshHandles(unit);
    },
    dispose() {
      for (const visual of visuals.values()) {
        visual.line.geometry.dispose();
        visual.polygon.geometry.dispose();
      }
      lineMaterial.dispose();
      polygonMaterial.dispose();
      handleGeometry.dispose();
      handleMaterial.dispose();
      handles.dispose();
    },
  };
}
