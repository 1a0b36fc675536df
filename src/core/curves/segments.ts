/**
 * The uniform map of the global parameter u ∈ [0, 1] onto the segments of a piecewise curve
 * (segment i covers [i/n, (i+1)/n], see curve.ts), shared by every piecewise family.
 *
 * @internal Not re-exported from the curves index: families use it, callers see only `Curve`.
 */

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
