// The Parameter brand at the type level: `curve.point(s)` with an arc length s does not compile.
// The `@ts-expect-error` lines are checked by `npx tsc -p tsconfig.json --noEmit` (tsconfig.json
// includes tests/): should the brand stop refusing an ArcLength, each line becomes an unused
// directive, itself a compile error. The runtime assertions show the calls that do compile.
import { describe, expect, it } from 'vitest';
import { createArcLengthParametrization } from '../../../src/core/arc-length';
import {
  createCatmullRom,
  createCubicBezier,
  createHelix,
  createSpline,
  type Curve,
} from '../../../src/core/curves';
import {
  arcLength,
  parameter,
  radians,
  seconds,
  type ArcLength,
  type Parameter,
} from '../../../src/core/units';
import type { Vec3 } from '../../../src/core/vector';

const line: readonly Vec3[] = [
  [0, 0, 0],
  [1, 0, 0],
  [2, 1, 0],
];
const bezier = createCubicBezier([0, 0, 0], [1, 2, 0], [3, 2, 0], [4, 0, 0]);

describe('Parameter brand', () => {
  it('where u is a plain number (a literal, arithmetic, a loop index), point and derivatives take it', () => {
    const curve: Curve = bezier;
    const n = 4;
    for (let i = 0; i <= n; i++) {
      expect(curve.point(i / n)).toEqual(bezier.point(parameter(i / n)));
    }
    expect(curve.firstDerivative(0.5)).toEqual(bezier.firstDerivative(parameter(0.5)));
    expect(curve.secondDerivative(0.25 + 0.25)).toEqual(bezier.secondDerivative(0.5));
  });

  it('where s is an ArcLength, point, firstDerivative and secondDerivative refuse it (compile error)', () => {
    const measure = createArcLengthParametrization(bezier);
    const s: ArcLength = arcLength(measure.length / 2);
    const curve: Curve = bezier;
    // @ts-expect-error an arc length is not a curve parameter: map it with parameterAtArcLength
    curve.point(s);
    // @ts-expect-error an arc length is not a curve parameter
    curve.firstDerivative(s);
    // @ts-expect-error an arc length is not a curve parameter
    curve.secondDerivative(s);
    // @ts-expect-error the family types inherit the brand from Curve
    bezier.point(s);
    const spline = createSpline({ type: 'catmull-rom', points: line });
    const helix = createHelix(1, 0.2, 2);
    const catmullRom = createCatmullRom(line);
    // @ts-expect-error the same through the spline factory the scene uses
    spline.point(s);
    // @ts-expect-error and through the other families
    helix.firstDerivative(s);
    // @ts-expect-error the length itself is an ArcLength
    catmullRom.secondDerivative(measure.length);
    // The right way: s → u first. The same point, by the parametrization's own path.
    const u: Parameter = measure.parameterAtArcLength(s);
    expect(curve.point(u)).toEqual(measure.pointAtArcLength(s));
  });

  it('where a value carries another brand (Seconds, Radians), it is refused as well', () => {
    // @ts-expect-error time is not a curve parameter
    bezier.point(seconds(0.5));
    // @ts-expect-error an angle is not a curve parameter
    bezier.point(radians(0.5));
    expect(bezier.point(0.5)).toEqual(bezier.point(parameter(0.5)));
  });

  it('where a Parameter is given where an ArcLength is expected, it is refused (the other way round)', () => {
    const measure = createArcLengthParametrization(bezier);
    const u = parameter(0.5);
    // @ts-expect-error a curve parameter is not an arc length: use arcLengthAt(u)
    measure.pointAtArcLength(u);
    expect(measure.arcLengthAt(u)).toBeGreaterThan(0);
  });
});
