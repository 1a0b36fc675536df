/**
 * The fitting panel's picture in 3D: the scene's timed samples (Pⱼ, tⱼ), the least-squares
 * B-spline P(t) fitted to them, its control points Bᵢ and control polygon, the residuals as
 * short segments from each sample to P(tⱼ), and a marker at P(t) for the current frame (sample
 * times are frames). Nothing is drawn while the scene has no fit or the fit fails (the panel says
 * why); the samples are still shown.
 *
 * Samples and control points are InstancedMeshes (one draw call each); the curve, polygon and
 * residuals are one line object each. Geometry is rebuilt only when `scene.fit` or its fit
 * changes; sizes follow the camera like the beads.
 *
 * The fit comes from a FitTracker (sim/fitting/fit-tracker.ts): a large fit is computed in the
 * heavy-work worker, and until it arrives the layer draws the samples only (`computing()`)
 * while the view keeps rendering; the app redraws when the tracker reports the result.
 */
import {
  BufferGeometry,
  Float32BufferAttribute,
  Group,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  SphereGeometry,
  BoxGeometry,
  type Vector3,
  type PerspectiveCamera,
} from 'three';
import {
  fittedPosition,
  type BSplineFit,
  type BSplineFitSuccess,
} from '../../core/fitting/bspline-fit';
import type { Vec3 } from '../../core/vector';
import { createFitTracker, type FitTracker } from '../../sim/fitting/fit-tracker';
import type { FitSpec, Scene } from '../../sim/scene';
import type { LayerContext, SceneLayer } from '../layer';
import { screenUnit } from '../screen-scale';
import { InstancedPoints } from '../instanced-points';

export const FIT_CURVE_COLOR = '#7048e8';
export const FIT_CONTROL_COLOR = '#212529';
export const FIT_SAMPLE_COLOR = '#f08c00';
export const FIT_RESIDUAL_COLOR = '#c92a2a';
/** Points of the drawn fitted curve. */
const CURVE_POINTS = 400;

export interface FitLayerState {
  /** The fitted curve as drawn (empty when there is no successful fit). */
  readonly curve: readonly Vec3[];
  readonly controlPoints: readonly Vec3[];
  readonly samples: readonly Vec3[];
  /** P(t) at the current frame, or null outside the sample times or without a fit. */
  readonly marker: Vec3 | null;
}

export interface FitLayer extends SceneLayer {
  beforeRender(camera: PerspectiveCamera, target: Vector3): void;
  /** What is drawn now (copies; for tests). */
  state(): FitLayerState;
  /** True while the fit of the scene's samples is being computed in the worker. */
  computing(): boolean;
}

function setLine(geometry: BufferGeometry, points: readonly Vec3[]): void {
  const flat = new Float32Array(points.length * 3);
  points.forEach((p, i) => flat.set(p, i * 3));
  geometry.setAttribute('position', new Float32BufferAttribute(flat, 3));
  geometry.setDrawRange(0, points.length);
  geometry.computeBoundingSphere();
}

/** `fits` defaults to a tracker without a worker (every fit computed on this thread). */
export function createFitLayer(fits: FitTracker = createFitTracker({ work: null })): FitLayer {
  const object = new Group();
  object.name = 'B-spline fit';
  const sphere = new SphereGeometry(1, 12, 8);
  const box = new BoxGeometry(1.6, 1.6, 1.6);
  const samples = new InstancedPoints(object, sphere, FIT_SAMPLE_COLOR, 'fit samples');
  const controls = new InstancedPoints(object, box, FIT_CONTROL_COLOR, 'fit control points');

  const curveGeometry = new BufferGeometry();
  const curveMaterial = new LineBasicMaterial({ color: FIT_CURVE_COLOR });
  const curveLine = new Line(curveGeometry, curveMaterial);
  curveLine.name = 'fitted curve';
  const polygonGeometry = new BufferGeometry();
  const polygonMaterial = new LineDashedMaterial({
    color: FIT_CONTROL_COLOR,
    dashSize: 0.15,
    gapSize: 0.1,
  });
  const polygonLine = new Line(polygonGeometry, polygonMaterial);
  polygonLine.name = 'fit control polygon';
  const residualGeometry = new BufferGeometry();
  const residualMaterial = new LineBasicMaterial({ color: FIT_RESIDUAL_COLOR });
  const residualLines = new LineSegments(residualGeometry, residualMaterial);
  residualLines.name = 'fit residuals';
  const markerMaterial = new MeshBasicMaterial({ color: FIT_CURVE_COLOR });
  const marker = new Mesh(sphere, markerMaterial);
  marker.name = 'fit at the current frame';
  object.add(curveLine, polygonLine, residualLines, marker);

  let spec: FitSpec | null | undefined;
  let shown: BSplineFit | null = null;
  let computing = false;
  let fit: BSplineFitSuccess | null = null;
  let curvePoints: Vec3[] = [];
  let markerPoint: Vec3 | null = null;
  let dirty = true;
  let lastUnit = -1;

  function rebuild(next: FitSpec | null, result: BSplineFit | null): void {
    shown = result;
    fit = result?.ok ? result : null;
    samples.setCentres(next ? next.samples.map((s) => s.p) : []);
    if (fit) {
      const [start, end] = fit.timeRange;
      curvePoints = [];
      for (let i = 0; i <= CURVE_POINTS; i++) {
        curvePoints.push(fittedPosition(fit, start + ((end - start) * i) / CURVE_POINTS));
      }
      controls.setCentres(fit.controlPoints);
      const residualEnds: Vec3[] = [];
      next!.samples.forEach((s) => residualEnds.push(s.p, fittedPosition(fit!, s.t)));
      setLine(residualGeometry, residualEnds);
    } else {
      curvePoints = [];
      controls.setCentres([]);
      setLine(residualGeometry, []);
    }
    setLine(curveGeometry, curvePoints);
    setLine(polygonGeometry, fit ? fit.controlPoints : []);
    polygonLine.computeLineDistances();
    curveLine.visible = polygonLine.visible = residualLines.visible = fit !== null;
    dirty = true;
  }

  function moveMarker(frame: number): void {
    if (!fit || frame < fit.timeRange[0] || frame > fit.timeRange[1]) {
      markerPoint = null;
      marker.visible = false;
      return;
    }
    markerPoint = fittedPosition(fit, frame);
    marker.position.set(markerPoint[0], markerPoint[1], markerPoint[2]);
    marker.visible = true;
  }

  return {
    object,
    update(scene: Scene, frame: number, _context: LayerContext) {
      const state = fits.stateOf(scene.fit);
      computing = state.kind === 'computing';
      const result = state.kind === 'ready' ? state.fit : null;
      if (scene.fit !== spec || result !== shown) {
        spec = scene.fit;
        rebuild(scene.fit, result);
      }
      moveMarker(frame);
    },
    beforeRender(camera: PerspectiveCamera, target: Vector3) {
      const unit = screenUnit(camera, target);
      marker.scale.setScalar(unit * 0.8);
      if (!dirty && unit === lastUnit) return;
      dirty = false;
      lastUnit = unit;
      samples.place(unit * 0.6);
      controls.place(unit * 0.45);
      polygonMaterial.dashSize = unit * 1.2;
      polygonMaterial.gapSize = unit * 0.8;
    },
    state: () => ({
      curve: [...curvePoints],
      controlPoints: fit ? [...fit.controlPoints] : [],
      samples: samples.positions(),
      marker: markerPoint,
    }),
    computing: () => computing,
    dispose() {
      samples.dispose();
      controls.dispose();
      sphere.dispose();
      box.dispose();
      for (const geometry of [curveGeometry, polygonGeometry, residualGeometry]) geometry.dispose();
      for (const material of [curveMaterial, polygonMaterial, residualMaterial, markerMaterial]) {
        material.dispose();
      }
    },
  };
}
