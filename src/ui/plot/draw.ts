/**
 * The plot's canvas drawing: axes with nice ticks and titles, series, markers, the cursor line and
 * the handles, each in the geometry of model.ts. No state: plot.ts calls these on each redraw.
 */
import { formatTick, niceTicks } from './ticks';
import type { AxisSpec, PlotHandle, PlotMarker, PlotSeries } from './plot';
import {
  axisTitle,
  dataToPixel,
  HANDLE_RADIUS,
  MARGIN,
  plotHeight,
  plotWidth,
  type PlotGeometry,
} from './model';

type Context = CanvasRenderingContext2D;

function drawGrid(
  context: Context,
  g: PlotGeometry,
  xs: readonly number[],
  ys: readonly number[],
): void {
  const left = MARGIN.left;
  const top = MARGIN.top;
  context.strokeStyle = 'rgba(128, 128, 128, 0.22)';
  context.beginPath();
  for (const v of xs) {
    const [px] = dataToPixel(g, v, 0);
    context.moveTo(Math.round(px) + 0.5, top);
    context.lineTo(Math.round(px) + 0.5, top + plotHeight(g));
  }
  for (const v of ys) {
    const [, py] = dataToPixel(g, 0, v);
    context.moveTo(left, Math.round(py) + 0.5);
    context.lineTo(left + plotWidth(g), Math.round(py) + 0.5);
  }
  context.stroke();
}

/** Grid, frame, ticks with their values, and the axis titles with units. */
export function drawAxes(
  context: Context,
  g: PlotGeometry,
  xAxis: AxisSpec,
  yAxis: AxisSpec,
  ink: string,
): void {
  const left = MARGIN.left;
  const top = MARGIN.top;
  const right = left + plotWidth(g);
  const bottom = top + plotHeight(g);
  const xTicks = niceTicks(g.x, xAxis.tickCount ?? 6);
  const yTicks = niceTicks(g.y, yAxis.tickCount ?? 5);
  context.font = '11px system-ui, sans-serif';
  context.lineWidth = 1;
  drawGrid(context, g, xTicks.values, yTicks.values);
  // Frame and ticks.
  context.strokeStyle = ink;
  context.fillStyle = ink;
  context.beginPath();
  context.moveTo(left + 0.5, top);
  context.lineTo(left + 0.5, bottom + 0.5);
  context.lineTo(right, bottom + 0.5);
  context.stroke();
  context.beginPath();
  context.textAlign = 'center';
  context.textBaseline = 'top';
  for (const v of xTicks.values) {
    const px = Math.round(dataToPixel(g, v, 0)[0]) + 0.5;
    context.moveTo(px, bottom);
    context.lineTo(px, bottom + 4);
    context.fillText(formatTick(v, xTicks.step), px, bottom + 6);
  }
  context.textAlign = 'right';
  context.textBaseline = 'middle';
  for (const v of yTicks.values) {
    const py = Math.round(dataToPixel(g, 0, v)[1]) + 0.5;
    context.moveTo(left - 4, py);
    context.lineTo(left, py);
    context.fillText(formatTick(v, yTicks.step), left - 6, py);
  }
  context.stroke();
  // Axis titles with units.
  context.textAlign = 'center';
  context.textBaseline = 'bottom';
  context.fillText(axisTitle(xAxis), left + plotWidth(g) / 2, g.height - 2);
  context.save();
  context.translate(11, top + plotHeight(g) / 2);
  context.rotate(-Math.PI / 2);
  context.textBaseline = 'middle';
  context.fillText(axisTitle(yAxis), 0, 0);
  context.restore();
}

/** A polyline (a non-finite point breaks it) or a dot per point. */
export function drawSeries(context: Context, g: PlotGeometry, s: PlotSeries): void {
  const width = s.width ?? 2;
  context.strokeStyle = s.color;
  context.fillStyle = s.color;
  if (s.style === 'points') {
    for (const [x, y] of s.points) {
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      const [px, py] = dataToPixel(g, x, y);
      context.beginPath();
      context.arc(px, py, width, 0, 2 * Math.PI);
      context.fill();
    }
    return;
  }
  context.lineWidth = width;
  context.lineJoin = 'round';
  context.setLineDash(s.dash ? [...s.dash] : []);
  context.beginPath();
  let open = false;
  for (const [x, y] of s.points) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) {
      open = false;
      continue;
    }
    const [px, py] = dataToPixel(g, x, y);
    if (open) context.lineTo(px, py);
    else context.moveTo(px, py);
    open = true;
  }
  context.stroke();
  context.setLineDash([]);
}

function drawShape(
  context: Context,
  shape: 'circle' | 'square' | 'diamond',
  px: number,
  py: number,
  r: number,
): void {
  context.beginPath();
  if (shape === 'square') context.rect(px - r, py - r, 2 * r, 2 * r);
  else if (shape === 'diamond') {
    context.moveTo(px, py - r * 1.3);
    context.lineTo(px + r * 1.3, py);
    context.lineTo(px, py + r * 1.3);
    context.lineTo(px - r * 1.3, py);
    context.closePath();
  } else context.arc(px, py, r, 0, 2 * Math.PI);
}

export function drawMarker(context: Context, g: PlotGeometry, m: PlotMarker): void {
  if (!Number.isFinite(m.x) || !Number.isFinite(m.y)) return;
  const [px, py] = dataToPixel(g, m.x, m.y);
  const r = m.size ?? 3.5;
  context.fillStyle = m.color;
  context.strokeStyle = m.color;
  if (m.shape === 'tick') {
    context.lineWidth = 1.5;
    context.beginPath();
    context.moveTo(px, py - r * 2);
    context.lineTo(px, py + r * 2);
    context.stroke();
  } else {
    drawShape(context, m.shape ?? 'circle', px, py, r);
    context.fill();
  }
  if (m.label) {
    context.textAlign = 'left';
    context.textBaseline = 'bottom';
    context.fillText(m.label, px + r + 2, py - 2);
  }
}

/** The current-frame line at x = cursor (nothing for null or non-finite). */
export function drawCursor(context: Context, g: PlotGeometry, cursor: number | null): void {
  if (cursor === null || !Number.isFinite(cursor)) return;
  const px = Math.round(dataToPixel(g, cursor, 0)[0]);
  context.strokeStyle = '#e8590c';
  context.lineWidth = 2;
  context.setLineDash([]);
  context.beginPath();
  context.moveTo(px, MARGIN.top);
  context.lineTo(px, MARGIN.top + plotHeight(g));
  context.stroke();
}

/** A handle (filled when selected, a dashed line to its anchor). */
export function drawHandle(
  context: Context,
  g: PlotGeometry,
  h: PlotHandle,
  ink: string,
  selected: boolean,
): void {
  const [px, py] = dataToPixel(g, h.x, h.y);
  if (h.anchor) {
    const [ax, ay] = dataToPixel(g, h.anchor[0], h.anchor[1]);
    context.strokeStyle = h.color;
    context.lineWidth = 1;
    context.setLineDash([3, 2]);
    context.beginPath();
    context.moveTo(ax, ay);
    context.lineTo(px, py);
    context.stroke();
    context.setLineDash([]);
  }
  drawShape(context, h.shape ?? 'circle', px, py, selected ? HANDLE_RADIUS + 1.5 : HANDLE_RADIUS);
  context.fillStyle = selected ? h.color : '#fff';
  context.fill();
  context.strokeStyle = selected ? ink : h.color;
  context.lineWidth = 2;
  context.stroke();
}
