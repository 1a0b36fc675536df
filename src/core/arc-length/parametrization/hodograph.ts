/**
 * P′ and P″ of the curves whose pieces are polynomials of degree ≤ 3 (Bézier curves of degree
 * 1–3, piecewise cubics such as Catmull-Rom and Hermite splines), evaluated in line from their
 * own coefficients, so the build's hundreds of speed samples are plain arithmetic: no call
 * through the Curve interface (a call site that sees every curve family is megamorphic), no
 * array per sample. Exact, like the curves' own derivatives (the same polynomials; rounding may
 * differ in the last ulps).
 *
 * Each piece's hodograph is stored as a quadratic in Bernstein form on its local parameter
 * s ∈ [0, 1]: P′ = m (h₀(1 − s)² + 2h₁ s(1 − s) + h₂ s²) and P″ = 2m² ((h₁ − h₀)(1 − s) +
 * (h₂ − h₁) s), m = ds/du (1 for a Bézier curve, the segment count for a uniform piecewise
 * cubic). A cubic Bézier has hᵢ = 3(Bᵢ₊₁ − Bᵢ); lower degrees are degree-elevated; a power-form
 * segment c + 2b s + 3a s² has h₀ = c, h₁ = c + b, h₂ = c + 2b + 3a.
 */
import type { BezierCurve } from '../../curves/bezier';
import type { Curve } from '../../curves/curve';
import type { CubicSegment, PiecewiseCubicCurve } from '../../curves/piecewise-cubic';
import { segmentIndex } from '../../curves/segments';
import type { Vec3 } from '../../vector';

/** P′ · P″ and |P″| with the speed at one u: what a cell boundary needs. */
export interface HodographNode {
  readonly u: number;
  readonly speed: number;
  readonly rate: number;
  readonly bend: number;
}

export class Hodograph {
  /** Per piece 9 numbers: h₀, h₁, h₂ (x, y, z each). */
  private readonly data: number[];
  private readonly count: number;

  constructor(data: number[], count: number) {
    this.data = data;
    this.count = count;
  }

  /** |P′(u)| inside a piece (u not at a breakpoint, or at one: the piece starting there). */
  speed(u: number): number {
    const count = this.count;
    const i = count === 1 ? 0 : segmentIndex(u, count);
    const s = count === 1 ? u : u * count - i;
    const k = 1 - s;
    const w0 = k * k;
    const w1 = 2 * k * s;
    const w2 = s * s;
    const h = this.data;
    const o = 9 * i;
    const x =
      count * (w0 * (h[o] as number) + w1 * (h[o + 3] as number) + w2 * (h[o + 6] as number));
    const y =
      count * (w0 * (h[o + 1] as number) + w1 * (h[o + 4] as number) + w2 * (h[o + 7] as number));
    const z =
      count * (w0 * (h[o + 2] as number) + w1 * (h[o + 5] as number) + w2 * (h[o + 8] as number));
    return Math.sqrt(x * x + y * y + z * z);
  }

  /**
   * Speed, P′ · P″ and |P″| at u; `fromLeft` at a breakpoint takes the piece that ends there
   * (its exact left limit).
   */
  node(u: number, fromLeft: boolean): HodographNode {
    const count = this.count;
    let i: number;
    let s: number;
    if (count === 1) {
      i = 0;
      s = u;
    } else if (fromLeft) {
      i = Math.min(count - 1, Math.max(0, Math.round(u * count) - 1));
      s = u * count - i;
    } else {
      i = segmentIndex(u, count);
      s = u * count - i;
    }
    const k = 1 - s;
    const w0 = k * k;
    const w1 = 2 * k * s;
    const w2 = s * s;
    const h = this.data;
    const o = 9 * i;
    const second = 2 * count * count;
    let speed2 = 0;
    let rate = 0;
    let bend2 = 0;
    for (let c = 0; c < 3; c++) {
      const h0 = h[o + c] as number;
      const h1 = h[o + 3 + c] as number;
      const h2 = h[o + 6 + c] as number;
      const d1 = count * (w0 * h0 + w1 * h1 + w2 * h2);
      const d2 = second * ((h1 - h0) * k + (h2 - h1) * s);
      speed2 += d1 * d1;
      rate += d1 * d2;
      bend2 += d2 * d2;
    }
    return { u, speed: Math.sqrt(speed2), rate, bend: Math.sqrt(bend2) };
  }
}

/** The hodograph of `curve` when it is one of the families above, else null. */
export function hodographOf(curve: Curve): Hodograph | null {
  const bezier = curve as Partial<BezierCurve>;
  const points = bezier.controlPoints;
  const degree = bezier.degree;
  if (
    points !== undefined &&
    typeof degree === 'number' &&
    degree >= 1 &&
    degree <= 3 &&
    points.length === degree + 1 &&
    curve.breakpoints.length === 2
  ) {
    // hᵢ = n(Bᵢ₊₁ − Bᵢ), elevated to the quadratic form for n < 3.
    const data = [0, 0, 0, 0, 0, 0, 0, 0, 0.5];
    for (let c = 0; c < 3; c++) {
      const p0 = (points[0] as Vec3)[c] as number;
      const p1 = (points[1] as Vec3)[c] as number;
      const p2 = degree >= 2 ? ((points[2] as Vec3)[c] as number) : p1;
      const p3 = degree === 3 ? ((points[3] as Vec3)[c] as number) : p2;
      const d0 = degree * (p1 - p0);
      const d1 = degree >= 2 ? degree * (p2 - p1) : d0;
      const d2 = degree === 3 ? degree * (p3 - p2) : d1;
      data[c] = d0;
      data[3 + c] = degree === 2 ? 0.5 * (d0 + d1) : d1;
      data[6 + c] = d2;
    }
    return new Hodograph(data, 1);
  }
  const segments = (curve as Partial<PiecewiseCubicCurve>).segments;
  if (segments !== undefined && segments.length >= 1) {
    const count = segments.length;
    const breakpoints = curve.breakpoints;
    if (breakpoints.length !== (count === 1 ? 2 : count + 1)) return null;
    for (let i = 1; i < count; i++) if (breakpoints[i] !== i / count) return null;
    const data = new Array<number>(9 * count).fill(0.5);
    for (let i = 0; i < count; i++) {
      const { a, b, c } = segments[i] as CubicSegment;
      for (let k = 0; k < 3; k++) {
        const ck = c[k] as number;
        const bk = b[k] as number;
        data[9 * i + k] = ck;
        data[9 * i + 3 + k] = ck + bk;
        data[9 * i + 6 + k] = ck + 2 * bk + 3 * (a[k] as number);
      }
    }
    return new Hodograph(data, count);
  }
  return null;
}
