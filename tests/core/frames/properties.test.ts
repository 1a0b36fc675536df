import fc from 'fast-check';
import { describe, it } from 'vitest';
import { createArcLengthParametrization } from '../../../src/core/arc-length/parametrization';
import { createSpline } from '../../../src/core/curves/spline';
import { bankedFrameAt } from '../../../src/core/frames/banking';
import { anticipationFrameAt } from '../../../src/core/frames/anticipation';
import { isFiniteFrame, orthonormalityError, type Frame } from '../../../src/core/frames/frame';
import { createFrameTrack, FRAME_METHODS } from '../../../src/core/frames/frame-track';
import type { Vec3 } from '../../../src/core/vector';

// Scene coordinates: 0 or at least 1e-6 in size (the editor's resolution). Coordinates in the
// subnormal range (≲ 1e-300, which fast-check likes to generate) are outside what frames promise.
const coordinate = fc
  .double({ min: -5, max: 5, noNaN: true })
  .map((x) => (Math.abs(x) < 1e-6 ? 0 : x));
const point = fc.tuple(coordinate, coordinate, coordinate) as fc.Arbitrary<Vec3>;

/** Random, straight, planar and degenerate control polygons (constant, repeated points). */
const polygon: fc.Arbitrary<Vec3[]> = fc.oneof(
  fc.array(point, { minLength: 1, maxLength: 7 }),
  fc
    .tuple(
      point,
      point,
      fc.array(fc.double({ min: -1, max: 2, noNaN: true }), { minLength: 2, maxLength: 6 }),
    )
    .map(([a, b, ts]) =>
      ts.map(
        (t) =>
          [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])] as Vec3,
      ),
    ),
  fc
    .array(fc.tuple(coordinate, coordinate), { minLength: 2, maxLength: 6 })
    .map((xy) => xy.map(([x, y]) => [x, y, 0] as Vec3)),
  point.map((p) => [p, p, p, p]),
  fc.array(point, { minLength: 2, maxLength: 4 }).map((ps) => ps.flatMap((p) => [p, p])),
);

const family = fc.constantFrom(
  'catmull-rom',
  'bezier',
  'bspline',
  'polyline',
  'hermite',
) as fc.Arbitrary<'catmull-rom' | 'bezier' | 'bspline' | 'polyline' | 'hermite'>;

const sound = (f: Frame): boolean => isFiniteFrame(f) && orthonormalityError(f) < 1e-9;

describe('frames on random curves (property)', () => {
  it('every method, banked and anticipating frames are finite and orthonormal (1e-9), also on straight, planar and degenerate curves', () => {
    fc.assert(
      fc.property(
        polygon,
        family,
        fc.boolean(),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, kind, closed, f) => {
          const curve = createSpline({ type: kind, points, closed });
          const path = createArcLengthParametrization(curve);
          const s = f * path.length;
          for (const method of FRAME_METHODS) {
            const track = createFrameTrack(path, { method, steps: 16, closed });
            if (!track.frames.every(sound)) return false;
            if (!sound(track.frameAt(s))) return false;
          }
          const banked = bankedFrameAt(path, s, 7, { lookAhead: 0.3 });
          const ahead = anticipationFrameAt(path, s, 0.5, { closed });
          return sound(banked.frame) && Number.isFinite(banked.angle) && sound(ahead.frame);
        },
      ),
      { numRuns: 40 },
    );
  });
});
