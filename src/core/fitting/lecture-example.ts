/**
 * The lecture's example for "curve fitting to position–time pairs": the user gives a handful of
 * positions and the times they are reached, and a B-spline is fitted to them. The slide's figure
 * is not in the text, so these seven pairs are a stand-in of the same kind: an S-shaped path in
 * the ground plane (Y up, scene units) rising gently, with uneven times (slow at the start, quick
 * in the middle, slow again at the end), so the fitted P(t) shows both the shape and the timing.
 * Seconds from 0 to 6; fit with order 4 and 5 control points by default.
 */
import type { TimedSample } from './bspline-fit';

export const LECTURE_FIT_SAMPLES: readonly TimedSample[] = [
  { t: 0, p: [-4, 0, 0] },
  { t: 1.2, p: [-3, 0.3, 1.5] },
  { t: 2, p: [-1.2, 0.6, 2] },
  { t: 2.6, p: [0.4, 0.9, 0.8] },
  { t: 3.3, p: [1.5, 1.2, -0.9] },
  { t: 4.5, p: [3, 1.5, -1.8] },
  { t: 6, p: [4, 1.8, -0.5] },
];

export const LECTURE_FIT_DEFAULTS = { order: 4, controlPoints: 5 } as const;
