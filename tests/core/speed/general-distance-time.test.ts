import fc from 'fast-check';
import { MathUtils } from 'three';
import { describe, expect, it } from 'vitest';
import {
  checkKeys,
  generalDistanceTime,
  hermitePiece,
  resolveVelocities,
} from '../../../src/core/speed/general-distance-time';
import { evaluatePolynomial, derivativePolynomial } from '../../../src/core/speed/polynomial';
import { integrate } from './quadrature';

describe('generalDistanceTime', () => {
  it('passes through every key with the given velocity', () => {
    const keys = [
      { t: 0, s: 0, v: 0 },
      { t: 0.3, s: 0.2, v: 1.1 },
      { t: 0.7, s: 0.75, v: 0.9 },
      { t: 1, s: 1, v: 0 },
    ];
    const curve = generalDistanceTime(keys);
    for (const key of keys) {
      expect(curve.position(key.t)).toBe(key.s);
      expect(curve.velocity(key.t)).toBeCloseTo(key.v, 13);
    }
  });

  it('is C¹ at interior keys: s and v agree from both sides (to 1e-12)', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: null },
      { t: 0.25, s: 0.1, v: null },
      { t: 0.6, s: 0.7, v: null },
      { t: 1, s: 1, v: null },
    ]);
    for (const t of [0.25, 0.6]) {
      const before = t - 1e-13;
      expect(Math.abs(curve.position(before) - curve.position(t))).toBeLessThan(1e-12);
      expect(Math.abs(curve.velocity(before) - curve.velocity(t))).toBeLessThan(1e-11);
    }
  });

  it('reproduces a cubic polynomial exactly from its values and slopes', () => {
    const s = (t: number) => t * t * (3 - 2 * t); // smoothstep
    const v = (t: number) => 6 * t * (1 - t);
    const curve = generalDistanceTime([0, 0.4, 1].map((t) => ({ t, s: s(t), v: v(t) })));
    for (let i = 0; i <= 20; i++) {
      const t = i / 20;
      expect(curve.position(t)).toBeCloseTo(s(t), 15);
      expect(curve.velocity(t)).toBeCloseTo(v(t), 14);
      expect(curve.acceleration(t)).toBeCloseTo(6 - 12 * t, 13);
    }
  });

  it('takes Catmull-Rom chord slopes inside and end secants when v is null', () => {
    const keys = [
      { t: 0, s: 0, v: null },
      { t: 0.5, s: 0.2, v: null },
      { t: 1, s: 1, v: null },
    ];
    expect(resolveVelocities(keys)).toEqual([0.4, 1, 1.6]);
  });

  it('is constant speed for keys (0, 0) and (1, 1) without velocities', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0 },
      { t: 1, s: 1 },
    ]);
    for (const t of [0, 0.3, 0.8, 1]) {
      expect(curve.position(t)).toBeCloseTo(t, 15);
      expect(curve.velocity(t)).toBeCloseTo(1, 15);
    }
  });

  it('waits at the first and last key outside their time range', () => {
    const curve = generalDistanceTime([
      { t: 0.2, s: 0.1, v: 1 },
      { t: 0.8, s: 0.9, v: 1 },
    ]);
    expect(curve.position(0)).toBe(0.1);
    expect(curve.velocity(0.1)).toBe(0);
    expect(curve.position(1)).toBe(0.9);
    expect(curve.acceleration(0.95)).toBe(0);
    expect(curve.breakpoints).toEqual([0, 0.2, 0.8, 1]);
  });

  it('uses a quintic piece where an acceleration is given, matching s, v and a at both ends', () => {
    const from = { t: 0.2, s: 0.1, v: 0.5, a: 3 };
    const to = { t: 0.6, s: 0.7, v: 1.2, a: -2 };
    const piece = hermitePiece(from, to);
    expect(piece.degree).toBe(5);
    const h = 0.4;
    const c = piece.coefficients;
    const d1 = derivativePolynomial(c);
    const d2 = derivativePolynomial(d1);
    expect(evaluatePolynomial(c, 0)).toBeCloseTo(0.1, 15);
    expect(evaluatePolynomial(c, 1)).toBeCloseTo(0.7, 14);
    expect(evaluatePolynomial(d1, 0) / h).toBeCloseTo(0.5, 14);
    expect(evaluatePolynomial(d1, 1) / h).toBeCloseTo(1.2, 13);
    expect(evaluatePolynomial(d2, 0) / (h * h)).toBeCloseTo(3, 12);
    expect(evaluatePolynomial(d2, 1) / (h * h)).toBeCloseTo(-2, 12);
  });

  it('makes the acceleration continuous at a key that gives one (both pieces quintic)', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: 0 },
      { t: 0.5, s: 0.5, v: 1.2, a: 0.7 },
      { t: 1, s: 1, v: 0 },
    ]);
    expect(curve.pieces.map((p) => p.degree)).toEqual([5, 5]);
    expect(curve.acceleration(0.5 - 1e-12)).toBeCloseTo(0.7, 9);
    expect(curve.acceleration(0.5)).toBeCloseTo(0.7, 12);
  });

  it('keeps the cubic’s end acceleration where a quintic piece meets a key without one', () => {
    const from = { t: 0, s: 0, v: 0, a: null };
    const to = { t: 1, s: 1, v: 0, a: null };
    const cubic = hermitePiece(from, to);
    const quintic = hermitePiece(from, { ...to, a: 5 });
    const second = (c: readonly number[], u: number) =>
      evaluatePolynomial(derivativePolynomial(derivativePolynomial(c)), u);
    expect(second(quintic.coefficients, 0)).toBeCloseTo(second(cubic.coefficients, 0), 13);
    expect(second(quintic.coefficients, 1)).toBeCloseTo(5, 13);
  });

  it('rejects unordered, too few and non-finite keys with a RangeError', () => {
    expect(() => generalDistanceTime([{ t: 0, s: 0 }])).toThrow(RangeError);
    expect(() =>
      generalDistanceTime([
        { t: 0, s: 0 },
        { t: 0, s: 1 },
      ]),
    ).toThrow(/not later/);
    expect(() =>
      generalDistanceTime([
        { t: 0, s: 0, v: NaN },
        { t: 1, s: 1 },
      ]),
    ).toThrow(/non-finite/);
    expect(() =>
      generalDistanceTime([
        { t: 0, s: 0 },
        { t: 1, s: 1 },
      ]).position(NaN),
    ).toThrow(RangeError);
  });

  it('reports what is wrong with keys without throwing (checkKeys)', () => {
    expect(checkKeys([])).toMatchObject({ ok: false, reason: 'too-few-keys' });
    expect(
      checkKeys([
        { t: 0.5, s: 0 },
        { t: 0.2, s: 1 },
      ]),
    ).toMatchObject({ ok: false, reason: 'not-increasing', index: 1 });
    expect(
      checkKeys([
        { t: 0, s: 0 },
        { t: 1, s: 1 },
      ]),
    ).toEqual({ ok: true });
  });

  it('property: velocity integrates to the change of position on every piece', () => {
    const keyArbitrary = fc.record({
      s: fc.double({ min: -1, max: 2, noNaN: true }),
      v: fc.option(fc.double({ min: -3, max: 3, noNaN: true })),
      a: fc.option(fc.double({ min: -10, max: 10, noNaN: true }), { freq: 3 }),
    });
    fc.assert(
      fc.property(fc.array(keyArbitrary, { minLength: 2, maxLength: 6 }), (raw) => {
        const keys = raw.map((k, i) => ({ ...k, t: i / (raw.length - 1) }));
        const curve = generalDistanceTime(keys);
        for (const piece of curve.pieces) {
          const integral = integrate((t) => curve.velocity(t), piece.start, piece.end, 2);
          expect(integral).toBeCloseTo(curve.position(piece.end) - curve.position(piece.start), 12);
          const accelerationIntegral = integrate(
            (t) => curve.acceleration(t),
            piece.start,
            piece.end,
            2,
          );
          const end = piece.end - 1e-15;
          expect(accelerationIntegral).toBeCloseTo(
            curve.velocity(end) - curve.velocity(piece.start),
            9,
          );
        }
      }),
      { seed: 2016, numRuns: 100 },
    );
  });
});

describe('generalDistanceTime against three.js', () => {
  it('is MathUtils.smoothstep for rest-to-rest keys (cubic Hermite, v = 0 at both ends)', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: 0 },
      { t: 1, s: 1, v: 0 },
    ]);
    for (let i = 0; i <= 64; i++) {
      const t = i / 64;
      expect(Math.abs(curve.position(t) - MathUtils.smoothstep(t, 0, 1))).toBeLessThan(1e-15);
    }
  });

  it('is MathUtils.smootherstep when the keys also give a = 0 (quintic Hermite)', () => {
    const curve = generalDistanceTime([
      { t: 0, s: 0, v: 0, a: 0 },
      { t: 1, s: 1, v: 0, a: 0 },
    ]);
    for (let i = 0; i <= 64; i++) {
      const t = i / 64;
      expect(Math.abs(curve.position(t) - MathUtils.smootherstep(t, 0, 1))).toBeLessThan(1e-15);
    }
  });
});
