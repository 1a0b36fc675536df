/**
 * The heavy jobs themselves, as plain functions of plain data (protocol.ts), so they run the
 * same in the worker (heavy.worker.ts) and, for tests and as a fallback where workers are
 * unavailable, on the calling thread.
 */
import { fitBSpline, type BSplineFit, type TimedSample } from '../../core/fitting/bspline-fit';
import { parameter, arcLength } from '../../core/units';
import { createSurface } from '../../core/surface';
import { curveOf, parametrizationOf } from '../build-curve';
import { SCENE_LIMITS } from '../limits';
import type { CurveSpec, SurfaceSceneSpec } from '../scene';
import { computeSurfacePathsData } from '../surface/paths-data';
import type { CurveWork, FitJobOptions, SurfacePathsWork } from './protocol';

export type Progress = (fraction: number) => void;

export function runFit(
  samples: readonly TimedSample[],
  options: FitJobOptions,
  onProgress: Progress,
): BSplineFit {
  const fit = fitBSpline(samples, { ...options, onProgress });
  onProgress(1);
  return fit;
}

/** Progress is reported every this many line samples (cheap: one message per ~1 ms of work). */
const PROGRESS_EVERY = 256;

export function runCurve(spec: CurveSpec, lineSamples: number, onProgress: Progress): CurveWork {
  const count = Math.max(1, Math.floor(lineSamples));
  const curve = curveOf(spec);
  const parametrization = parametrizationOf(spec);
  // The table build is about half of the work for the curves this is used for.
  onProgress(0.5);
  const linePositions = new Float32Array((count + 1) * 3);
  const parametersAtEqualArcLength = new Float64Array(count + 1);
  const length = parametrization.length;
  for (let i = 0; i <= count; i++) {
    const p = curve.point(parameter(i / count));
    linePositions[i * 3] = p[0];
    linePositions[i * 3 + 1] = p[1];
    linePositions[i * 3 + 2] = p[2];
    parametersAtEqualArcLength[i] = parametrization.parameterAtArcLength(
      arcLength((length * i) / count),
    );
    if (i % PROGRESS_EVERY === 0 && i > 0) onProgress(0.5 + (0.5 * i) / count);
  }
  onProgress(1);
  const evaluations = parametrization.evaluations;
  return {
    length,
    cells: parametrization.cells,
    evaluations: evaluations.points + evaluations.firstDerivatives + evaluations.secondDerivatives,
    linePositions,
    parametersAtEqualArcLength,
  };
}

/**
 * The surface's four paths between A and B (the same computation as sim/surface/edits.ts
 * `computeSurfacePaths`), with the fraction done after each of the four paths.
 */
export function runSurfacePaths(spec: SurfaceSceneSpec, onProgress: Progress): SurfacePathsWork {
  const surface = createSurface(spec.surface);
  if (!surface.ok) return { ok: false, message: surface.error.message };
  onProgress(0);
  let work: SurfacePathsWork;
  try {
    work = {
      ok: true,
      paths: computeSurfacePathsData(
        surface.surface,
        spec.a,
        spec.b,
        SCENE_LIMITS.surfaceGrid,
        onProgress,
      ),
    };
  } catch (error) {
    work = { ok: false, message: error instanceof Error ? error.message : String(error) };
  }
  onProgress(1);
  return work;
}
