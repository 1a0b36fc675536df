/**
 * The sample scenes of issue 10 (frames along a path, banking, cameras with a center of
 * interest), listed in the examples menu by default-scene.ts `sampleScenes`. A function, not a
 * constant: default-scene.ts calls it while building its list (this module imports its
 * constructors, so nothing here may run at import time).
 */
import type { Vec3 } from '../../core/vector';
import { createCamera } from '../camera/edits';
import {
  createCurveSpec,
  createObject,
  createScene,
  DEFAULT_VIEW,
  type SampleScene,
} from '../default-scene';
import type { CameraSpec, FrameLabSpec, FrameSpec, Scene } from '../scene';
import { DEFAULT_FRAME_SPEC } from './edits';

const frame = (change: Partial<FrameSpec>): FrameSpec => ({ ...DEFAULT_FRAME_SPEC, ...change });
const lab = (curveId: string, change: Partial<FrameLabSpec> = {}): FrameLabSpec => ({
  curveId,
  methods: ['frenet', 'rotation-method', 'rotation-minimizing'],
  display: 'ribbons',
  steps: 96,
  ...change,
});
const view = (position: Vec3, target: Vec3 = [0, 0, 0]): Scene['view'] => ({
  ...DEFAULT_VIEW,
  beads: { ...DEFAULT_VIEW.beads, count: 0 },
  camera: { position, target },
});

function sCurve(): Scene {
  const curve = createCurveSpec({
    name: 'S-curve',
    type: 'bezier',
    bezier: { mode: 'single' },
    points: [
      [-4, 0, 0],
      [0, 0, 5],
      [0, 0, -5],
      [4, 0, 0],
    ],
  });
  return createScene({
    title: 'Frenet flips at an inflection',
    notes:
      'A planar S-curve. The Frenet normal points to the centre of curvature, which changes ' +
      'sides at the inflection: the frame flips by 180° there (red). The rotation-minimizing ' +
      'frame does not.',
    curves: [curve],
    objects: [createObject(curve.id, { shape: 'plane', frame: frame({ mode: 'frenet' }) })],
    frameLab: lab(curve.id),
    view: view([0, 8, 7]),
  });
}

function straightRun(): Scene {
  const curve = createCurveSpec({
    name: 'Bend, straight, bend',
    points: [
      [-5, 2, 0],
      [-3, 0, 0],
      [-1, 0, 0],
      [1, 0, 0],
      [3, 0, 0],
      [5, 0, -2],
    ],
  });
  return createScene({
    title: 'Frenet on a straight run',
    notes:
      'Between the bends the curve is straight: P′ × P″ = 0 and the Frenet frame is undefined ' +
      '(red). The lecture’s fix interpolates the twist between the frames at both ends.',
    curves: [curve],
    objects: [createObject(curve.id, { shape: 'plane', frame: frame({ mode: 'frenet' }) })],
    frameLab: lab(curve.id),
    view: view([0, 6, 9]),
  });
}

function twoCircles(): Scene {
  const m = 3.31; // Hermite tangents of a quarter circle of radius 2 (3 · 0.5523 · 2)
  const curve = createCurveSpec({
    name: 'Two semicircles',
    type: 'hermite',
    points: [
      [-4, 0, 0],
      [-2, 0, 2],
      [0, 0, 0],
      [2, 0, -2],
      [4, 0, 0],
    ],
    tangents: [
      [0, 0, m],
      [m, 0, 0],
      [0, 0, -m],
      [m, 0, 0],
      [0, 0, m],
    ],
  });
  return createScene({
    title: 'Circle into circle',
    notes:
      'Two semicircles joined with a common tangent: the curvature vector switches from one ' +
      'centre to the other at the joint, and the Frenet frame turns by 180° at once.',
    curves: [curve],
    objects: [createObject(curve.id, { shape: 'plane', frame: frame({ mode: 'frenet' }) })],
    frameLab: lab(curve.id),
    view: view([0, 8, 6]),
  });
}

function knot(): Scene {
  const points: Vec3[] = [];
  for (let i = 0; i < 12; i++) {
    const t = (i / 12) * 2 * Math.PI;
    const r = 2 + Math.cos(3 * t);
    points.push([
      Math.round(100 * r * Math.cos(2 * t)) / 100,
      Math.round(100 * Math.sin(3 * t)) / 100,
      Math.round(100 * r * Math.sin(2 * t)) / 100,
    ]);
  }
  const curve = createCurveSpec({ name: 'Trefoil', type: 'bspline', points, closed: true });
  return createScene({
    title: 'A closed knot and its seam',
    notes:
      'A rotation-minimizing frame does not close on a closed curve: after one lap it is turned ' +
      'by the seam angle. Spread by arc length, the seam closes.',
    curves: [curve],
    objects: [createObject(curve.id, { frame: frame({ mode: 'rotation-minimizing' }) })],
    frameLab: lab(curve.id, { methods: ['rotation-method', 'rotation-minimizing', 'up-vector'] }),
    view: view([0, 9, 7]),
  });
}

function coaster(): Scene {
  const curve = createCurveSpec({
    name: 'Coaster',
    closed: true,
    points: [
      [-6, 1, 0],
      [-4, 3, -3],
      [0, 1, -4],
      [4, 2, -3],
      [6, 0.5, 0],
      [3, 2.5, 3],
      [0, 0.5, 2],
      [-3, 1.5, 3.5],
    ],
  });
  return createScene({
    title: 'A roller coaster with banking',
    notes:
      'The car banks into each turn: tan φ = v²κ/g at its real speed, limited to 60°, with a ' +
      'look-ahead so it leans before the turn begins.',
    curves: [curve],
    objects: [
      createObject(curve.id, {
        shape: 'box',
        frame: frame({
          mode: 'banked',
          bank: { scale: 1, limitDegrees: 60, direction: 'inward', lookAhead: 1 },
        }),
      }),
    ],
    timeline: { frames: 240, fps: 30, loop: true, frame: 0 },
    view: view([0, 10, 10]),
  });
}

function arena(): Scene {
  const ring: Vec3[] = [];
  for (let i = 0; i < 8; i++) {
    const a = (i / 8) * 2 * Math.PI;
    ring.push([Math.round(600 * Math.cos(a)) / 100, 2, Math.round(600 * Math.sin(a)) / 100]);
  }
  const track = createCurveSpec({ id: 'curve-1', name: 'Camera ring', points: ring, closed: true });
  const runner = createCurveSpec({
    id: 'curve-2',
    name: 'Runner',
    points: [
      [-2, 0, 0],
      [0, 0, 1.5],
      [2, 0, 0],
    ],
  });
  const camera: CameraSpec = createCamera(track.id, {
    id: 'camera-1',
    name: 'Arena camera',
    centerOfInterest: { kind: 'fixed', point: [0, 0, 0] },
  });
  return createScene({
    title: 'A camera circling an arena',
    notes: 'The camera rides a ring and looks at the centre: its view is in the inset.',
    curves: [track, runner],
    objects: [createObject(runner.id, { shape: 'box', color: '#e4572e' })],
    cameras: [camera],
    view: view([0, 12, 12]),
  });
}

function coiModes(): Scene {
  const path = createCurveSpec({
    id: 'curve-1',
    name: 'Camera path',
    points: [
      [-6, 1, 0],
      [-3, 1, 2],
      [-1, 1, -1],
      [1, 1, 2],
      [3, 1, -1],
      [6, 1, 1],
    ],
  });
  const coiPath = createCurveSpec({
    id: 'curve-2',
    name: 'COI path',
    type: 'polyline',
    points: [
      [-4, 0, -3],
      [4, 0, -3],
    ],
  });
  const camera = (id: string, name: string, coi: CameraSpec['centerOfInterest'], shown: boolean) =>
    createCamera(path.id, { id, name, centerOfInterest: coi, view: shown ? 'inset' : 'off' });
  return createScene({
    title: 'Look-ahead, barycenter, COI path',
    notes:
      'Three cameras on one wiggly path. Looking at one point ahead, the view hops at every ' +
      'bend; the barycenter of points ahead smooths it; a separate COI path with an ease is ' +
      'smoothest. Compare their angular speed in the Camera panel.',
    curves: [path, coiPath],
    cameras: [
      camera('camera-1', 'Point ahead', { kind: 'ahead', lookAhead: 1 }, true),
      camera('camera-2', 'Barycenter', { kind: 'barycenter', spacing: 0.5, count: 8 }, false),
      camera(
        'camera-3',
        'COI path',
        { kind: 'path', curveId: coiPath.id, speed: { kind: 'sine' } },
        false,
      ),
    ],
    view: view([0, 12, 9]),
  });
}

/** The issue-10 examples, in the order the lecture meets them. */
export function frameAndCameraSamples(): SampleScene[] {
  return [
    {
      id: 'frenet-flip',
      title: 'Frenet flips at an inflection',
      description: 'An S-curve: the Frenet frame turns over at the inflection (red).',
      scene: sCurve(),
    },
    {
      id: 'straight-run',
      title: 'Frenet on a straight run',
      description: 'Undefined on the straight part (red); the interpolated fix.',
      scene: straightRun(),
    },
    {
      id: 'two-circles',
      title: 'Circle into circle',
      description: 'The curvature vector switches sides at the joint.',
      scene: twoCircles(),
    },
    {
      id: 'knot-seam',
      title: 'A closed knot and its seam',
      description: 'The rotation-minimizing frame does not close; the seam is spread.',
      scene: knot(),
    },
    {
      id: 'coaster',
      title: 'A roller coaster with banking',
      description: 'Banked at the car’s real speed, with a look-ahead.',
      scene: coaster(),
    },
    {
      id: 'arena-camera',
      title: 'A camera circling an arena',
      description: 'A camera on a ring looking at a fixed point; its view in the inset.',
      scene: arena(),
    },
    {
      id: 'coi-modes',
      title: 'Look-ahead, barycenter, COI path',
      description: 'Three centers of interest; the jerk shows in the angular speed.',
      scene: coiModes(),
    },
  ];
}
