/**
 * The plot's view model, plain TypeScript (tested in Node, tests/ui/plot): the plot area's
 * geometry and the data ↔ pixel maps, the axis ranges fitted to what is shown, the accessible
 * summary, which handle a pointer hits, and what the arrow and n/p keys do to the handles. The
 * canvas drawing is draw.ts, the DOM and events plot.ts.
 */
import { formatValue, niceRange, type AxisRange } from './ticks';
import type { AxisSpec, PlotHandle, PlotMarker, PlotPoint, PlotSeries } from './plot';

/** Room around the plot area for the tick labels and axis titles, CSS pixels. */
export const MARGIN = { left: 56, right: 14, top: 10, bottom: 40 } as const;
export const HIT_RADIUS_MOUSE = 9;
export const HIT_RADIUS_TOUCH = 18;
export const HANDLE_RADIUS = 5;

/** The canvas' CSS size and the data ranges of its axes. */
export interface PlotGeometry {
  readonly width: number;
  readonly height: number;
  readonly x: AxisRange;
  readonly y: AxisRange;
}

export const plotWidth = (g: PlotGeometry): number =>
  Math.max(1, g.width - MARGIN.left - MARGIN.right);
export const plotHeight = (g: PlotGeometry): number =>
  Math.max(1, g.height - MARGIN.top - MARGIN.bottom);

/** Data → CSS pixels relative to the canvas' top-left corner (y grows downwards). */
export const dataToPixel = (g: PlotGeometry, x: number, y: number): PlotPoint => [
  MARGIN.left + ((x - g.x.min) / (g.x.max - g.x.min)) * plotWidth(g),
  MARGIN.top + (1 - (y - g.y.min) / (g.y.max - g.y.min)) * plotHeight(g),
];

/** CSS pixels relative to the canvas → data (the inverse of `dataToPixel`). */
export const pixelToData = (g: PlotGeometry, px: number, py: number): PlotPoint => [
  g.x.min + ((px - MARGIN.left) / plotWidth(g)) * (g.x.max - g.x.min),
  g.y.min + (1 - (py - MARGIN.top) / plotHeight(g)) * (g.y.max - g.y.min),
];

export const axisTitle = (axis: AxisSpec): string =>
  axis.unit ? `${axis.label} (${axis.unit})` : axis.label;

/**
 * An axis' range: both fixed ends if given (and ordered); else [min ?? 0, max ?? 1] without data;
 * else the nice range around the data, with a fixed end kept.
 */
export function axisRange(
  axis: AxisSpec,
  values: readonly number[],
  defaultCount: number,
): AxisRange {
  const count = axis.tickCount ?? defaultCount;
  let low = Infinity;
  let high = -Infinity;
  for (const v of values) {
    if (v < low) low = v;
    if (v > high) high = v;
  }
  if (axis.min !== undefined && axis.max !== undefined && axis.max > axis.min)
    return { min: axis.min, max: axis.max };
  if (low > high) return { min: axis.min ?? 0, max: axis.max ?? 1 };
  const nice = niceRange(axis.min ?? low, axis.max ?? high, count);
  return { min: axis.min ?? nice.min, max: axis.max ?? nice.max };
}

/** What a plot shows. */
export interface PlotContent {
  readonly xAxis: AxisSpec;
  readonly yAxis: AxisSpec;
  readonly series: readonly PlotSeries[];
  readonly markers: readonly PlotMarker[];
  readonly handles: readonly PlotHandle[];
  readonly cursor: number | null;
}

/** Both ranges fitted to the finite coordinates of the series, markers and handles. */
export function fittedRanges(content: PlotContent): {
  readonly x: AxisRange;
  readonly y: AxisRange;
} {
  const xs: number[] = [];
  const ys: number[] = [];
  const take = (x: number, y: number) => {
    if (Number.isFinite(x)) xs.push(x);
    if (Number.isFinite(y)) ys.push(y);
  };
  for (const s of content.series) for (const p of s.points) take(p[0], p[1]);
  for (const m of content.markers) take(m.x, m.y);
  for (const h of content.handles) take(h.x, h.y);
  return { x: axisRange(content.xAxis, xs, 6), y: axisRange(content.yAxis, ys, 5) };
}

/** The text summary: the axes and their ranges, each labelled series' y range, the counts. */
export function plotSummary(content: PlotContent, g: PlotGeometry): string {
  const parts = [
    `${axisTitle(content.yAxis)} against ${axisTitle(content.xAxis)}; horizontal axis from ` +
      `${formatValue(g.x.min)} to ${formatValue(g.x.max)}, vertical axis from ` +
      `${formatValue(g.y.min)} to ${formatValue(g.y.max)}.`,
  ];
  for (const s of content.series) {
    const ys = s.points.map((p) => p[1]).filter(Number.isFinite);
    if (ys.length === 0 || s.label === '') continue;
    parts.push(
      `${s.label}: ${s.points.length} points, from ${formatValue(Math.min(...ys))} to ` +
        `${formatValue(Math.max(...ys))}.`,
    );
  }
  if (content.markers.length > 0) parts.push(`${content.markers.length} markers.`);
  if (content.handles.length > 0) parts.push(`${content.handles.length} draggable handles.`);
  if (content.cursor !== null) parts.push(`Cursor at ${formatValue(content.cursor)}.`);
  return parts.join(' ');
}

/** The nearest handle within `radius` CSS pixels of (px, py); later handles win ties. */
export function handleAt(
  g: PlotGeometry,
  handles: readonly PlotHandle[],
  px: number,
  py: number,
  radius: number,
): PlotHandle | null {
  let best: PlotHandle | null = null;
  let bestDistance = radius * radius;
  for (const h of handles) {
    const [hx, hy] = dataToPixel(g, h.x, h.y);
    const d = (hx - px) ** 2 + (hy - py) ** 2;
    if (d <= bestDistance) {
      best = h;
      bestDistance = d;
    }
  }
  return best;
}

const ARROWS: Readonly<Record<string, PlotPoint>> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

/**
 * Where an arrow key moves a handle: 1 % of the axis range per press, 10 % with Shift; null for
 * any other key.
 */
export function nudged(
  handle: PlotHandle,
  key: string,
  shift: boolean,
  g: PlotGeometry,
): PlotPoint | null {
  const direction = ARROWS[key];
  if (!direction) return null;
  const factor = shift ? 0.1 : 0.01;
  return [
    handle.x + direction[0] * factor * (g.x.max - g.x.min),
    handle.y + direction[1] * factor * (g.y.max - g.y.min),
  ];
}

/** The handle after ('n') or before ('p') the selected one, wrapping ('n' with none selected: the first). */
export function cycledHandle(
  handles: readonly PlotHandle[],
  selectedId: string | null,
  key: 'n' | 'p',
): PlotHandle {
  const index = handles.findIndex((h) => h.id === (selectedId ?? ''));
  const step = key === 'n' ? 1 : -1;
  return handles[(index + step + handles.length) % handles.length]!;
}
