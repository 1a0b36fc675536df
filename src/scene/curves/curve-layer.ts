/**
 * The user's curves as the editor shows them: each curve as a line, its control polygon, and a
 * handle per point (one InstancedMesh for all handles, the selected one highlighted). Geometry is
 * rebuilt only when a curve's spec changes (specs are immutable values, so identity says it).
 *
 * Every Hermite curve also shows its tangents, given or derived: a short line from each point Pᵢ
 * to a tangent handle at Pᵢ + Tᵢ/3 (smaller diamonds in another colour, one more InstancedMesh).
 * That tip is the Bézier-equivalent control point: the Hermite segment from P₀ to P₁ with
 * tangents T₀, T₁ is the cubic Bézier with control points P₀, P₀ + T₀/3, P₁ − T₁/3, P₁ (both
 * have P(0) = P₀, P(1) = P₁, P′(0) = 3(B₁ − B₀) = T₀ and P′(1) = 3(B₃ − B₂) = T₁, and a cubic is
 * fixed by these four), so the handle's distance from its point is a third of the tangent's
 * length, the distance the Bézier control polygon shows. All Hermite curves rather than only the
 * selected one: the tangents are the curve's data just as its points are (whose handles are
 * shown on every curve), so the picture matches the lecture's and a handle can be grabbed
 * without selecting its curve first.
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
  LineSegments,
  Matrix4,
  MeshLambertMaterial,
  OctahedronGeometry,
  Quaternion,
  SphereGeometry,
  Vector3,
  type PerspectiveCamera,
} from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { hermiteTangentsOf } from '../../core/curves/spline';
import type { Vec3 } from '../../core/vector';
import type { CurveSpec, Scene } from '../../sim/scene';
import { curveOf } from '../../sim/build-curve';
import type { LayerContext } from '../layer';
import type { CameraAwareLayer } from '../viewport';
import { screenUnit } from '../screen-scale';

export const CURVE_COLOR = 0x1f2a44;
/**
 * The control polygon, drawn opaque: 0x8a94a6 at 80 % over the background, the colour it had as
 * a translucent line. Opaque and vertex-coloured like the grid and the axes, the polygon and the
 * tangent lines use the grid's shader program: one program fewer to compile before the first
 * frame (issue 9 §3).
 */
export const POLYGON_COLOR = 0x9fa7b6;
export const HANDLE_COLOR = 0x3a4a6b;
export const SELECTED_HANDLE_COLOR = 0xe0245e;
export const TANGENT_COLOR = 0x0f8a66;
export const SELECTED_TANGENT_COLOR = 0xe0245e;

/** A tangent handle is this fraction of a point handle's size (a smaller target, on purpose). */
const TANGENT_HANDLE_SIZE = 0.8;

/** Where the tangent handle of point p with tangent t sits: p + t/3, the Bézier control point. */
export function tangentHandle(point: Vec3, tangent: Vec3): Vec3 {
  return [point[0] + tangent[0] / 3, point[1] + tangent[1] / 3, point[2] + tangent[2] / 3];
}

/**
 * The tangent handles a curve shows, one per point in point order: for a Hermite curve with two
 * or more points, Pᵢ + Tᵢ/3 with the tangents it is drawn with (given or derived, core
 * `hermiteTangentsOf`); none for another family or a single point (whose tangent is ignored).
 */
export function tangentHandlesOf(spec: CurveSpec): readonly Vec3[] {
  if (spec.type !== 'hermite' || spec.points.length < 2) return [];
  const tangents = hermiteTangentsOf(spec);
  return spec.points.map((p, i) => tangentHandle(p, tangents[i]!));
}

/** Samples per curve segment for the drawn line; enough that a cubic looks smooth at 4K. */
const SAMPLES_PER_SEGMENT = 48;
const MAX_SAMPLES = 8192;

/**
 * Line samples (segments of the drawn polyline) of a curve. A piecewise curve gets
 * SAMPLES_PER_SEGMENT per segment. One Bézier of degree d ('single' mode, d = n − 1, one more
 * when closed) is one segment, however many points it has: its basis functions B_{i,d}(u) have
 * width ~ √(u(1 − u)/d), so its features are ~1/√d wide in u and it gets 48·⌈√d⌉ samples, not
 * 48·d (each sample is an O(d²) de Casteljau evaluation, so that was O(d³) per redraw: degree 40
 * drew 1,920 samples, now 336). Chord error (largest distance from the curve to its polyline),
 * measured on zigzag, spiral and random control points up to degree 40: at most 1/1,000 of the
 * control points' extent (worst 9.6e-4, a 41-point spiral), under a pixel when the curve spans a
 * 1,000-pixel view (tests/browser/scene/curves/curve-layer.test.ts).
 */
export function lineSamplesOf(spec: CurveSpec): number {
  const n = spec.points.length;
  if (spec.type === 'bezier' && spec.bezier.mode === 'single') {
    const degree = Math.max(1, n - 1 + (spec.closed ? 1 : 0));
    return Math.min(MAX_SAMPLES, SAMPLES_PER_SEGMENT * Math.ceil(Math.sqrt(degree)));
  }
  const segments = Math.max(1, n - (spec.closed ? 0 : 1));
  return Math.min(MAX_SAMPLES, SAMPLES_PER_SEGMENT * segments);
}

export interface CurveLayer extends CameraAwareLayer {
  /** Highlights one handle (UI selection, not part of the scene). */
  setSelectedPoint(curveId: string | null, pointIndex: number | null): void;
  /** The drawn sample count of a curve's line (for tests). */
  sampleCount(curveId: string): number;
  /** The drawn samples of a curve's line, x y z per sample (for tests). */
  linePositions(curveId: string): Float32Array;
  /**
   * Which curve and point instance `instance` of the mesh 'tangent handles' shows, as of the
   * last render (for tests and checks), or null past the drawn count.
   */
  tangentHandleAt(instance: number): { curveId: string; pointIndex: number } | null;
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
  const samples = lineSamplesOf(spec);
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
  // Colours per vertex (white material), as GridHelper and AxesHelper draw: one program for all.
  const polygonMaterial = new LineBasicMaterial({ vertexColors: true, toneMapped: false });
  const handleGeometry = new SphereGeometry(1, 16, 12);
  const tangentHandleGeometry = new OctahedronGeometry(1);
  const handleMaterial = new MeshLambertMaterial({ color: 0xffffff });
  const tangentLineMaterial = polygonMaterial;
  const instances = (geometry: BufferGeometry, name: string, capacity: number): InstancedMesh => {
    const mesh = new InstancedMesh(geometry, handleMaterial, capacity);
    mesh.instanceMatrix.setUsage(DynamicDrawUsage);
    mesh.name = name;
    mesh.frustumCulled = false;
    object.add(mesh);
    return mesh;
  };
  let handles = instances(handleGeometry, 'handles', 16);
  let tangentHandles = instances(tangentHandleGeometry, 'tangent handles', 16);
  /** The curve and point of each tangent handle instance, in instance order. */
  let tangentOwners: { curveId: string; pointIndex: number }[] = [];
  const tangentLines = new LineSegments(new BufferGeometry(), tangentLineMaterial);
  tangentLines.name = 'tangent lines';
  tangentLines.frustumCulled = false;
  object.add(tangentLines);

  let scene: Scene | null = null;
  let showPolygon = true;
  let selected: { curveId: string | null; pointIndex: number | null } = {
    curveId: null,
    pointIndex: null,
  };
  let lastUnit = -1;
  let handlesDirty = true;

  /** The mesh, or a bigger one in its place when it holds fewer than `count` instances. */
  const withCapacity = (mesh: InstancedMesh, count: number): InstancedMesh => {
    const capacity = mesh.instanceMatrix.count;
    if (count <= capacity) return mesh;
    object.remove(mesh);
    mesh.dispose();
    return instances(mesh.geometry, mesh.name, Math.max(count, capacity * 2));
  };

  const refreshHandles = (unit: number): void => {
    if (scene === null) return;
    const total = scene.curves.reduce((n, c) => n + c.points.length, 0);
    handles = withCapacity(handles, total);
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

    const tips = scene.curves.map(tangentHandlesOf);
    tangentHandles = withCapacity(
      tangentHandles,
      tips.reduce((n, t) => n + t.length, 0),
    );
    tangentOwners = [];
    const tangentSize = size * TANGENT_HANDLE_SIZE;
    scene.curves.forEach((curve, c) => {
      tips[c]!.forEach((tip, i) => {
        const isSelected = curve.id === selected.curveId && i === selected.pointIndex;
        const s = isSelected ? tangentSize * 1.35 : tangentSize;
        position.set(tip[0], tip[1], tip[2]);
        scale.set(s, s, s);
        tangentHandles.setMatrixAt(tangentOwners.length, matrix.compose(position, identity, scale));
        tangentHandles.setColorAt(
          tangentOwners.length,
          color.setHex(isSelected ? SELECTED_TANGENT_COLOR : TANGENT_COLOR),
        );
        tangentOwners.push({ curveId: curve.id, pointIndex: i });
      });
    });
    tangentHandles.count = tangentOwners.length;
    tangentHandles.instanceMatrix.needsUpdate = true;
    if (tangentHandles.instanceColor) tangentHandles.instanceColor.needsUpdate = true;
  };

  /** One segment Pᵢ → Pᵢ + Tᵢ/3 per tangent handle of every Hermite curve. */
  const syncTangentLines = (next: Scene): void => {
    const segments: number[] = [];
    for (const curve of next.curves) {
      tangentHandlesOf(curve).forEach((tip, i) => segments.push(...curve.points[i]!, ...tip));
    }
    setGeometry(tangentLines, new Float32Array(segments), TANGENT_COLOR);
    tangentLines.visible = segments.length > 0;
  };

  /** Positions, and `hex` as every vertex's colour. */
  const setGeometry = (line: Line, positions: Float32Array, hex: number): void => {
    line.geometry.dispose();
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    color.setHex(hex);
    const colors = new Float32Array(positions.length);
    for (let i = 0; i < colors.length; i += 3) {
      colors[i] = color.r;
      colors[i + 1] = color.g;
      colors[i + 2] = color.b;
    }
    geometry.setAttribute('color', new Float32BufferAttribute(colors, 3));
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
      setGeometry(visual.polygon, positionsOfPolygon(spec), POLYGON_COLOR);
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
        syncTangentLines(next);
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
    tangentHandleAt: (instance) => tangentOwners[instance] ?? null,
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
      tangentLines.geometry.dispose();
      handleGeometry.dispose();
      tangentHandleGeometry.dispose();
      handleMaterial.dispose();
      handles.dispose();
      tangentHandles.dispose();
    },
  };
}
