import { describe, expect, it } from 'vitest';
import { createBezier } from '../../../src/core/curves/bezier';
import { createHelix } from '../../../src/core/curves/helix';
import { createPolyline } from '../../../src/core/curves/polyline';
import { createSpline } from '../../../src/core/curves/spline';
import {
  curvatureVector,
  parameterAt,
  samplePath,
  samplePositionsAndTangents,
} from '../../../src/core/frames/samples';
import { maxAbsDifference } from '../../../src/core/vector';
import { parametrize } from './fixtures';

describe('samplePath', () => {
  it('samples at equal arc-length steps: on a helix, P(s_i) at θ = s_i/a (1e-10)', () => {
    const helix = createHelix(1, 0.5, 1);
    const path = parametrize(helix);
    const a = Math.hypot(1, 0.5);
    for (const p of samplePath(path, 20)) {
      const theta = p.s / a;
      expect(
        maxAbsDifference(p.position, [Math.cos(theta), Math.sin(theta), 0.5 * theta]),
      ).toBeLessThan(1e-10);
    }
  });

  it('gives the helix’s curvature vector: κ = r/(r² + c²) towards the axis (1e-14)', () => {
    const path = parametrize(createHelix(2, 0.5, 1));
    for (const p of samplePath(path, 8)) {
      const kappa = 2 / (4 + 0.25);
      const towardAxis = [-p.position[0] / 2, -p.position[1] / 2, 0] as const;
      expect(
        maxAbsDifference(p.curvatureVector, [kappa * towardAxis[0], kappa * towardAxis[1], 0]),
      ).toBeLessThan(1e-14);
    }
  });

  it('on a constant curve, every tangent is the default x axis', () => {
    const samples = samplePath(
      parametrize(
        createBezier([
          [2, 2, 2],
          [2, 2, 2],
        ]),
      ),
      4,
    );
    for (const p of samples) {
      expect(p.tangent).toEqual([1, 0, 0]);
      expect(p.tangentSource).toBe('default');
    }
  });

  it('where P′ = 0 inside a polyline with a repeated point, takes P″ or a neighbour’s tangent, never NaN', () => {
    const samples = samplePath(
      parametrize(
        createPolyline([
          [0, 0, 0],
          [1, 0, 0],
          [1, 0, 0],
          [1, 2, 0],
        ]),
      ),
      30,
    );
    for (const p of samples) expect(p.tangent.every(Number.isFinite)).toBe(true);
  });

  it('refuses a non-integer step count', () => {
    expect(() => samplePath(parametrize(createHelix(1, 0, 1)), 2.5)).toThrow(RangeError);
  });
});

describe('parameterAt', () => {
  it('on a closed Bézier of length 2.6e-23 (found by the properties; u(s) was NaN there), stays in [0, 1]', () => {
    const curve = createSpline({
      type: 'bezier',
      points: [
        [1.4229906597824645e-23, 0, 0],
        [1.4229906597824645e-23, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ],
      closed: true,
    });
    const path = parametrize(curve);
    const u = parameterAt(path, path.length / 2);
    expect(u).toBeGreaterThanOrEqual(0);
    expect(u).toBeLessThanOrEqual(1);
    expect(samplePath(path, 4).every((p) => p.position.every(Number.isFinite))).toBe(true);
  });
});

describe('samplePositionsAndTangents', () => {
  it('equals samplePath’s positions and tangents exactly', () => {
    const path = parametrize(createHelix(1, 0.3, 2));
    const full = samplePath(path, 50);
    const lean = samplePositionsAndTangents(path, 50);
    full.forEach((p, i) => {
      expect(lean.positions[i]).toEqual(p.position);
      expect(lean.tangents[i]).toEqual(p.tangent);
    });
  });

  it('curvatureVector where |P′|⁴ underflows (P′ = 1e-100 x, P″ = 1e-200 y): exactly (0, 1, 0)', () => {
    expect(curvatureVector([1e-100, 0, 0], [0, 1e-200, 0])).toEqual([0, 1, 0]);
  });
});
