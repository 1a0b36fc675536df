/**
 * The orientation plots of the panel, one series per method so the lecture's claims are seen:
 *
 * - angle travelled from the first key against frames: slerp's is a straight line between keys
 *   (constant speed), lerp's and nlerp's are S-shaped, a slerp chain bends at every key;
 * - angular speed |ω| against frames: slerp's is flat between keys and jumps at keys (the chain's
 *   kinks), squad's and Bézier's are continuous;
 * - |q| of lerp: it dips below 1 between keys (lerp cuts through the inside of the sphere).
 *
 * The angle is that of q₁⁻¹·q on S³, θ = 2·atan2(|v|, w) ∈ [0°, 360°], so the long path shows as
 * going beyond 180°. Speeds come from the core's exact angular velocity, not from differences.
 */
import type { OrientationMethod, OrientationSpec } from '../../sim/scene';
import { METHOD_COLORS, METHOD_LABELS, ORIENTATION_METHODS } from '../../sim/orientation/palette';
import { angleFrom } from '../../core/rotation/rotation-vector';
import { orientationPath, sampleFrames, type OrientationPath } from '../../sim/orientation/paths';
import { createPlot, type Plot, type PlotPoint, type PlotSeries } from '../plot/plot';

const DEGREES_PER_RADIAN = 180 / Math.PI;

/** Every method's path over the timeline, with the angles in degrees: what the plots draw. */
export interface OrientationCurves {
  readonly frames: readonly number[];
  readonly paths: ReadonlyMap<OrientationMethod, OrientationPath>;
  /** Angle from the first key (degrees), per method, per sample. */
  readonly angles: ReadonlyMap<OrientationMethod, readonly number[]>;
  /** |ω| in degrees per frame, per method, per sample. */
  readonly speeds: ReadonlyMap<OrientationMethod, readonly number[]>;
}

/** The curves of a keyed spec over `frames` frames; null without keys. */
export function orientationCurves(spec: OrientationSpec, frames: number): OrientationCurves | null {
  const first = spec.keys[0];
  if (first === undefined) return null;
  const sampleAt = sampleFrames(frames);
  const paths = new Map<OrientationMethod, OrientationPath>();
  const angles = new Map<OrientationMethod, number[]>();
  const speeds = new Map<OrientationMethod, number[]>();
  for (const method of ORIENTATION_METHODS) {
    const path = orientationPath(spec, method, sampleAt);
    if (path === null) return null;
    paths.set(method, path);
    angles.set(
      method,
      path.samples.map((s) => angleFrom(first.q, s.rotation) * DEGREES_PER_RADIAN),
    );
    speeds.set(
      method,
      path.angularSpeed.map((w) => w * DEGREES_PER_RADIAN),
    );
  }
  return { frames: sampleAt, paths, angles, speeds };
}

export interface OrientationPlots {
  readonly element: HTMLElement;
  readonly angle: Plot;
  readonly speed: Plot;
  readonly norm: Plot;
  /** Redraw from new curves (null: nothing to compare, the plots are hidden). */
  setCurves(curves: OrientationCurves | null, frames: number, keyFrames: readonly number[]): void;
  setCursor(frame: number): void;
  dispose(): void;
}

const LINE_STYLES: Readonly<Record<OrientationMethod, Partial<PlotSeries>>> = {
  lerp: { width: 3 },
  nlerp: { dash: [6, 4] },
  slerp: { width: 3 },
  squad: { dash: [6, 4] },
  bezier: { dash: [2, 4] },
};

const zip = (xs: readonly number[], ys: readonly number[]): PlotPoint[] =>
  xs.map((x, i) => [x, ys[i]!] as const);

export function createOrientationPlots(container: HTMLElement): OrientationPlots {
  const element = document.createElement('div');
  element.className = 'orientation-plots';
  container.append(element);
  const frameAxis = { label: 't', unit: 'frames', min: 0, max: 1 };
  const angle = createPlot(element, {
    title: 'Angle from the first key',
    x: frameAxis,
    y: { label: 'θ', unit: '°', min: 0 },
    height: 170,
  });
  const speed = createPlot(element, {
    title: 'Angular speed |ω|',
    x: frameAxis,
    y: { label: '|ω|', unit: '° / frame', min: 0 },
    height: 150,
  });
  const norm = createPlot(element, {
    title: 'Length |q| of the lerped quaternion (1 = on the unit sphere)',
    x: frameAxis,
    y: { label: '|q|', min: 0, max: 1.05 },
    height: 130,
  });
  const plots = [angle, speed, norm];

  return {
    element,
    angle,
    speed,
    norm,
    setCurves(curves, frames, keyFrames) {
      element.hidden = curves === null;
      for (const plot of plots) plot.setAxes({ min: 0, max: frames });
      if (curves === null) return;
      const series = (values: ReadonlyMap<OrientationMethod, readonly number[]>): PlotSeries[] =>
        ORIENTATION_METHODS.map((method) => ({
          id: method,
          label: METHOD_LABELS[method],
          color: METHOD_COLORS[method],
          points: zip(curves.frames, values.get(method)!),
          // Coinciding series stay visible: nlerp draws over lerp (same rotation), squad and
          // Bézier over slerp (the same arc for two keys), so those on top are dashed.
          ...LINE_STYLES[method],
        }));
      angle.setSeries(series(curves.angles));
      speed.setSeries(series(curves.speeds));
      const lerp = curves.paths.get('lerp')!;
      norm.setSeries([
        {
          id: 'lerp-norm',
          label: '|q| lerp',
          color: METHOD_COLORS.lerp,
          points: zip(
            curves.frames,
            lerp.samples.map((s) => s.norm),
          ),
        },
        {
          id: 'unit',
          label: 'unit sphere',
          color: '#8a96a3',
          points: [
            [0, 1],
            [frames, 1],
          ],
          dash: [2, 3],
          width: 1,
        },
      ]);
      const keyMarkers = keyFrames.map((f) => ({
        x: f,
        y: 0,
        color: '#1d2733',
        shape: 'tick' as const,
      }));
      angle.setMarkers(keyMarkers);
      speed.setMarkers(keyMarkers);
    },
    setCursor(frame) {
      for (const plot of plots) plot.setCursor(frame);
    },
    dispose() {
      for (const plot of plots) plot.dispose();
      element.remove();
    },
  };
}
