/**
 * The Surface panel's picture in 3D: the height field y = f(x, z) as a shaded mesh (a
 * MESH_SIZE × MESH_SIZE grid of its exact heights, with its exact normals from the gradient),
 * contour lines (sim/surface/contours.ts, lifted a hair above the mesh so they are not hidden in
 * it), A and B as spheres, and each shown path (plane cut, valley, greedy, geodesic) as a line
 * in its colour. Geometry is rebuilt only when `scene.surface` changes, and once more when its
 * paths arrive from the heavy-work worker (sim/surface/paths-tracker.ts; until then the mesh,
 * contours, A and B are drawn without paths). `pick` turns a pointer
 * ray into the (x, z) of the mesh point under it, for picking A and B with a click.
 */
import {
  BufferGeometry,
  DoubleSide,
  Float32BufferAttribute,
  Group,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshLambertMaterial,
  SphereGeometry,
  type PerspectiveCamera,
  type Raycaster,
  type Vector3,
} from 'three';
import { sampleGrid } from '../../core/surface/grid';
import { surfaceNormal, type HeightField } from '../../core/surface/height-field';
import type { Vec3 } from '../../core/vector';
import type { Scene, SurfacePathKind, SurfaceSceneSpec } from '../../sim/scene';
import { contourLevels, contourSegments } from '../../sim/surface/contours';
import {
  pathOf,
  SURFACE_PATH_COLORS,
  SURFACE_PATH_KINDS,
  surfaceOf,
} from '../../sim/surface/edits';
import {
  sharedSurfacePathsTracker,
  type SurfacePathsTracker,
} from '../../sim/surface/paths-tracker';
import type { LayerContext, SceneLayer } from '../layer';
import { screenUnit } from '../screen-scale';

/** Vertices per side of the drawn mesh (65 × 65 = 4,225 vertices, 8,192 triangles). */
export const MESH_SIZE = 65;
const CONTOUR_LEVELS = 12;
const SURFACE_COLOR = '#9ec5a8';
const CONTOUR_COLOR = '#2b4a33';
/** Lines are drawn this far above the mesh (scene units) so depth testing keeps them visible. */
const LIFT = 0.01;

export interface SurfaceLayerState {
  /** Mesh vertex positions as drawn (x, y, z each). */
  readonly vertices: Float32Array;
  readonly contourSegments: number;
  /** Each shown path's polyline as drawn (without the lift). */
  readonly paths: Partial<Record<SurfacePathKind, readonly Vec3[]>>;
  readonly a: Vec3 | null;
  readonly b: Vec3 | null;
}

export interface SurfaceLayer extends SceneLayer {
  beforeRender(camera: PerspectiveCamera, target: Vector3): void;
  /** (x, z) of the mesh point under the ray, or null. */
  pick(raycaster: Raycaster): readonly [number, number] | null;
  state(): SurfaceLayerState;
}

function lineGeometry(points: readonly Vec3[], lift = 0): BufferGeometry {
  const flat = new Float32Array(points.length * 3);
  points.forEach((p, i) => flat.set([p[0], p[1] + lift, p[2]], i * 3));
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(flat, 3));
  return geometry;
}

/** A geometry with an empty position attribute (three.js reads it for bounds). */
function emptyGeometry(): BufferGeometry {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute([], 3));
  return geometry;
}

function meshGeometry(surface: HeightField): BufferGeometry {
  const grid = sampleGrid(surface, MESH_SIZE, MESH_SIZE);
  const n = MESH_SIZE;
  const positions = new Float32Array(n * n * 3);
  const normals = new Float32Array(n * n * 3);
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const v = j * n + i;
      const x = grid.minX + i * grid.dx;
      const z = grid.minZ + j * grid.dz;
      positions.set([x, grid.heights[v]!, z], v * 3);
      normals.set(surfaceNormal(surface, x, z), v * 3);
    }
  }
  const index: number[] = [];
  for (let j = 0; j + 1 < n; j++) {
    for (let i = 0; i + 1 < n; i++) {
      const v = j * n + i;
      index.push(v, v + n, v + 1, v + 1, v + n, v + n + 1);
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  geometry.setAttribute('normal', new Float32BufferAttribute(normals, 3));
  geometry.setIndex(index);
  geometry.computeBoundingSphere();
  return geometry;
}

export function createSurfaceLayer(
  tracker: SurfacePathsTracker = sharedSurfacePathsTracker(),
): SurfaceLayer {
  const object = new Group();
  object.name = 'surface';
  const meshMaterial = new MeshLambertMaterial({ color: SURFACE_COLOR, side: DoubleSide });
  const mesh = new Mesh(emptyGeometry(), meshMaterial);
  mesh.name = 'surface mesh';
  const contours = new LineSegments(
    emptyGeometry(),
    new LineBasicMaterial({ color: CONTOUR_COLOR, transparent: true, opacity: 0.55 }),
  );
  const paths = new Group();
  const sphere = new SphereGeometry(1, 16, 10);
  const markerA = new Mesh(sphere, new MeshLambertMaterial({ color: '#2f9e44' }));
  const markerB = new Mesh(sphere, new MeshLambertMaterial({ color: '#c92a2a' }));
  markerA.name = 'A';
  markerB.name = 'B';
  object.add(mesh, contours, paths, markerA, markerB);
  object.visible = false;

  let shown: SurfaceSceneSpec | null | undefined;
  let drawnSurface: SurfaceSceneSpec['surface'] | null = null;
  let drawn: SurfaceLayerState = {
    vertices: new Float32Array(0),
    contourSegments: 0,
    paths: {},
    a: null,
    b: null,
  };

  function clearPaths(): void {
    for (const child of paths.children) {
      (child as Line).geometry.dispose();
      ((child as Line).material as LineBasicMaterial).dispose();
    }
    paths.clear();
  }

  function rebuild(spec: SurfaceSceneSpec | null): void {
    clearPaths();
    const surface = spec ? surfaceOf(spec.surface) : null;
    if (!spec || !surface || !surface.ok) {
      object.visible = false;
      drawnSurface = null;
      drawn = { vertices: new Float32Array(0), contourSegments: 0, paths: {}, a: null, b: null };
      return;
    }
    object.visible = true;
    const field = surface.surface;
    if (drawnSurface !== spec.surface) {
      mesh.geometry.dispose();
      mesh.geometry = meshGeometry(field);
      const grid = sampleGrid(field, MESH_SIZE, MESH_SIZE);
      contours.geometry.dispose();
      contours.geometry = lineGeometry(
        contourSegments(grid, contourLevels(grid, CONTOUR_LEVELS)),
        LIFT,
      );
      drawnSurface = spec.surface;
    }
    const a: Vec3 = [spec.a[0], field.height(spec.a[0], spec.a[1]), spec.a[1]];
    const b: Vec3 = [spec.b[0], field.height(spec.b[0], spec.b[1]), spec.b[1]];
    markerA.position.set(a[0], a[1], a[2]);
    markerB.position.set(b[0], b[1], b[2]);
    const state = tracker.stateOf(spec);
    const outcome = state.kind === 'ready' ? state.outcome : null;
    const drawnPaths: Partial<Record<SurfacePathKind, readonly Vec3[]>> = {};
    if (outcome?.ok) {
      for (const kind of SURFACE_PATH_KINDS) {
        if (!spec.paths.includes(kind)) continue;
        const path = pathOf(outcome.paths, kind);
        if (typeof path === 'string') continue;
        const line = new Line(
          lineGeometry(path.points, 2 * LIFT),
          new LineBasicMaterial({ color: SURFACE_PATH_COLORS[kind] }),
        );
        line.name = `surface path ${kind}`;
        paths.add(line);
        drawnPaths[kind] = path.points;
      }
    }
    const vertices = mesh.geometry.getAttribute('position').array as Float32Array;
    drawn = {
      vertices,
      contourSegments: contours.geometry.getAttribute('position').count / 2,
      paths: drawnPaths,
      a,
      b,
    };
  }

  // A finished job for the surface on show: draw its paths.
  const unTracker = tracker.subscribe((state) => {
    if (state.kind === 'ready' && shown !== undefined && state.spec === shown) rebuild(shown);
  });

  return {
    object,
    update(scene: Scene, _frame: number, _context: LayerContext) {
      const spec = scene.surface ?? null;
      if (spec === shown) return;
      shown = spec;
      rebuild(spec);
    },
    beforeRender(camera, target) {
      const radius = 0.6 * screenUnit(camera, target);
      markerA.scale.setScalar(radius);
      markerB.scale.setScalar(radius);
    },
    pick(raycaster) {
      if (!object.visible) return null;
      const hit = raycaster.intersectObject(mesh, false)[0];
      return hit ? [hit.point.x, hit.point.z] : null;
    },
    state: () => drawn,
    dispose() {
      unTracker();
      clearPaths();
      mesh.geometry.dispose();
      meshMaterial.dispose();
      contours.geometry.dispose();
      sphere.dispose();
    },
  };
}
