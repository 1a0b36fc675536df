/**
 * The speed panel's view model: the words and numbers it shows for a distance–time function
 * (its description, the units of v and a, the speed facts), plain TypeScript with no DOM, tested
 * in Node (tests/ui/speed/model.test.ts).
 */
import { speedExtremes } from '../../core/speed/analysis';
import { formatCssEasing } from '../../core/speed/css-text';
import type { DistanceTime } from '../../core/speed/distance-time';
import type { SpeedSpec } from '../../sim/scene';
import { formatValue } from '../plot/ticks';

export type VelocityUnit = 'path-per-frame' | 'path-per-second' | 'units-per-second';

export const UNIT_LABELS: Record<VelocityUnit, { v: string; a: string }> = {
  'path-per-frame': { v: 'path / frame', a: 'path / frame²' },
  'path-per-second': { v: 'path / s', a: 'path / s²' },
  'units-per-second': { v: 'scene units / s', a: 'scene units / s²' },
};

/**
 * The factors from v(t) and a(t) per unit of normalized time to the chosen unit: divide by the
 * duration T in that time unit (T² for a) and multiply by the path length L for scene units.
 */
export function unitScale(
  unit: VelocityUnit,
  frames: number,
  fps: number,
  length: number,
): { readonly velocity: number; readonly acceleration: number } {
  const duration = unit === 'path-per-frame' ? frames : frames / fps;
  const distance = unit === 'units-per-second' ? length : 1;
  return { velocity: distance / duration, acceleration: distance / (duration * duration) };
}

/**
 * The speed facts under the v(t) plot (core/speed/analysis.ts `speedExtremes`): the top speed
 * and when, the slowest and when, and whether the object ever runs backwards.
 */
export function speedFacts(
  ease: DistanceTime,
  unit: VelocityUnit,
  frames: number,
  fps: number,
  length: number,
): string {
  const extremes = speedExtremes(ease);
  const scale = unitScale(unit, frames, fps, length).velocity;
  const at = (t: number) => formatValue(t * frames, 4);
  const value = (v: number) =>
    Number.isFinite(v) ? `${formatValue(v * scale, 4)} ${UNIT_LABELS[unit].v}` : 'unbounded';
  const top = `Top speed ${value(extremes.maximum)} at frame ${at(extremes.timeOfMaximum)}`;
  const slowest = `slowest ${value(extremes.minimum)} at frame ${at(extremes.timeOfMinimum)}`;
  const back = extremes.minimum < 0 ? '; it runs backwards where v < 0' : '';
  return `${top}; ${slowest}${back}.`;
}

/** A line of text naming the function and its parameters in frames. */
export function describeSpeed(spec: SpeedSpec, frames: number): string {
  const f = (t: number) => formatValue(t * frames, 4);
  switch (spec.kind) {
    case 'constant':
      return 'constant speed';
    case 'sine':
      return 'sine ease in / ease out';
    case 'sine-cruise':
      return `sine ease in until frame ${f(spec.t1)}, constant speed, sine ease out from frame ${f(spec.t2)}`;
    case 'parabolic':
      return `constant acceleration until frame ${f(spec.t1)}, constant speed, deceleration from frame ${f(spec.t2)}`;
    case 'keys':
      return `${spec.keys.length} keys${spec.monotone ? ', kept monotone' : ''}`;
    case 'css':
      return `CSS ${formatCssEasing(spec, { decimals: 4 })}`;
  }
}

/** Two specs describe the same function (same kind and numbers). */
export function sameSpeedSpec(a: SpeedSpec, b: SpeedSpec): boolean {
  const close = (x: number, y: number) => Math.abs(x - y) < 1e-12;
  if (a.kind !== b.kind) return false;
  if (
    (a.kind === 'sine-cruise' || a.kind === 'parabolic') &&
    (b.kind === 'sine-cruise' || b.kind === 'parabolic')
  ) {
    return close(a.t1, b.t1) && close(a.t2, b.t2);
  }
  if (a.kind === 'css' && b.kind === 'css') {
    return close(a.x1, b.x1) && close(a.y1, b.y1) && close(a.x2, b.x2) && close(a.y2, b.y2);
  }
  if (a.kind === 'keys' && b.kind === 'keys') return JSON.stringify(a) === JSON.stringify(b);
  return true;
}
