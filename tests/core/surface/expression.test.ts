import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  differentiateExpression,
  evaluateExpression,
  parseExpression,
} from '../../../src/core/surface/expression';
import { createPresetSurface, type SurfacePreset } from '../../../src/core/surface/presets';
import { createSurface } from '../../../src/core/surface/surface-spec';

const value = (text: string, x: number, z: number) => {
  const parsed = parseExpression(text);
  if (!parsed.ok) throw new Error(parsed.error.message);
  return evaluateExpression(parsed.tree, x, z);
};
const jet = (text: string, x: number, z: number) => {
  const parsed = parseExpression(text);
  if (!parsed.ok) throw new Error(parsed.error.message);
  return differentiateExpression(parsed.tree, x, z);
};

describe('parseExpression', () => {
  it('reads ^ as a right-associative power that binds tighter than a leading minus', () => {
    expect(value('2^3^2', 0, 0)).toBe(512);
    expect(value('-x^2', 3, 0)).toBe(-9);
    expect(value('(-x)^2', 3, 0)).toBe(9);
    expect(value('2*-x^2', 3, 0)).toBe(-18);
    expect(value('2^-x^2', 1, 0)).toBe(0.5);
  });

  it('knows pi, e and the functions', () => {
    expect(
      value('sin(pi/2) + ln(e) + sqrt(16) + atan2(1, 1)*4/pi + hypot(3, 4)', 0, 0),
    ).toBeCloseTo(12, 14);
    expect(value('min(x, z) + max(x, z)', 2, 5)).toBe(7);
  });

  it.each([
    ['x + ', 4, /Expected expression/],
    ['2 x', 2, /missing operator/],
    ['x % 2', 2, /Unexpected "%"/],
    ['1 + foo(x)', 4, /unknown function "foo"/],
    ['3*sin(x, z)', 2, /sin takes 1 argument, got 2/],
    ['x + a', 4, /unknown name "a"/],
    ['y + 1', 0, /y is the height/],
    ['x + "s"', 4, /only numbers/],
    ['(x + 1', 6, /Unclosed|Expected/],
    ['', 0, /empty/],
  ])('reports %j at position %i', (text, position, message) => {
    const parsed = parseExpression(text);
    expect(parsed.ok).toBe(false);
    if (parsed.ok) return;
    expect(parsed.error.position).toBe(position);
    expect(parsed.error.message).toMatch(message);
  });

  it('never evaluates JavaScript: member access and calls on values are refused', () => {
    for (const text of ['constructor.constructor("x")()', 'x.toString()', '[1, 2]', 'this']) {
      expect(parseExpression(text).ok).toBe(false);
    }
  });
});

describe('differentiateExpression (forward-mode jets)', () => {
  it('gives the exact gradient and Hessian of a polynomial', () => {
    // f = x³z − 2xz² + 5: f_x = 3x²z − 2z², f_z = x³ − 4xz, f_xx = 6xz, f_xz = 3x² − 4z, f_zz = −4x.
    const [f, fx, fz, fxx, fxz, fzz] = jet('x^3*z - 2*x*z^2 + 5', 1.5, -0.5);
    expect(f).toBeCloseTo(1.5 ** 3 * -0.5 - 2 * 1.5 * 0.25 + 5, 14);
    expect(fx).toBeCloseTo(3 * 2.25 * -0.5 - 2 * 0.25, 14);
    expect(fz).toBeCloseTo(1.5 ** 3 + 4 * 1.5 * 0.5, 14);
    expect(fxx).toBeCloseTo(6 * 1.5 * -0.5, 14);
    expect(fxz).toBeCloseTo(3 * 2.25 + 2, 14);
    expect(fzz).toBeCloseTo(-6, 14);
  });

  it('agrees with the presets’ closed forms on the same formulas', () => {
    const cases: [SurfacePreset, string][] = [
      [{ preset: 'paraboloid', curvature: 0.3 }, '0.3*(x^2 + z^2)'],
      [{ preset: 'saddle', curvature: 0.25 }, '0.25*(x^2 - z^2)'],
      [
        { preset: 'terrain', amplitude: 0.8, frequencyX: 1.3, frequencyZ: 0.7 },
        '0.8*sin(1.3*x)*cos(0.7*z)',
      ],
      [
        {
          preset: 'hills',
          hills: [
            { x: 0.5, z: -1, height: 1.2, width: 0.8 },
            { x: -1, z: 1, height: -0.5, width: 1.1 },
          ],
        },
        '1.2*exp(-((x-0.5)^2 + (z+1)^2)/(2*0.8^2)) - 0.5*exp(-((x+1)^2 + (z-1)^2)/(2*1.1^2))',
      ],
    ];
    fc.assert(
      fc.property(
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (x, z) => {
          for (const [preset, text] of cases) {
            const surface = createPresetSurface(preset);
            const [f, fx, fz, fxx, fxz, fzz] = jet(text, x, z);
            expect(f).toBeCloseTo(surface.height(x, z), 12);
            const g = surface.gradient(x, z);
            const h = surface.hessian(x, z);
            expect(fx).toBeCloseTo(g[0], 12);
            expect(fz).toBeCloseTo(g[1], 12);
            expect(fxx).toBeCloseTo(h[0], 12);
            expect(fxz).toBeCloseTo(h[1], 12);
            expect(fzz).toBeCloseTo(h[2], 12);
          }
        },
      ),
      { numRuns: 40 },
    );
  });

  it('differentiates every function (central differences of the exact first derivatives agree to 1e-6)', () => {
    const text =
      'sin(x)*cos(z) + tan(x/3) + asin(x/4) + acos(z/4) + atan(x*z) + sinh(x/2) + cosh(z/2) + tanh(x) + exp(z/3) + log(x + 4) + sqrt(z + 4) + abs(x - 5) + pow(x + 4, z/3) + atan2(z, x + 4) + hypot(x, z + 4) + (x + 4)^(z/2)';
    const h = 1e-5;
    for (const [x, z] of [
      [0.3, -0.7],
      [1.1, 0.4],
    ] as const) {
      const j = jet(text, x, z);
      const jx = [jet(text, x + h, z), jet(text, x - h, z)];
      const jz = [jet(text, x, z + h), jet(text, x, z - h)];
      expect(j[1]).toBeCloseTo((jx[0]![0] - jx[1]![0]) / (2 * h), 6);
      expect(j[2]).toBeCloseTo((jz[0]![0] - jz[1]![0]) / (2 * h), 6);
      expect(j[3]).toBeCloseTo((jx[0]![1] - jx[1]![1]) / (2 * h), 5);
      expect(j[4]).toBeCloseTo((jz[0]![1] - jz[1]![1]) / (2 * h), 5);
      expect(j[5]).toBeCloseTo((jz[0]![2] - jz[1]![2]) / (2 * h), 5);
    }
  });
});

describe('createSurface', () => {
  it('returns the parse error with its position for a bad formula', () => {
    const result = createSurface({ kind: 'expression', text: 'sin(x) + + ' });
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error.position).toBeGreaterThan(0);
  });

  it('refuses empty or NaN bounds with a RangeError', () => {
    expect(() =>
      createSurface({
        kind: 'expression',
        text: 'x',
        bounds: { minX: 0, maxX: 0, minZ: 0, maxZ: 1 },
      }),
    ).toThrow(RangeError);
    expect(() =>
      createSurface({
        kind: 'preset',
        preset: 'saddle',
        curvature: 1,
        bounds: { minX: Number.NaN, maxX: 1, minZ: 0, maxZ: 1 },
      }),
    ).toThrow(RangeError);
  });
});
