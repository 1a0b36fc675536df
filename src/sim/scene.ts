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
import type { Vec3 } from '../core/vector';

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

export interface Scene {
  readonly version: typeof SCENE_VERSION;
  readonly title: string;
  readonly notes: string;
  readonly curves: readonly CurveSpec[];
  readonly objects: readonly MovingObject[];
  readonly timeline: Timeline;
  readonly view: ViewSpec;
  readonly fit: FitSpec | null;
}
