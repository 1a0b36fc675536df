/**
 * The frame lab in the 3D view (issue 10): along the lab's curve, one ribbon (or one row of axis
 * ticks along the normal) per chosen frame method, side by side, and in red the places where the
 * Frenet frame flips or is undefined and where the curvature vector jumps.
 *
 * Method i is drawn in lane i: shifted by i·laneGap along world y (lane 0 on the curve), so the
 * ribbons do not cut through each other. Ribbon vertices are P ± (w/2)·N of the core frames
 * (sim/frames/lab.ts), plus the lane shift. Everything is merged: all ribbons are one Mesh, all
 * ticks one LineSegments, the red stretches one LineSegments and the red points one InstancedMesh
 * (four draw calls whatever the step count). Rebuilt only when the lab's data change (cached per
 * curve and lab value), never per frame.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  DoubleSide,
  Group,
  InstancedMesh,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  SphereGeometry,
} from 'three';
import type { Vec3 } from '../../core/vector';
import {
  FRAME_FLAW_COLOR,
  FRAME_METHOD_COLORS,
  frameLabData,
  type FrameLabData,
} from '../../sim/frames/lab';
import type { FrameLabMethod, Scene } from '../../sim/scene';
import type { SceneLayer } from '../layer';

export interface FrameLabLayer extends SceneLayer {
  /** The ribbon's vertices of one method as drawn (2 per sample: P − w/2·N, P + w/2·N), copies. */
  ribbonVertices(method: FrameLabMethod): Vec3[];
  /** The centres of the red markers (flips, then curvature jumps), copies. */
  markerPositions(): Vec3[];
  /** Ribbon width w and lane gap, scene units (from the curve's length). */
  readonly width: number;
  readonly laneGap: number;
  readonly ribbons: Mesh;
  readonly ticks: LineSegments;
  readonly markers: InstancedMesh;
  readonly stretches: LineSegments;
}

/** Ribbon width as a fraction of the curve's length (clamped to [0.05, 0.6] scene units). */
const WIDTH_FRACTION = 1 / 40;

export function createFrameLabLayer(): FrameLabLayer {
  const object = new Group();
  object.name = 'frame lab';
  const ribbonMaterial = new MeshBasicMaterial({
    vertexColors: true,
    side: DoubleSide,
    transparent: true,
    opacity: 0.85,
  });
  const lineMaterial = new LineBasicMaterial({ vertexColors: true });
  const flawMaterial = new LineBasicMaterial({ color: FRAME_FLAW_COLOR, linewidth: 3 });
  const ribbons = new Mesh(new BufferGeometry(), ribbonMaterial);
  ribbons.name = 'frame lab ribbons';
  const ticks = new LineSegments(new BufferGeometry(), lineMaterial);
  ticks.name = 'frame lab ticks';
  const stretches = new LineSegments(new BufferGeometry(), flawMaterial);
  stretches.name = 'frenet undefined stretches';
  const sphere = new SphereGeometry(1, 12, 8);
  const markerMaterial = new MeshBasicMaterial({ color: FRAME_FLAW_COLOR });
  let markers = new InstancedMesh(sphere, markerMaterial, 1);
  markers.count = 0;
  object.add(ribbons, ticks, stretches, markers);

  let data: FrameLabData | null = null;
  let display: 'ribbons' | 'ticks' = 'ribbons';
  let width = 0;
  let laneGap = 0;
  const vertices = new Map<FrameLabMethod, Float32Array>();
  let markerCentres: Vec3[] = [];

  const laneOf = (i: number): number => i * laneGap;

  function rebuild(next: FrameLabData | null, mode: 'ribbons' | 'ticks'): void {
    data = next;
    display = mode;
    vertices.clear();
    ribbons.geometry.dispose();
    ticks.geometry.dispose();
    stretches.geometry.dispose();
    ribbons.geometry = new BufferGeometry();
    ticks.geometry = new BufferGeometry();
    stretches.geometry = new BufferGeometry();
    markerCentres = [];
    markers.count = 0;
    object.visible = next !== null;
    if (next === null) return;
    width = Math.min(0.6, Math.max(0.05, next.length * WIDTH_FRACTION));
    laneGap = 1.6 * width;
    buildRibbons(next);
    buildTicks(next);
    buildFlaws(next);
    ribbons.visible = mode === 'ribbons';
    ticks.visible = mode === 'ticks';
  }

  function buildRibbons(next: FrameLabData): void {
    const positions: number[] = [];
    const colors: number[] = [];
    const index: number[] = [];
    const color = new Color();
    next.methods.forEach((method, lane) => {
      color.set(FRAME_METHOD_COLORS[method.method]);
      const own = new Float32Array(method.frames.length * 6);
      const base = positions.length / 3;
      method.frames.forEach((f, i) => {
        for (const side of [-0.5, 0.5]) {
          const x = f.position[0] + side * width * f.normal[0];
          const y = f.position[1] + side * width * f.normal[1] + laneOf(lane);
          const z = f.position[2] + side * width * f.normal[2];
          own.set([x, y, z], i * 6 + (side < 0 ? 0 : 3));
          positions.push(x, y, z);
          colors.push(color.r, color.g, color.b);
        }
        if (i > 0) {
          const a = base + 2 * (i - 1);
          index.push(a, a + 1, a + 2, a + 1, a + 3, a + 2);
        }
      });
      vertices.set(method.method, own);
    });
    const geometry = ribbons.geometry;
    geometry.setAttribute('position', new BufferAttribute(new Float32Array(positions), 3));
    geometry.setAttribute('color', new BufferAttribute(new Float32Array(colors), 3));
    geometry.setIndex(index);
  }

  function buildTicks(next: FrameLabData): void {
    const positions: number[] = [];
    const colors: number[] = [];
    const color = new Color();
    next.methods.forEach((method, lane) => {
      color.set(FRAME_METHOD_COLORS[method.method]);
      for (const f of method.frames) {
        const y = laneOf(lane);
        positions.push(f.position[0], f.position[1] + y, f.position[2]);
        positions.push(
          f.position[0] + width * f.normal[0],
          f.position[1] + y + width * f.normal[1],
          f.position[2] + width * f.normal[2],
        );
        colors.push(color.r, color.g, color.b, color.r, color.g, color.b);
      }
    });
    ticks.geometry.setAttribute('position', new BufferAttribute(new Float32Array(positions), 3));
    ticks.geometry.setAttribute('color', new BufferAttribute(new Float32Array(colors), 3));
  }

  function buildFlaws(next: FrameLabData): void {
    const segments: number[] = [];
    for (const stretch of next.undefinedStretches) {
      for (let i = 1; i < stretch.length; i++) segments.push(...stretch[i - 1]!, ...stretch[i]!);
    }
    stretches.geometry.setAttribute('position', new BufferAttribute(new Float32Array(segments), 3));
    markerCentres = [...next.flipPoints, ...next.jumpPoints];
    if (markers.instanceMatrix.count < markerCentres.length) {
      object.remove(markers);
      markers.dispose();
      markers = new InstancedMesh(sphere, markerMaterial, markerCentres.length);
      markers.name = 'frenet flip markers';
      object.add(markers);
    }
    const matrix = new Matrix4();
    const radius = 0.9 * width;
    markerCentres.forEach((p, i) => {
      matrix.makeScale(radius, radius, radius).setPosition(p[0], p[1], p[2]);
      markers.setMatrixAt(i, matrix);
    });
    markers.count = markerCentres.length;
    markers.instanceMatrix.needsUpdate = true;
    markers.frustumCulled = false;
  }
  markers.name = 'frenet flip markers';

  return {
    object,
    get width() {
      return width;
    },
    get laneGap() {
      return laneGap;
    },
    get ribbons() {
      return ribbons;
    },
    get ticks() {
      return ticks;
    },
    get markers() {
      return markers;
    },
    get stretches() {
      return stretches;
    },
    update(scene: Scene) {
      const next = frameLabData(scene);
      const mode = scene.frameLab?.display ?? 'ribbons';
      if (next !== data || mode !== display) rebuild(next, mode);
    },
    ribbonVertices(method) {
      const own = vertices.get(method);
      if (own === undefined) return [];
      const out: Vec3[] = [];
      for (let i = 0; i < own.length; i += 3) out.push([own[i]!, own[i + 1]!, own[i + 2]!]);
      return out;
    },
    markerPositions: () => markerCentres.map((p) => [p[0], p[1], p[2]] as Vec3),
    dispose() {
      ribbons.geometry.dispose();
      ticks.geometry.dispose();
      stretches.geometry.dispose();
      sphere.dispose();
      markers.dispose();
      ribbonMaterial.dispose();
      lineMaterial.dispose();
      flawMaterial.dispose();
      markerMaterial.dispose();
    },
  };
}
