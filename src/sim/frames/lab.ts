/**
 * The frame lab's data (issue 10): along the lab's curve, the frames of each chosen method at
 * equal arc-length steps (core `createFrameTrack`), the rotation-minimizing frame as the twist
 * reference, Frenet's report (its flips and undefined runs, marked in red by the layer whatever
 * methods are shown), the curvature jumps at the joints, and the seam angle of a closed curve.
 * Cached per curve value and lab value (memoPerValue): a frame change costs nothing, an edit of
 * another curve nothing; the step count is capped by SCENE_LIMITS.frameLabSteps.
 */
import {
  createFrameTrack,
  twistAngles,
  type CurvatureJump,
  type FrameSample,
  type FrenetFlip,
  type UndefinedRun,
} from '../../core/frames';
import { pointAt } from '../../core/frames/samples';
import type { Vec3 } from '../../core/vector';
import { parametrizationOf } from '../build-curve';
import { memoPerValue } from '../memo';
import type { CurveSpec, FrameLabMethod, FrameLabSpec, Scene } from '../scene';

export interface FrameLabMethodData {
  readonly method: FrameLabMethod;
  readonly frames: readonly FrameSample[];
  /** Roll about the tangent relative to the RMF at each sample, radians (unwrapped). */
  readonly twist: readonly number[];
}

export interface FrameLabData {
  readonly curveId: string;
  readonly length: number;
  readonly methods: readonly FrameLabMethodData[];
  readonly flips: readonly FrenetFlip[];
  readonly undefinedRuns: readonly UndefinedRun[];
  readonly curvatureJumps: readonly CurvatureJump[];
  /** The RMF's seam angle (radians, before spreading) on a closed curve; else null. */
  readonly seamAngle: number | null;
  /** Points of the curve at a flip (its s) and at a curvature jump, for the red markers. */
  readonly flipPoints: readonly Vec3[];
  readonly jumpPoints: readonly Vec3[];
  /** The undefined runs as polylines on the curve (red stretches). */
  readonly undefinedStretches: readonly (readonly Vec3[])[];
}

const STRETCH_POINTS = 16;

function compute(curve: CurveSpec, lab: FrameLabSpec): FrameLabData {
  const path = parametrizationOf(curve);
  const closed = curve.closed;
  const track = (method: FrameLabMethod) =>
    createFrameTrack(path, { method, steps: lab.steps, closed });
  const rmf = track('rotation-minimizing');
  const frenet = track('frenet');
  const reference = rmf.frames;
  const methods = lab.methods.map((method) => {
    const frames =
      method === 'rotation-minimizing'
        ? rmf.frames
        : method === 'frenet'
          ? frenet.frames
          : track(method).frames;
    return { method, frames, twist: twistAngles(frames, reference) };
  });
  const report = frenet.frenet!;
  const undefinedStretches = report.undefinedRuns.map((run) => {
    const points: Vec3[] = [];
    for (let i = 0; i <= STRETCH_POINTS; i++) {
      points.push(pointAt(path, run.from + ((run.to - run.from) * i) / STRETCH_POINTS));
    }
    return points;
  });
  return {
    curveId: curve.id,
    length: path.length,
    methods,
    flips: report.flips,
    undefinedRuns: report.undefinedRuns,
    curvatureJumps: frenet.curvatureJumps,
    seamAngle: rmf.seamAngle,
    flipPoints: report.flips.map((flip) => pointAt(path, flip.s)),
    jumpPoints: frenet.curvatureJumps.map((jump) => pointAt(path, jump.s)),
    undefinedStretches,
  };
}

const byCurve = memoPerValue((curve: CurveSpec) =>
  memoPerValue((lab: FrameLabSpec) => compute(curve, lab)),
);

/** The lab's data for the scene, or null when the lab is off or its curve has < 2 points. */
export function frameLabData(scene: Scene): FrameLabData | null {
  const lab = scene.frameLab;
  if (!lab) return null;
  const curve = scene.curves.find((c) => c.id === lab.curveId);
  if (curve === undefined || curve.points.length < 2) return null;
  return byCurve(curve)(lab);
}

/** Colours of the methods in the lab (ribbons, ticks and plot series). */
export const FRAME_METHOD_COLORS: Readonly<Record<FrameLabMethod, string>> = {
  frenet: '#e4572e',
  'rotation-method': '#2e86ab',
  'rotation-minimizing': '#76b041',
  'up-vector': '#a23b72',
};

export const FRAME_METHOD_LABELS: Readonly<Record<FrameLabMethod, string>> = {
  frenet: 'Frenet',
  'rotation-method': 'rotation method',
  'rotation-minimizing': 'rotation-minimizing (double reflection)',
  'up-vector': 'up vector',
};

/** The red of the flip and undefined markers. */
export const FRAME_FLAW_COLOR = '#d62828';
