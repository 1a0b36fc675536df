import type { KeyShape, Point2 } from '../../../src/core/inbetween';

/** A regular n-gon of radius r about (cx, cy), counter-clockwise from angle `phase`. */
export function polygon(n: number, r = 1, cx = 0, cy = 0, phase = 0): Point2[] {
  return Array.from({ length: n }, (_, i) => {
    const a = phase + (2 * Math.PI * i) / n;
    return [cx + r * Math.cos(a), cy + r * Math.sin(a)] as const;
  });
}

/** A star of 2n vertices alternating between radii r and r·ratio. */
export function star(n: number, r = 1, ratio = 0.45): Point2[] {
  return Array.from({ length: 2 * n }, (_, i) => {
    const a = (Math.PI * i) / n;
    const radius = i % 2 === 0 ? r : r * ratio;
    return [radius * Math.cos(a), radius * Math.sin(a)] as const;
  });
}

export const closedPolyline = (points: readonly Point2[]): KeyShape => ({
  kind: 'polyline',
  points,
  closed: true,
});

export const openPolyline = (points: readonly Point2[]): KeyShape => ({
  kind: 'polyline',
  points,
  closed: false,
});

export const distance2 = (p: Point2, q: Point2): number => Math.hypot(p[0] - q[0], p[1] - q[1]);

export const allFinite = (points: readonly Point2[]): boolean =>
  points.every((p) => Number.isFinite(p[0]) && Number.isFinite(p[1]));
