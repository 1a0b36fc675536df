import { describe, expect, it } from 'vitest';
import { createHelix } from '../../../src/core/curves/helix';
import { doubleReflectionFrames } from '../../../src/core/frames/double-reflection';
import {
  helixFrenetFrame,
  helixRotationMinimizingFrame,
} from '../../../src/core/frames/helix-frame';
import { rotationMethodFrames } from '../../../src/core/frames/rotation-method';
import { samplePath } from '../../../src/core/frames/samples';
import { normalAngle, parametrize } from './fixtures';

// Helix r = 1, c = 0.5, two turns: κ = 0.8, τ = 0.4, the RMF rolls by −τL ≈ −5.62 rad against Frenet.
const helix = createHelix(1, 0.5, 2);
const path = parametrize(helix);
const exactEnd = helixRotationMinimizingFrame(helix, 1);

function endErrors(steps: number): { reflection: number; rotation: number } {
  const samples = samplePath(path, steps);
  const start = helixFrenetFrame(helix, 0).normal;
  const tangents = samples.map((p) => p.tangent);
  const reflection = doubleReflectionFrames(
    samples.map((p) => p.position),
    tangents,
    start,
  )[steps]!;
  const rotation = rotationMethodFrames(tangents, start)[steps]!;
  return {
    reflection: normalAngle(reflection, exactEnd),
    rotation: normalAngle(rotation, exactEnd),
  };
}

describe('convergence against the helix’s exact rotation-minimizing frame', () => {
  const steps = [16, 32, 64, 128];
  const errors = steps.map(endErrors);
  const orders = (pick: (e: { reflection: number; rotation: number }) => number) =>
    errors.slice(1).map((e, i) => Math.log2(pick(errors[i]!) / pick(e)));

  it('double reflection converges with order ≥ 3.8 (measured 4.0)', () => {
    for (const order of orders((e) => e.reflection)) expect(order).toBeGreaterThanOrEqual(3.8);
  });

  it('the rotation method converges with order 2 (within 0.1)', () => {
    for (const order of orders((e) => e.rotation)) expect(Math.abs(order - 2)).toBeLessThan(0.1);
  });

  it('at 64 steps double reflection is over 1000× closer than the rotation method', () => {
    const at64 = errors[2]!;
    expect(at64.rotation / at64.reflection).toBeGreaterThan(1000);
  });

  it('the closed form is rotation-minimizing: r′·B = 0 (Richardson-extrapolated differences, 1e-10)', () => {
    // r′ ∥ T ⇔ r′·B = 0 for a unit r ⊥ T. A test of the reference itself, so differences are fine.
    const derivative = (u: number, h: number) => {
      const before = helixRotationMinimizingFrame(helix, u - h).normal;
      const after = helixRotationMinimizingFrame(helix, u + h).normal;
      return after.map((x, i) => (x - before[i]!) / (2 * h));
    };
    for (const u of [0.1, 0.37, 0.8]) {
      const coarse = derivative(u, 1e-4);
      const fine = derivative(u, 5e-5);
      const change = fine.map((x, i) => (4 * x - coarse[i]!) / 3);
      const b = helixRotationMinimizingFrame(helix, u).binormal;
      const across = change[0]! * b[0] + change[1]! * b[1] + change[2]! * b[2];
      const along = Math.hypot(...change);
      expect(along).toBeGreaterThan(1);
      expect(Math.abs(across)).toBeLessThan(1e-10);
    }
  });
});
