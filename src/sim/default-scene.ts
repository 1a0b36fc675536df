/**
 * The scene of the first page, the lesson scenes, and the constructors the editor uses to add a
 * curve or an object. Ids come from a counter over the ids already taken (never Math.random), so
 * the same edits give the same scene and tests are reproducible.
 */
import { squareStarScene } from './inbetween/samples';
import { BOUNCING_BALL_SCRIPT, LECTURE_EASE_SCRIPT, withScript } from './script/samples';
import type { Vec3 } from '../core/vector';
import type {
  CurveSpec,
  MovingObject,
  OrientationSpec,
  Scene,
  SpeedSpec,
  Timeline,
  ViewSpec,
} from './scene';
import { SCENE_VERSION } from './scene';
import { frameAndCameraSamples } from './frames/examples';
import { lagScene, noisySpikesScene, valleyScene } from './capture/examples';

export const DEFAULT_CATMULL_ROM: CurveSpec['catmullRom'] = {
  parametrization: 'centripetal',
  tension: 0.5,
};
export const DEFAULT_BSPLINE: CurveSpec['bspline'] = { order: 4, clamped: true };
export const DEFAULT_BEZIER: CurveSpec['bezier'] = { mode: 'piecewise-cubic' };
export const DEFAULT_SPEED: SpeedSpec = { kind: 'constant' };
export const DEFAULT_ORIENTATION: OrientationSpec = {
  mode: 'tangent',
  method: 'slerp',
  longPath: false,
  keys: [],
  ghosts: false,
};
export const DEFAULT_TIMELINE: Timeline = { frames: 120, fps: 30, loop: true, frame: 0 };
export const DEFAULT_VIEW: ViewSpec = {
  workPlane: 'xz',
  beads: { count: 20, equalU: true, equalS: true },
  controlPolygon: true,
  grid: true,
  axes: true,
  camera: { position: [0, 7.5, 9], target: [0, 0, 0] },
};

/** Object colours in order of creation: distinct, readable on the dark and the light grid. */
export const OBJECT_COLORS = ['#e4572e', '#2e86ab', '#f3a712', '#76b041', '#a23b72', '#5c6bc0'];

/**
 * The first id `${prefix}-n` (n = 1, 2, …) not in `taken`. Deterministic: the same scene always
 * gives the same next id.
 */
export function nextId(prefix: string, taken: Iterable<string>): string {
  const used = new Set(taken);
  for (let n = 1; ; n++) {
    const id = `${prefix}-${n}`;
    if (!used.has(id)) return id;
  }
}

/**
 * A curve with the defaults for every field not given: a centripetal Catmull-Rom, open, no
 * tangents (derived on demand), cubic B-spline settings ready for a type switch. The id is the
 * next free `curve-n` unless `fields.id` is given.
 */
export function createCurveSpec(
  fields: Partial<CurveSpec> = {},
  takenIds: Iterable<string> = [],
): CurveSpec {
  const id = fields.id ?? nextId('curve', takenIds);
  return {
    id,
    name: fields.name ?? `Curve ${id.replace(/^curve-/, '')}`,
    type: fields.type ?? 'catmull-rom',
    points: fields.points ?? [],
    tangents: fields.tangents ?? [],
    closed: fields.closed ?? false,
    catmullRom: fields.catmullRom ?? DEFAULT_CATMULL_ROM,
    bspline: fields.bspline ?? DEFAULT_BSPLINE,
    bezier: fields.bezier ?? DEFAULT_BEZIER,
  };
}

/**
 * A moving object on curve `curveId`: an arrow at constant speed facing along the path. The id
 * is the next free `object-n`; the colour cycles through OBJECT_COLORS by that n.
 */
export function createObject(
  curveId: string,
  fields: Partial<Omit<MovingObject, 'curveId'>> = {},
  takenIds: Iterable<string> = [],
): MovingObject {
  const id = fields.id ?? nextId('object', takenIds);
  const n = Number(/-(\d+)$/.exec(id)?.[1] ?? 1);
  return {
    id,
    name: fields.name ?? `Object ${n}`,
    curveId,
    shape: fields.shape ?? 'arrow',
    color: fields.color ?? OBJECT_COLORS[(n - 1) % OBJECT_COLORS.length]!,
    speed: fields.speed ?? DEFAULT_SPEED,
    orientation: fields.orientation ?? DEFAULT_ORIENTATION,
    trail: fields.trail ?? false,
    ...(fields.frame ? { frame: fields.frame } : {}),
  };
}

/** A scene from its curves and objects, every other field at its default. */
export function createScene(fields: Partial<Omit<Scene, 'version'>> = {}): Scene {
  return {
    version: SCENE_VERSION,
    title: fields.title ?? 'Untitled scene',
    notes: fields.notes ?? '',
    curves: fields.curves ?? [],
    objects: fields.objects ?? [],
    timeline: fields.timeline ?? DEFAULT_TIMELINE,
    view: fields.view ?? DEFAULT_VIEW,
    fit: fields.fit ?? null,
    ...(fields.cameras ? { cameras: fields.cameras } : {}),
    ...(fields.frameLab ? { frameLab: fields.frameLab } : {}),
  };
}

/**
 * Five unevenly spaced points in the XZ plane: the long and the short spans make equal Δu
 * visibly unequal in arc length, which is the lecture's first picture.
 */
const FIRST_PAGE_POINTS: readonly Vec3[] = [
  [-4.5, 0, 1.5],
  [-3, 0, -1.5],
  [0.5, 0, -2],
  [1.5, 0, 1],
  [4.5, 0, 1.5],
];

/**
 * The first page: one centripetal Catmull-Rom through five points in the XZ plane, one arrow
 * moving along it at constant speed, 120 frames at 30 fps looping, 20 beads at equal Δu and at
 * equal Δs, the camera looking down at it from the front.
 */
export function defaultScene(): Scene {
  const curve = createCurveSpec({ points: FIRST_PAGE_POINTS });
  return createScene({
    title: 'Motion along a curve',
    notes:
      'Equal steps of the parameter u (orange beads) are not equal steps of arc length s ' +
      '(blue beads). The arrow moves at constant speed: equal arc length in equal time.',
    curves: [curve],
    objects: [createObject(curve.id)],
  });
}

/** A scene a lesson opens: an id for links and menus, a title and a line saying what it shows. */
export interface SampleScene {
  readonly id: string;
  readonly title: string;
  readonly description: string;
  readonly scene: Scene;
}

function cuspScene(): Scene {
  // The cubic Bézier (0,0,0), (1,1,0), (0,1,0), (1,0,0), scaled by 4: P′(½) = 0, a cusp.
  const curve = createCurveSpec({
    name: 'Cusp cubic',
    type: 'bezier',
    bezier: { mode: 'single' },
    points: [
      [-2, 0, 0],
      [2, 4, 0],
      [-2, 4, 0],
      [2, 0, 0],
    ],
  });
  return createScene({
    title: 'A cubic with a cusp',
    notes:
      'At u = ½ the speed |P′(u)| is zero: the equal-Δu beads pile up there, and Newton’s ' +
      'method for u(s) divides by zero. Arc length 4 · (2√2 − 1).',
    curves: [curve],
    objects: [createObject(curve.id)],
    view: {
      ...DEFAULT_VIEW,
      workPlane: 'xy',
      camera: { position: [0, 2, 9], target: [0, 2, 0] },
    },
  });
}

function twentyPointScene(): Scene {
  const points: Vec3[] = [];
  for (let i = 0; i < 20; i++) {
    const angle = (i / 19) * 3 * Math.PI;
    const radius = 1 + (i / 19) * 3.5;
    points.push([radius * Math.cos(angle), 0, radius * Math.sin(angle)]);
  }
  const curve = createCurveSpec({ name: 'Spiral', points });
  return createScene({
    title: 'Twenty points',
    notes: 'A centripetal Catmull-Rom spiral through twenty points.',
    curves: [curve],
    objects: [createObject(curve.id, { trail: true })],
    view: { ...DEFAULT_VIEW, camera: { position: [0, 10, 8], target: [0, 0, 0] } },
  });
}

function lectureSpeedScene(): Scene {
  // Start at A, accelerate until frame 20, constant speed until frame 35, decelerate until 60.
  const curve = createCurveSpec({ points: FIRST_PAGE_POINTS });
  return createScene({
    title: 'Ease in, cruise, ease out',
    notes:
      'Constant acceleration until frame 20, constant speed until frame 35, constant ' +
      'deceleration until frame 60. The trail shows one dot per frame.',
    curves: [curve],
    objects: [
      createObject(curve.id, {
        speed: { kind: 'parabolic', t1: 20 / 60, t2: 35 / 60 },
        trail: true,
      }),
    ],
    timeline: { frames: 60, fps: 30, loop: false, frame: 0 },
  });
}

function slerpScene(): Scene {
  // Two keys 170° apart about the vertical axis: lerp and nlerp visibly lag and lead slerp.
  const half = ((170 / 2) * Math.PI) / 180;
  const curve = createCurveSpec({ points: FIRST_PAGE_POINTS });
  return createScene({
    title: 'Slerp, nlerp and lerp',
    notes:
      'Two orientation keys 170° apart. Slerp turns at constant angular speed; nlerp and lerp ' +
      'do not, and lerp leaves the unit sphere.',
    curves: [curve],
    objects: [
      createObject(curve.id, {
        orientation: {
          mode: 'keys',
          method: 'slerp',
          longPath: false,
          keys: [
            { frame: 0, q: [1, 0, 0, 0] },
            { frame: 120, q: [Math.cos(half), 0, Math.sin(half), 0] },
          ],
          ghosts: true,
        },
      }),
    ],
  });
}

/** Hops of width w and height h as joined cubics (control points at 4h/3 give the apex h). */
function bouncePoints(): Vec3[] {
  const points: Vec3[] = [[-6, 0, 0]];
  let x = -6;
  for (const [w, h] of [
    [5, 3],
    [4, 2],
    [3, 1],
  ] as const) {
    points.push([x + w / 3, (4 * h) / 3, 0], [x + (2 * w) / 3, (4 * h) / 3, 0], [x + w, 0, 0]);
    x += w;
  }
  return points;
}

function bouncingBallScene(): Scene {
  const curve = createCurveSpec({
    name: 'Hops',
    type: 'bezier',
    bezier: { mode: 'piecewise-cubic' },
    points: bouncePoints(),
  });
  const scene = createScene({
    title: 'A bouncing ball, as a script',
    notes:
      'Open the Script panel: the script below made this scene. Drag its bars on the timeline.',
    curves: [curve],
    objects: [
      createObject(curve.id, { name: 'Ball', shape: 'box', speed: { kind: 'sine' }, trail: true }),
    ],
    timeline: { frames: 90, fps: 30, loop: true, frame: 0 },
    view: { ...DEFAULT_VIEW, workPlane: 'xy', camera: { position: [0, 2, 14], target: [0, 1, 0] } },
  });
  return withScript(scene, BOUNCING_BALL_SCRIPT);
}

const keyframesBase = (title: string, notes: string): Scene =>
  createScene({
    title,
    notes,
    view: { ...DEFAULT_VIEW, workPlane: 'xy', camera: { position: [0, 0, 14], target: [0, 0, 0] } },
  });

/** The lesson scenes, in the order a course meets them. Built once; scenes are immutable. */
export const sampleScenes: readonly SampleScene[] = [
  {
    id: 'first-page',
    title: 'Motion along a curve',
    description: 'Equal Δu versus equal Δs on a Catmull-Rom through five points.',
    scene: defaultScene(),
  },
  {
    id: 'cusp',
    title: 'A cubic with a cusp',
    description: 'Zero speed at u = ½: where Newton’s method for u(s) fails.',
    scene: cuspScene(),
  },
  {
    id: 'twenty-points',
    title: 'Twenty points',
    description: 'A longer spline: a spiral through twenty points with a motion trail.',
    scene: twentyPointScene(),
  },
  {
    id: 'ease',
    title: 'Ease in, cruise, ease out',
    description: 'The lecture’s example: accelerate to frame 20, cruise to 35, stop at 60.',
    scene: lectureSpeedScene(),
  },
  {
    id: 'slerp',
    title: 'Slerp, nlerp and lerp',
    description: 'Two keys 170° apart, with ghosts for each interpolation.',
    scene: slerpScene(),
  },
  ...frameAndCameraSamples(),
  // Captured motion and surfaces (issue 11).
  {
    id: 'capture-spikes',
    title: 'A noisy path with spikes',
    description: 'The lecture’s smoothing: 3-point average vs 5-point cubic vs a Gaussian.',
    scene: noisySpikesScene(defaultScene()),
  },
  {
    id: 'capture-lag',
    title: 'When lag matters',
    description: 'A live capture: the causal One Euro filter vs a wide Gaussian.',
    scene: lagScene(defaultScene()),
  },
  {
    id: 'surface-valley',
    title: 'A valley between two hills',
    description: 'Plane cut vs valley following vs the geodesic, with their lengths.',
    scene: valleyScene(defaultScene()),
  },
  {
    id: 'square-star-resampled',
    title: 'Square to star: resampled',
    description: 'Both shapes resampled by arc length, start paired with start: the morph twists.',
    scene: squareStarScene(
      keyframesBase('Square to star, resampled', 'Open the Keyframes panel; scrub the timeline.'),
      'resampled',
    ),
  },
  {
    id: 'square-star-aligned',
    title: 'Square to star: aligned',
    description: 'The start point and winding of least squared distance: no twist.',
    scene: squareStarScene(
      keyframesBase('Square to star, aligned', 'Open the Keyframes panel; scrub the timeline.'),
      'aligned',
    ),
  },
  {
    id: 'square-star-reeves',
    title: 'Square to star: Reeves',
    description: 'Two moving points with their own paths and timing shape the inbetweens.',
    scene: squareStarScene(
      keyframesBase('Square to star, Reeves', 'Two moving points bend two corners’ paths.'),
      'reeves',
    ),
  },
  {
    id: 'bouncing-ball-script',
    title: 'A bouncing ball, as a script',
    description: 'The motion written as a script: open the Script panel.',
    scene: bouncingBallScene(),
  },
  {
    id: 'lecture-ease-script',
    title: 'The lecture’s ease, as a script',
    description: 'Accelerate till frame 20, cruise till 35, decelerate till 60, in three lines.',
    scene: withScript(lectureSpeedScene(), LECTURE_EASE_SCRIPT),
  },
];
