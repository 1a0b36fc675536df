/**
 * The messages between the main thread and the heavy-work worker (heavy.worker.ts). Everything
 * here is plain data (structured clone); typed arrays are transferred, not copied.
 *
 * Jobs:
 * - 'fit': a least-squares B-spline fit with its condition estimate (core fitBSpline);
 * - 'curve': a curve's arc-length parametrization (built to the sim's default tolerance, with
 *   stationary pieces taken out as the view does) and its drawn line samples;
 * - 'surfacePaths': the Surface panel's four paths between A and B (core/surface `surfacePaths`
 *   on a SCENE_LIMITS.surfaceGrid grid), as plain data (sim/surface/paths-data.ts: the plane
 *   cut's curve closure stays behind, its sampled polyline and length come across).
 *
 * One request gets any number of 'progress' messages (fraction done, increasing, ending at 1),
 * then exactly one 'done' or 'failed'. Cancelling is the client's business: a job in a worker
 * cannot be interrupted by a message while it computes (no shared memory on a static host), so
 * the client terminates the worker and starts a fresh one (client.ts).
 */
import type { BSplineFit, BSplineFitOptions, TimedSample } from '../../core/fitting/bspline-fit';
import type { CurveSpec, SurfaceSceneSpec } from '../scene';
import type { SurfacePathsData } from '../surface/paths-data';

export type FitJobOptions = Omit<BSplineFitOptions, 'onProgress'>;

export type WorkRequest =
  | {
      readonly id: number;
      readonly kind: 'fit';
      readonly samples: readonly TimedSample[];
      readonly options: FitJobOptions;
    }
  | {
      readonly id: number;
      readonly kind: 'curve';
      readonly spec: CurveSpec;
      /** Line samples wanted (the view's count for this curve); ≥ 1. */
      readonly lineSamples: number;
    }
  | {
      readonly id: number;
      readonly kind: 'surfacePaths';
      readonly spec: SurfaceSceneSpec;
    };

/** What a 'surfacePaths' job gives back: the paths, or why there are none (formula, heights). */
export type SurfacePathsWork =
  | { readonly ok: true; readonly paths: SurfacePathsData }
  | { readonly ok: false; readonly message: string };

/** What a 'curve' job gives back. */
export interface CurveWork {
  /** L in scene units. */
  readonly length: number;
  /** Cells of the arc-length table and curve evaluations its build spent. */
  readonly cells: number;
  readonly evaluations: number;
  /** P(i / lineSamples), i = 0 … lineSamples, x y z each (float32, as the view draws them). */
  readonly linePositions: Float32Array;
  /** u(s) at s = i·L/lineSamples, i = 0 … lineSamples (equal arc-length steps; float64). */
  readonly parametersAtEqualArcLength: Float64Array;
}

export interface WorkResults {
  readonly fit: BSplineFit;
  readonly curve: CurveWork;
  readonly surfacePaths: SurfacePathsWork;
}

export type WorkResponse =
  | { readonly id: number; readonly type: 'progress'; readonly fraction: number }
  | { readonly id: number; readonly type: 'done'; readonly value: WorkResults[keyof WorkResults] }
  | { readonly id: number; readonly type: 'failed'; readonly message: string };
