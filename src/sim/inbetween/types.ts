/**
 * The keyframes part of the scene model (issue 12, the lecture's "Keyframe systems"): key shapes
 * drawn in a 2D plane at frames of the timeline, how the inbetweens are made, Reeves's moving
 * points, and the onion skins. Optional in `Scene` (absent in old links: no key shapes), so every
 * link ever shared still opens.
 *
 * Units: points in scene units of the drawing plane (x right, y up); frames of the timeline.
 */
import type { SpeedSpec } from '../scene';

export type KeyPoint = readonly [number, number];

/** A key shape (core/inbetween `KeyShape`) at a frame. */
export interface KeyShapeSpec {
  readonly frame: number;
  readonly kind: 'polyline' | 'bezier';
  readonly points: readonly KeyPoint[];
  readonly closed: boolean;
}

/**
 * How inbetweens are made (core/inbetween):
 * - 'linear': corresponding points of shapes with the same count, linear in time;
 * - 'control-points': the same, but as the shapes' control points (a Bézier inbetween of Bézier
 *   keys), smooth in time (Catmull-Rom through each point's keyed positions);
 * - 'resampled': both shapes resampled by arc length to `samples` points, closed shapes aligned
 *   (least squares over start points and windings unless `alignment` overrides it);
 * - 'reeves': the resampled inbetween shaped by the moving points on Coons patches.
 */
export type InbetweenMode = 'linear' | 'control-points' | 'resampled' | 'reeves';

/**
 * A moving point constraint between the keys `pair` and `pair + 1`: arc-length fractions on
 * both, a path through `via` points, and a distance–time function along that path.
 */
export interface MovingPointSpec {
  readonly pair: number;
  readonly onA: number;
  readonly onB: number;
  readonly via: readonly KeyPoint[];
  readonly timing: SpeedSpec;
}

export interface KeyframesSpec {
  /** Key shapes, strictly increasing in frame. */
  readonly keys: readonly KeyShapeSpec[];
  readonly mode: InbetweenMode;
  /** The user's start point and winding for the resampled mode (null: least squares). */
  readonly alignment: { readonly offset: number; readonly reversed: boolean } | null;
  readonly movingPoints: readonly MovingPointSpec[];
  /** Points per inbetween in the resampled and Reeves modes. */
  readonly samples: number;
  /** Onion skins: how many inbetweens on each side of the current frame, and how faint. */
  readonly onion: { readonly count: number; readonly faintness: number };
}

/** The motion script's source: the last text that compiled (sim/script). */
export interface ScriptSpec {
  readonly source: string;
}
