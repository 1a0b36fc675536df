/**
 * The distance–time function s(t) of a SpeedSpec, for the editor's plots and warnings: the
 * core's function for each kind. A keyed spec with `monotone` set uses the Fritsch–Carlson
 * velocities (the core's `monotoneKeys`), as the motion does.
 */
import { constantSpeed } from '../../core/speed/constant-speed';
import { cssCubicBezier } from '../../core/speed/css-cubic-bezier';
import type { DistanceTime } from '../../core/speed/distance-time';
import { easeParabolic } from '../../core/speed/ease-parabolic';
import { easeSine } from '../../core/speed/ease-sine';
import { easeSineCruise } from '../../core/speed/ease-sine-cruise';
import { generalDistanceTime } from '../../core/speed/general-distance-time';
import { monotoneKeys } from '../../core/speed/monotone-fix';
import type { SpeedSpec } from '../../sim/scene';

export function speedFunction(spec: SpeedSpec): DistanceTime {
  switch (spec.kind) {
    case 'constant':
      return constantSpeed;
    case 'sine':
      return easeSine;
    case 'sine-cruise':
      return easeSineCruise(spec.t1, spec.t2);
    case 'parabolic':
      return easeParabolic(spec.t1, spec.t2);
    case 'keys':
      return generalDistanceTime(spec.monotone ? monotoneKeys(spec.keys) : spec.keys);
    case 'css':
      return cssCubicBezier(spec.x1, spec.y1, spec.x2, spec.y2);
  }
}
