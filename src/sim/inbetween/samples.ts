/**
 * The keyframe lesson scenes (issue 12): a square morphing into a five-pointed star, three ways.
 * The square is drawn from its top-left corner, the star from its top spike, both
 * counter-clockwise, so the naive correspondence (start with start) twists the morph, the
 * least-squares alignment does not, and Reeves's two moving points bend two corners' paths.
 * Built on a base scene from default-scene.ts (no import back: no cycle).
 */
import type { Scene } from '../scene';
import type { KeyframesSpec, KeyPoint, MovingPointSpec } from './types';

const round = (x: number): number => Math.round(x * 100) / 100;

/** Square of side 4 at (−3, 0), from the top-left corner, counter-clockwise. */
export const SQUARE: readonly KeyPoint[] = [
  [-5, 2],
  [-5, -2],
  [-1, -2],
  [-1, 2],
];

/** A five-pointed star at (3, 0), outer radius 2.5, inner 1, from the top spike, counter-clockwise. */
export const STAR: readonly KeyPoint[] = Array.from({ length: 10 }, (_, k) => {
  const angle = Math.PI / 2 + (k * Math.PI) / 5;
  const radius = k % 2 === 0 ? 2.5 : 1;
  return [round(3 + radius * Math.cos(angle)), round(radius * Math.sin(angle))] as const;
});

export type SquareStarVariant = 'resampled' | 'aligned' | 'reeves';

const TWO_MOVING_POINTS: readonly MovingPointSpec[] = [
  // The square's bottom-left corner (fraction 1/8 of the way round from the top-left one, as
  // drawn) goes to the star's lower-left spike, looping below.
  { pair: 0, onA: 0.125, onB: 0.4, via: [[0, -3.5]], timing: { kind: 'sine' } },
  // The top-right corner to the upper-right spike, arcing over the top.
  { pair: 0, onA: 0.875, onB: 0.8, via: [[0.5, 3.5]], timing: { kind: 'constant' } },
];

export function squareStarKeyframes(variant: SquareStarVariant): KeyframesSpec {
  return {
    keys: [
      { frame: 0, kind: 'polyline', points: SQUARE, closed: true },
      { frame: 60, kind: 'polyline', points: STAR, closed: true },
    ],
    mode: variant === 'reeves' ? 'reeves' : 'resampled',
    // "Resampled" keeps the drawn starts and windings paired (offset 0): the twist users see.
    alignment: variant === 'resampled' ? { offset: 0, reversed: false } : null,
    movingPoints: variant === 'reeves' ? TWO_MOVING_POINTS : [],
    samples: 100,
    onion: { count: 4, faintness: 0.6 },
  };
}

export function squareStarScene(base: Scene, variant: SquareStarVariant): Scene {
  return {
    ...base,
    keyframes: squareStarKeyframes(variant),
    timeline: { frames: 60, fps: 30, loop: true, frame: 30 },
  };
}
