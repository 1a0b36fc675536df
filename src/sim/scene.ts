/**
 * The scene model: one versioned, serializable value describes everything a user made. The view
 * is a function of it; the URL, undo/redo, lessons and exercises are all built on it.
 *
 * Rules for changing it: add a field with a default in `schema.ts` and `defaultScene`, bump
 * SCENE_VERSION only when an old value would be read wrongly, and add a migration in
 * `migrate.ts` so that every link ever shared still opens.
 *
 * Conventions: positions in scene units, Y up. Times inside speed functions are fractions of the
 * timeline (t ∈ [0, 1]); distances are fractions of the path length (s ∈ [0, 1]). Quaternions are
 * [w, x, y, z] (the lecture's q = [s, v]). Frames are numbered from 0 to timeline.frames.
 */
import type { SmootherSpec } from '../core/smoothing/smoother';
import type { SurfaceSpec } from '../core/surface/surface-spec';
import type { Vec3 } from '../core/vector';
import type { KeyframesSpec, ScriptSpec } from './inbetween/types';
import type { CaptureGeneratorSpec, CapturePathSpec } from './capture/generator-spec';

export const SCENE_VERSION = 1;

export type CurveType = 'polyline' | 'bezier' | 'hermite' | 'catmull-rom' | 'bspline';
export type CatmullRomParametrization = 'uniform' | 'centripetal' | 'chordal';
/** 'single': one Bézier of degree n−1 through all n points; 'piecewise-cubic': joined cubics. */
export type BezierMode = 'single' | 'piecewise-cubic';

export interface CurveSpec {
  readonly id: string;
  readonly name: string;
  readonly type: CurveType;
  /** Control points (Bézier, B-spline), interpolated points (Catmull-Rom, Hermite, polyline). */
  readonly points: readonly Vec3[];
  /** Hermite only: one tangent per point; empty for the other families (derived on demand). */
  readonly tangents: readonly Vec3[];
  readonly closed: boolean;
  readonly catmullRom: {
    readonly parametrization: CatmullRomParametrization;
    /** three.js convention: 0.5 is the classic Catmull-Rom. */
    readonly tension: number;
  };
  readonly bspline: { readonly order: number; readonly clamped: boolean };
  readonly bezier: { readonly mode: BezierMode };
}

/** One ⟨t, s, v⟩ constraint of a general distance–time curve; v = null lets the spline choose. */
export interface SpeedKey {
  readonly t: number;
  readonly s: number;
  readonly v: number | null;
}

export type SpeedSpec =
  | { readonly kind: 'constant' }
  | { readonly kind: 'sine' }
  | { readonly kind: 'sine-cruise'; readonly t1: number; readonly t2: number }
  | { readonly kind: 'parabolic'; readonly t1: number; readonly t2: number }
  | { readonly kind: 'keys'; readonly keys: readonly SpeedKey[]; readonly monotone: boolean }
  | {
      readonly kind: 'css';
      readonly x1: number;
      readonly y1: number;
      readonly x2: number;
      readonly y2: number;
    };

export type Quaternion = readonly [number, number, number, number];
export type OrientationMethod = 'lerp' | 'nlerp' | 'slerp' | 'squad' | 'bezier';

export interface OrientationKey {
  readonly frame: number;
  /** Unit quaternion [w, x, y, z]. */
  readonly q: Quaternion;
}

export interface OrientationSpec {
  /** 'keys': interpolate the keys below; 'tangent': face along the path, no keys needed. */
  readonly mode: 'keys' | 'tangent';
  readonly method: OrientationMethod;
  /** Take the long way round (q₂ replaced by −q₂ when the short way is the default). */
  readonly longPath: boolean;
  readonly keys: readonly OrientationKey[];
  /** Show ghost copies interpolated by lerp, nlerp and slerp beside the object. */
  readonly ghosts: boolean;
}

export type ObjectShape = 'arrow' | 'box' | 'plane';

export interface MovingObject {
  readonly id: string;
  readonly name: string;
  readonly curveId: string;
  readonly shape: ObjectShape;
  /** CSS colour, '#rrggbb'. */
  readonly color: string;
  readonly speed: SpeedSpec;
  readonly orientation: OrientationSpec;
  /** Draw one dot per frame along the path (the motion trail that shows the spacing). */
  readonly trail: boolean;
  /**
   * How the object faces along its path when `orientation.mode` is 'tangent' (issue 10). Absent:
   * the original facing (core `facingRotation`, an up-vector frame with world up), so every old
   * link opens unchanged.
   */
  readonly frame?: FrameSpec;
}

/** The object frame modes of core/frames `createObjectFrames`. */
export type FrameModeKind =
  'frenet' | 'rotation-method' | 'rotation-minimizing' | 'up-vector' | 'banked' | 'anticipating';

/** A tilt key: roll about the tangent, in degrees, at a frame of the timeline. */
export interface TiltKey {
  readonly frame: number;
  readonly degrees: number;
}

export interface FrameSpec {
  readonly mode: FrameModeKind;
  /** Up vector of the up-vector, banked and anticipating modes (not normalized; nonzero). */
  readonly up: Vec3;
  /** The lecture's tilt: none ([]), constant (one key), or keyed (linear between keys by frame). */
  readonly tilt: readonly TiltKey[];
  readonly bank: {
    /** k in tan φ = k·v²κ/g (1 physical, 0 off). */
    readonly scale: number;
    /** Largest |φ| in degrees. */
    readonly limitDegrees: number;
    readonly direction: 'inward' | 'outward';
    /** Look-ahead δs in scene units (the bank anticipates the turn). */
    readonly lookAhead: number;
  };
  /** Anticipation δs in scene units: the object looks at P(s + δs). */
  readonly lookAhead: number;
  /** Extra full turns spread with the seam of a closed curve (rotation-minimizing). */
  readonly extraTurns: number;
}

/** The frame methods the frame lab draws side by side (core/frames `FRAME_METHODS`). */
export type FrameLabMethod = 'frenet' | 'rotation-method' | 'rotation-minimizing' | 'up-vector';

export interface FrameLabSpec {
  readonly curveId: string;
  readonly methods: readonly FrameLabMethod[];
  readonly display: 'ribbons' | 'ticks';
  /** Equal arc-length steps of the frames drawn. */
  readonly steps: number;
}

/** Where a camera looks (core/camera `CenterOfInterestMode`, with scene references). */
export type CenterOfInterestSpec =
  | { readonly kind: 'fixed'; readonly point: Vec3 }
  | { readonly kind: 'object'; readonly objectId: string }
  | { readonly kind: 'ahead'; readonly lookAhead: number }
  | { readonly kind: 'barycenter'; readonly spacing: number; readonly count: number }
  | { readonly kind: 'path'; readonly curveId: string; readonly speed: SpeedSpec };

export type CameraUpSpec =
  | { readonly kind: 'world-y' }
  | { readonly kind: 'vector'; readonly up: Vec3 }
  | { readonly kind: 'path'; readonly curveId: string };

/** A camera on a path, looking at a center of interest (issue 10). */
export interface CameraSpec {
  readonly id: string;
  readonly name: string;
  readonly curveId: string;
  readonly speed: SpeedSpec;
  readonly centerOfInterest: CenterOfInterestSpec;
  readonly up: CameraUpSpec;
  /** Roll about the view, degrees. */
  readonly tiltDegrees: number;
  /** Damping of the COI: seconds to close 99% of the offset (0: none). */
  readonly damping: number;
  /** Vertical field of view, degrees. */
  readonly fovDegrees: number;
  /** What its view is: not shown, the picture-in-picture inset, or the main view. */
  readonly view: 'off' | 'inset' | 'main';
}

/** Timed samples (Pᵢ, tᵢ) for the B-spline fitting panel. */
export interface FitSpec {
  /** tᵢ in frames of the timeline (not normalized, unlike the speed functions). */
  readonly samples: readonly { readonly t: number; readonly p: Vec3 }[];
  readonly order: number;
  readonly controlPoints: number;
  readonly solver: 'normal-equations' | 'qr';
}

export type WorkPlane = 'xz' | 'xy' | 'yz';

export interface ViewSpec {
  readonly workPlane: WorkPlane;
  readonly beads: {
    readonly count: number;
    readonly equalU: boolean;
    readonly equalS: boolean;
  };
  readonly controlPolygon: boolean;
  readonly grid: boolean;
  readonly axes: boolean;
  readonly camera: { readonly position: Vec3; readonly target: Vec3 };
}

export interface Timeline {
  /** Duration in frames; the motion runs from frame 0 to this frame. */
  readonly frames: number;
  readonly fps: number;
  readonly loop: boolean;
  /** The frame shown when the scene opens (kept when the user pauses). */
  readonly frame: number;
}

// ---- captured motion and surfaces (issue 11) ----

/** One smoother of the Capture panel: core/smoothing's spec, with an id and its colour. */
export interface CaptureSmoother {
  readonly id: string;
  /** '#rrggbb', its line in 3D and in the plot. */
  readonly color: string;
  readonly smoother: SmootherSpec;
}

/** The generator as a scene stores it: a circle or a Lissajous figure (no curve reference). */
export type SceneCaptureGenerator = Omit<CaptureGeneratorSpec, 'path'> & {
  readonly path: Exclude<CapturePathSpec, { readonly kind: 'curve' }>;
};

/** Where the capture's samples come from: the seeded generator, or samples kept in the scene. */
export type CaptureSource =
  | { readonly kind: 'generator'; readonly generator: SceneCaptureGenerator }
  | {
      readonly kind: 'samples';
      /** The file's name, or 'recorded' for a path drawn with the pointer. */
      readonly name: string;
      /** Seconds, strictly increasing. */
      readonly times: readonly number[];
      readonly points: readonly Vec3[];
    };

export interface CaptureSpec {
  readonly source: CaptureSource;
  /** The smoothers compared side by side (at least one). */
  readonly smoothers: readonly CaptureSmoother[];
}

/** The paths of core/surface `surfacePaths` the Surface panel can show. */
export type SurfacePathKind = 'planeCut' | 'valley' | 'greedy' | 'geodesic';

export interface SurfaceSceneSpec {
  readonly surface: SurfaceSpec;
  /** Picked points A and B as (x, z) on the ground; their heights are the surface's. */
  readonly a: readonly [number, number];
  readonly b: readonly [number, number];
  readonly paths: readonly SurfacePathKind[];
  /** The curve made from a surface path ("use as path"): objects on it stand on the surface. */
  readonly pathCurveId: string | null;
}

export interface Scene {
  readonly version: typeof SCENE_VERSION;
  readonly title: string;
  readonly notes: string;
  readonly curves: readonly CurveSpec[];
  readonly objects: readonly MovingObject[];
  readonly timeline: Timeline;
  readonly view: ViewSpec;
  readonly fit: FitSpec | null;
  /** Key shapes and their inbetweens (issue 12; absent in old links: none). */
  readonly keyframes?: KeyframesSpec | null;
  /** The motion script, the last source that compiled (issue 12; absent: none). */
  readonly script?: ScriptSpec | null;
  /** Cameras on paths (absent in old links: none). */
  readonly cameras?: readonly CameraSpec[];
  /** The frame lab's curve and methods (absent or null: off). */
  readonly frameLab?: FrameLabSpec | null;
  /** Captured motion and its smoothers (absent or null: none). */
  readonly capture?: CaptureSpec | null;
  /** A height-field surface with A, B and its paths (absent or null: none). */
  readonly surface?: SurfaceSceneSpec | null;
}
