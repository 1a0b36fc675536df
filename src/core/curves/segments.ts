/**
 * The uniform map of the global parameter u ∈ [0, 1] onto the segments of a piecewise curve
 * (segment i covers [i/n, (i+1)/n], see curve.ts), shared by every piecewise family.
 *
 * @internal Not re-exported from the curves index: families use it, callers see only `Curve`.
 */
import type { Curve } from './curve';

/**
 * The curve parameter checked at the evaluation boundary: NaN raises a RangeError (there is no
 * point to return), ±Infinity and other values outside [0, 1] are clamped as curve.ts promises.
 */
export function checkedParameter(u: number): number {
  if (u !== u) throw new RangeError('curve parameter u must be a number, got NaN');
  return u < 0 ? 0 : u > 1 ? 1 : u;
}

/**
 * Index of the segment that holds u (already in [0, 1]) among `segmentCount` uniform segments.
 * Each segment is half-open [i/n, (i+1)/n) except the last, which also owns u = 1, so at an
 * interior breakpoint the derivatives are those of the segment that starts there (right-sided).
 */
export function segmentIndex(u: number, segmentCount: number): number {
  const index = Math.floor(u * segmentCount);
  return index >= segmentCount ? segmentCount - 1 : index;
}

/** The breakpoints 0, 1/n, …, 1 of `segmentCount` uniform segments (just [0, 1] for n ≤ 1). */
export function uniformBreakpoints(segmentCount: number): readonly number[] {
  if (segmentCount <= 1) return [0, 1];
  const breakpoints: number[] = [];
  for (let i = 0; i <= segmentCount; i++) breakpoints.push(i / segmentCount);
  return breakpoints;
}

/**
 * The curve made of `pieces` joined end to end, piece i on u ∈ [i/m, (i+1)/m] with local
 * parameter s = m·u − i: P(u) = Sᵢ(s), P′(u) = m·Sᵢ′(s), P″(u) = m²·Sᵢ″(s). The pieces should
 * meet (Sᵢ(1) = Sᵢ₊₁(0)); each piece's own breakpoints are kept, mapped into its interval.
 */
export function joinCurves(kind: string, pieces: readonly Curve[]): Curve {
  const count = pieces.length;
  if (count === 0) throw new RangeError('a joined curve needs at least one piece');
  if (count === 1) return { ...(pieces[0] as Curve), kind };
  const breakpoints = [0];
  pieces.forEach((piece, i) => {
    for (const b of piece.breakpoints) if (b > 0) breakpoints.push((i + b) / count);
  });
  const locate = (u: number): [Curve, number] => {
    const v = checkedParameter(u);
    const i = segmentIndex(v, count);
    return [pieces[i] as Curve, v * count - i];
  };
  const m2 = count * count;
  return {
    kind,
    breakpoints,
    point(u) {
      const [piece, s] = locate(u);
      return piece.point(s);
    },
    firstDerivative(u) {
      const [piece, s] = locate(u);
      const d = piece.firstDerivative(s);
      return [count * d[0], count * d[1], count * d[2]];
    },
    secondDerivative(u) {
      const [piece, s] = locate(u);
      const d = piece.secondDerivative(s);
      return [m2 * d[0], m2 * d[1], m2 * d[2]];
    },
  };
}
