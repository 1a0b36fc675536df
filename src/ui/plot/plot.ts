/**
 * A small 2D chart on a canvas: the plots of the panels (s = G(u), speed |P′(u)|, s(t), v(t),
 * a(t), residuals, orientation angles…). No charting library: one canvas, the DOM for the title,
 * legend and an accessible summary.
 *
 * Usage:
 * ```ts
 * const plot = createPlot(container, {
 *   title: 'Arc length s = G(u)',
 *   x: { label: 'u', min: 0, max: 1 },
 *   y: { label: 's', unit: 'scene units' },        // no min/max: fitted to the data, nice ticks
 *   onHandleDrag: (e) => { … e.id, e.x, e.y, e.phase: 'start' | 'move' | 'end' … },
 * });
 * plot.setSeries([{ id: 'g', label: 'G(u)', color: '#1f77b4', points: [[0, 0], [1, 2.5]] }]);
 * plot.setMarkers([{ x: 0.5, y: 1.2, color: '#d62728', label: 'bead' }]);
 * plot.setHandles([{ id: 'key-0', x: 0.2, y: 0.1, color: '#333', label: 'key at frame 12' }]);
 * plot.setCursor(0.25);                               // the shared current-frame line, or null
 * plot.dispose();
 * ```
 *
 * - Every setter schedules one redraw on the next animation frame (so a drag that changes many
 *   things draws once); `render()` draws synchronously (tests, first paint).
 * - Size: the width follows the container (ResizeObserver), the height is `options.height` CSS
 *   pixels; the canvas backing store is scaled by devicePixelRatio so lines stay sharp.
 * - Axes: ticks at nice numbers with their values, axis labels with units ("t (frames)"), light
 *   grid lines. An axis without min/max is fitted to the series, markers and handles; while a
 *   handle is dragged the ranges are frozen so the data under the pointer does not move.
 * - Series: polylines (non-finite y breaks the line: a discontinuity) or point clouds; a legend
 *   lists every series with a label. Markers: points with an optional label (beads, samples).
 * - Handles: draggable points (mouse, pen and touch through pointer events, a larger hit radius
 *   for touch); `anchor` draws a line from the handle to a point (a tangent handle). The canvas
 *   is focusable when there are handles: Tab focuses it, the arrow keys move the selected handle
 *   (Shift for larger steps) and other keys go to `onKeyDown` (Delete a key…).
 * - The canvas carries the geometry of its last drawing as `data-plot-area` ("left top width
 *   height", CSS pixels), `data-x-range` and `data-y-range` ("min max"), so an end-to-end test
 *   can point at a data position on the page.
 * - Accessibility: a `<figure>` whose `<figcaption>` is the title; the canvas is `role="img"`
 *   with the title as its name and a text summary (`aria-describedby`) of the ranges and series,
 *   or the caller's own summary (`setSummary`).
 */
import { element } from '../dom';
import { formatTick, formatValue, niceRange, niceTicks, type AxisRange } from './ticks';

export type PlotPoint = readonly [x: number, y: number];

export interface AxisSpec {
  /** The quantity, e.g. "u", "t", "v". */
  readonly label: string;
  /** The unit, shown in parentheses after the label, e.g. "frames", "path / frame". */
  readonly unit?: string;
  /** Fixed ends of the axis; missing ends are fitted to the data. */
  readonly min?: number;
  readonly max?: number;
  /** About how many ticks (default 6 on x, 5 on y). */
  readonly tickCount?: number;
}

export interface PlotSeries {
  readonly id: string;
  /** Shown in the legend and the summary; an empty label leaves the series out of the legend. */
  readonly label: string;
  /** Any CSS colour the canvas understands. */
  readonly color: string;
  readonly points: readonly PlotPoint[];
  /** 'line' (default): a polyline; 'points': a dot per point. */
  readonly style?: 'line' | 'points';
  /** Line dash pattern in CSS pixels, e.g. [4, 3]. */
  readonly dash?: readonly number[];
  /** Line width (or dot radius) in CSS pixels, default 2. */
  readonly width?: number;
}

export interface PlotMarker {
  readonly x: number;
  readonly y: number;
  readonly color: string;
  /** 'circle' (default), 'square', 'diamond', or 'tick' (a short vertical mark at the point). */
  readonly shape?: 'circle' | 'square' | 'diamond' | 'tick';
  /** Radius in CSS pixels, default 3.5. */
  readonly size?: number;
  /** Text drawn next to the marker. */
  readonly label?: string;
}

export interface PlotHandle {
  readonly id: string;
  readonly x: number;
  readonly y: number;
  readonly color: string;
  /** Accessible name, e.g. "key 2 at frame 20, 40 % of the path". */
  readonly label: string;
  readonly shape?: 'circle' | 'square' | 'diamond';
  /** Draw a line from the handle to this point (the key a tangent handle belongs to). */
  readonly anchor?: PlotPoint;
  readonly selected?: boolean;
}

export interface HandleDragEvent {
  readonly id: string;
  /** The pointer position in data coordinates (not clamped: the caller constrains). */
  readonly x: number;
  readonly y: number;
  readonly phase: 'start' | 'move' | 'end';
}

export interface PlotOptions {
  readonly title: string;
  readonly x: AxisSpec;
  readonly y: AxisSpec;
  /** Height of the canvas in CSS pixels (default 180). */
  readonly height?: number;
  /** Called while a handle is dragged (pointer or arrow keys). */
  readonly onHandleDrag?: (event: HandleDragEvent) => void;
  /** Called when a handle is picked (pointer down on it) or the selection is cleared (null). */
  readonly onHandleSelect?: (id: string | null) => void;
  /** A double click at a data position (e.g. add a key there). */
  readonly onDoubleClick?: (x: number, y: number) => void;
  /** Keys pressed while the plot has focus that it does not use itself (e.g. Delete). */
  readonly onKeyDown?: (event: KeyboardEvent) => void;
}

export interface Plot {
  /** The `<figure>` holding the title, canvas, legend and summary. */
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  setSeries(series: readonly PlotSeries[]): void;
  setMarkers(markers: readonly PlotMarker[]): void;
  setHandles(handles: readonly PlotHandle[]): void;
  /** The vertical line at the current frame (x in data units), or null for none. */
  setCursor(x: number | null): void;
  /** Change axis labels, units or fixed ranges (fields not given are kept). */
  setAxes(x?: Partial<AxisSpec>, y?: Partial<AxisSpec>): void;
  setTitle(title: string): void;
  /** Replace the generated text summary; null goes back to the generated one. */
  setSummary(summary: string | null): void;
  /** Draw now instead of on the next animation frame. */
  render(): void;
  /** What the plot shows now (for summaries, tests and exports). */
  readonly series: readonly PlotSeries[];
  readonly handles: readonly PlotHandle[];
  /** The ranges of the last drawing. */
  readonly range: { readonly x: AxisRange; readonly y: AxisRange };
  /** Data → CSS pixels relative to the canvas' top-left corner (as of the last drawing). */
  dataToPixel(x: number, y: number): PlotPoint;
  /** CSS pixels relative to the canvas → data. */
  pixelToData(px: number, py: number): PlotPoint;
  dispose(): void;
}

const MARGIN = { left: 56, right: 14, top: 10, bottom: 40 } as const;
const HIT_RADIUS_MOUSE = 9;
const HIT_RADIUS_TOUCH = 18;
const HANDLE_RADIUS = 5;

let plotCount = 0;
const plotsByElement = new WeakMap<Element, Plot>();

/**
 * The plot whose `<figure>` or canvas this is, e.g. for a test that drags a handle at its data
 * position (`plotOf(figure).dataToPixel(x, y)`), or undefined.
 */
export function plotOf(node: Element): Plot | undefined {
  return plotsByElement.get(node);
}

const axisTitle = (axis: AxisSpec): string =>
  axis.unit ? `${axis.label} (${axis.unit})` : axis.label;

export function createPlot(container: HTMLElement, options: PlotOptions): Plot {
  const id = `ml-plot-${++plotCount}`;
  let title = options.title;
  let xAxis: AxisSpec = options.x;
  let yAxis: AxisSpec = options.y;
  const height = options.height ?? 180;
  let series: readonly PlotSeries[] = [];
  let markers: readonly PlotMarker[] = [];
  let handles: readonly PlotHandle[] = [];
  let cursor: number | null = null;
  let customSummary: string | null = null;
  let xRange: AxisRange = { min: 0, max: 1 };
  let yRange: AxisRange = { min: 0, max: 1 };
  let cssWidth = 0;
  let frozen = false;
  let dragging: { id: string; pointerId: number } | null = null;
  let selectedByKeyboard: string | null = null;
  let pending = 0;
  let disposed = false;

  const caption = element('figcaption', { attributes: { id: `${id}-title` } });
  const canvas = element('canvas', {
    attributes: {
      role: 'img',
      'aria-labelledby': caption.id,
      'aria-describedby': `${id}-summary`,
    },
  });
  canvas.style.setProperty('--plot-height', `${height}px`);
  const legend = element('ul', {
    className: 'ml-plot-legend',
    attributes: { 'aria-label': 'Legend' },
  });
  const summary = element('p', {
    className: 'ml-visually-hidden',
    attributes: { id: `${id}-summary` },
  });
  const figure = element('figure', { className: 'ml-plot' });
  figure.append(caption, canvas, legend, summary);
  container.append(figure);

  const plotWidth = () => Math.max(1, cssWidth - MARGIN.left - MARGIN.right);
  const plotHeight = () => Math.max(1, height - MARGIN.top - MARGIN.bottom);
  const dataToPixel = (x: number, y: number): PlotPoint => [
    MARGIN.left + ((x - xRange.min) / (xRange.max - xRange.min)) * plotWidth(),
    MARGIN.top + (1 - (y - yRange.min) / (yRange.max - yRange.min)) * plotHeight(),
  ];
  const pixelToData = (px: number, py: number): PlotPoint => [
    xRange.min + ((px - MARGIN.left) / plotWidth()) * (xRange.max - xRange.min),
    yRange.min + (1 - (py - MARGIN.top) / plotHeight()) * (yRange.max - yRange.min),
  ];

  function fitRanges(): void {
    if (frozen) return;
    const xs: number[] = [];
    const ys: number[] = [];
    const take = (x: number, y: number) => {
      if (Number.isFinite(x)) xs.push(x);
      if (Number.isFinite(y)) ys.push(y);
    };
    for (const s of series) for (const p of s.points) take(p[0], p[1]);
    for (const m of markers) take(m.x, m.y);
    for (const h of handles) take(h.x, h.y);
    xRange = axisRange(xAxis, xs, 6);
    yRange = axisRange(yAxis, ys, 5);
  }

  function axisRange(axis: AxisSpec, values: number[], defaultCount: number): AxisRange {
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

  function updateText(): void {
    caption.textContent = title;
    legend.replaceChildren(
      ...series
        .filter((s) => s.label !== '')
        .map((s) => {
          const item = element('li', { text: s.label });
          // The series' colour (often a sim palette's) as a custom property, not a style attribute.
          item.style.setProperty('--swatch', s.color);
          return item;
        }),
    );
    legend.hidden = legend.childElementCount === 0;
    summary.textContent = customSummary ?? generatedSummary();
  }

  function generatedSummary(): string {
    const parts = [
      `${axisTitle(yAxis)} against ${axisTitle(xAxis)}; horizontal axis from ` +
        `${formatValue(xRange.min)} to ${formatValue(xRange.max)}, vertical axis from ` +
        `${formatValue(yRange.min)} to ${formatValue(yRange.max)}.`,
    ];
    for (const s of series) {
      const ys = s.points.map((p) => p[1]).filter(Number.isFinite);
      if (ys.length === 0 || s.label === '') continue;
      parts.push(
        `${s.label}: ${s.points.length} points, from ${formatValue(Math.min(...ys))} to ` +
          `${formatValue(Math.max(...ys))}.`,
      );
    }
    if (markers.length > 0) parts.push(`${markers.length} markers.`);
    if (handles.length > 0) parts.push(`${handles.length} draggable handles.`);
    if (cursor !== null) parts.push(`Cursor at ${formatValue(cursor)}.`);
    return parts.join(' ');
  }

  function draw(): void {
    pending = 0;
    if (disposed) return;
    cssWidth = canvas.clientWidth || container.clientWidth || 320;
    const ratio = window.devicePixelRatio || 1;
    const width = Math.round(cssWidth * ratio);
    const backing = Math.round(height * ratio);
    if (canvas.width !== width) canvas.width = width;
    if (canvas.height !== backing) canvas.height = backing;
    fitRanges();
    updateText();
    // The geometry of this drawing, for tests and tools that point at data on the page.
    canvas.dataset.plotArea = `${MARGIN.left} ${MARGIN.top} ${plotWidth()} ${plotHeight()}`;
    canvas.dataset.xRange = `${xRange.min} ${xRange.max}`;
    canvas.dataset.yRange = `${yRange.min} ${yRange.max}`;
    const context = canvas.getContext('2d');
    if (!context) return;
    context.setTransform(ratio, 0, 0, ratio, 0, 0);
    context.clearRect(0, 0, cssWidth, height);
    const ink = getComputedStyle(figure).color || '#222';
    drawAxes(context, ink);
    context.save();
    context.beginPath();
    context.rect(MARGIN.left, MARGIN.top, plotWidth(), plotHeight());
    context.clip();
    for (const s of series) drawSeries(context, s);
    for (const m of markers) drawMarker(context, m);
    drawCursor(context);
    for (const h of handles) drawHandle(context, h, ink);
    context.restore();
  }

  function drawAxes(context: CanvasRenderingContext2D, ink: string): void {
    const left = MARGIN.left;
    const top = MARGIN.top;
    const right = left + plotWidth();
    const bottom = top + plotHeight();
    const xTicks = niceTicks(xRange, xAxis.tickCount ?? 6);
    const yTicks = niceTicks(yRange, yAxis.tickCount ?? 5);
    context.font = '11px system-ui, sans-serif';
    context.lineWidth = 1;
    // Grid.
    context.strokeStyle = 'rgba(128, 128, 128, 0.22)';
    context.beginPath();
    for (const v of xTicks.values) {
      const [px] = dataToPixel(v, 0);
      context.moveTo(Math.round(px) + 0.5, top);
      context.lineTo(Math.round(px) + 0.5, bottom);
    }
    for (const v of yTicks.values) {
      const [, py] = dataToPixel(0, v);
      context.moveTo(left, Math.round(py) + 0.5);
      context.lineTo(right, Math.round(py) + 0.5);
    }
    context.stroke();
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
      const px = Math.round(dataToPixel(v, 0)[0]) + 0.5;
      context.moveTo(px, bottom);
      context.lineTo(px, bottom + 4);
      context.fillText(formatTick(v, xTicks.step), px, bottom + 6);
    }
    context.textAlign = 'right';
    context.textBaseline = 'middle';
    for (const v of yTicks.values) {
      const py = Math.round(dataToPixel(0, v)[1]) + 0.5;
      context.moveTo(left - 4, py);
      context.lineTo(left, py);
      context.fillText(formatTick(v, yTicks.step), left - 6, py);
    }
    context.stroke();
    // Axis titles with units.
    context.textAlign = 'center';
    context.textBaseline = 'bottom';
    context.fillText(axisTitle(xAxis), left + plotWidth() / 2, height - 2);
    context.save();
    context.translate(11, top + plotHeight() / 2);
    context.rotate(-Math.PI / 2);
    context.textBaseline = 'middle';
    context.fillText(axisTitle(yAxis), 0, 0);
    context.restore();
  }

  function drawSeries(context: CanvasRenderingContext2D, s: PlotSeries): void {
    const width = s.width ?? 2;
    context.strokeStyle = s.color;
    context.fillStyle = s.color;
    if (s.style === 'points') {
      for (const [x, y] of s.points) {
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        const [px, py] = dataToPixel(x, y);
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
      const [px, py] = dataToPixel(x, y);
      if (open) context.lineTo(px, py);
      else context.moveTo(px, py);
      open = true;
    }
    context.stroke();
    context.setLineDash([]);
  }

  function drawShape(
    context: CanvasRenderingContext2D,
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

  function drawMarker(context: CanvasRenderingContext2D, m: PlotMarker): void {
    if (!Number.isFinite(m.x) || !Number.isFinite(m.y)) return;
    const [px, py] = dataToPixel(m.x, m.y);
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

  function drawCursor(context: CanvasRenderingContext2D): void {
    if (cursor === null || !Number.isFinite(cursor)) return;
    const px = Math.round(dataToPixel(cursor, 0)[0]);
    context.strokeStyle = '#e8590c';
    context.lineWidth = 2;
    context.setLineDash([]);
    context.beginPath();
    context.moveTo(px, MARGIN.top);
    context.lineTo(px, MARGIN.top + plotHeight());
    context.stroke();
  }

  function drawHandle(context: CanvasRenderingContext2D, h: PlotHandle, ink: string): void {
    const [px, py] = dataToPixel(h.x, h.y);
    if (h.anchor) {
      const [ax, ay] = dataToPixel(h.anchor[0], h.anchor[1]);
      context.strokeStyle = h.color;
      context.lineWidth = 1;
      context.setLineDash([3, 2]);
      context.beginPath();
      context.moveTo(ax, ay);
      context.lineTo(px, py);
      context.stroke();
      context.setLineDash([]);
    }
    const selected = h.selected || h.id === selectedByKeyboard;
    drawShape(context, h.shape ?? 'circle', px, py, selected ? HANDLE_RADIUS + 1.5 : HANDLE_RADIUS);
    context.fillStyle = selected ? h.color : '#fff';
    context.fill();
    context.strokeStyle = selected ? ink : h.color;
    context.lineWidth = 2;
    context.stroke();
  }

  const schedule = () => {
    if (pending === 0 && !disposed) pending = requestAnimationFrame(draw);
  };

  // Pointer interaction with handles.
  function localPoint(event: PointerEvent | MouseEvent): PlotPoint {
    const box = canvas.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  }

  function handleAt(px: number, py: number, radius: number): PlotHandle | null {
    let best: PlotHandle | null = null;
    let bestDistance = radius * radius;
    // Later handles are drawn on top, so they win ties.
    for (const h of handles) {
      const [hx, hy] = dataToPixel(h.x, h.y);
      const d = (hx - px) ** 2 + (hy - py) ** 2;
      if (d <= bestDistance) {
        best = h;
        bestDistance = d;
      }
    }
    return best;
  }

  function emitDrag(id: string, x: number, y: number, phase: HandleDragEvent['phase']): void {
    options.onHandleDrag?.({ id, x, y, phase });
  }

  // Capture keeps the drag alive outside the canvas; a synthetic event has no active pointer.
  function capture(pointerId: number, on: boolean): void {
    try {
      if (on) canvas.setPointerCapture(pointerId);
      else canvas.releasePointerCapture(pointerId);
    } catch {
      // Not an active pointer (synthetic events): dragging still works inside the canvas.
    }
  }

  const onPointerDown = (event: PointerEvent) => {
    if (handles.length === 0 || event.button > 0) return;
    const [px, py] = localPoint(event);
    const radius = event.pointerType === 'touch' ? HIT_RADIUS_TOUCH : HIT_RADIUS_MOUSE;
    const hit = handleAt(px, py, radius);
    selectedByKeyboard = hit?.id ?? null;
    options.onHandleSelect?.(hit?.id ?? null);
    if (!hit) return;
    event.preventDefault();
    canvas.focus({ preventScroll: true });
    dragging = { id: hit.id, pointerId: event.pointerId };
    frozen = true;
    capture(event.pointerId, true);
    const [x, y] = pixelToData(px, py);
    emitDrag(hit.id, x, y, 'start');
  };
  const onPointerMove = (event: PointerEvent) => {
    if (!dragging || event.pointerId !== dragging.pointerId) {
      if (handles.length > 0) {
        const [px, py] = localPoint(event);
        if (handleAt(px, py, HIT_RADIUS_MOUSE)) canvas.dataset.cursor = 'grab';
        else delete canvas.dataset.cursor;
      }
      return;
    }
    const [px, py] = localPoint(event);
    const [x, y] = pixelToData(px, py);
    emitDrag(dragging.id, x, y, 'move');
  };
  const onPointerUp = (event: PointerEvent) => {
    if (!dragging || event.pointerId !== dragging.pointerId) return;
    const [px, py] = localPoint(event);
    const [x, y] = pixelToData(px, py);
    const id = dragging.id;
    dragging = null;
    frozen = false;
    capture(event.pointerId, false);
    emitDrag(id, x, y, 'end');
    schedule();
  };
  const onDoubleClick = (event: MouseEvent) => {
    if (!options.onDoubleClick) return;
    const [px, py] = localPoint(event);
    if (px < MARGIN.left || px > MARGIN.left + plotWidth()) return;
    const [x, y] = pixelToData(px, py);
    options.onDoubleClick(x, y);
  };
  const onKeyDown = (event: KeyboardEvent) => {
    const arrows: Record<string, PlotPoint> = {
      ArrowLeft: [-1, 0],
      ArrowRight: [1, 0],
      ArrowUp: [0, 1],
      ArrowDown: [0, -1],
    };
    const direction = arrows[event.key];
    const selected =
      handles.find((h) => h.selected) ?? handles.find((h) => h.id === selectedByKeyboard);
    if (direction && selected) {
      event.preventDefault();
      const factor = event.shiftKey ? 0.1 : 0.01;
      const x = selected.x + direction[0] * factor * (xRange.max - xRange.min);
      const y = selected.y + direction[1] * factor * (yRange.max - yRange.min);
      emitDrag(selected.id, selected.x, selected.y, 'start');
      emitDrag(selected.id, x, y, 'move');
      emitDrag(selected.id, x, y, 'end');
      return;
    }
    if (event.key === 'Tab' || handles.length === 0) {
      options.onKeyDown?.(event);
      return;
    }
    if (event.key === 'n' || event.key === 'p') {
      // Cycle through the handles without a pointer (and keep the key from the app's shortcuts).
      event.preventDefault();
      const index = handles.findIndex((h) => h.id === (selected?.id ?? ''));
      const step = event.key === 'n' ? 1 : -1;
      const next = handles[(index + step + handles.length) % handles.length]!;
      selectedByKeyboard = next.id;
      options.onHandleSelect?.(next.id);
      schedule();
      return;
    }
    options.onKeyDown?.(event);
  };

  canvas.addEventListener('pointerdown', onPointerDown);
  canvas.addEventListener('pointermove', onPointerMove);
  canvas.addEventListener('pointerup', onPointerUp);
  canvas.addEventListener('pointercancel', onPointerUp);
  canvas.addEventListener('dblclick', onDoubleClick);
  canvas.addEventListener('keydown', onKeyDown);

  const resize = new ResizeObserver(() => schedule());
  resize.observe(figure);

  const updateInteractivity = () => {
    const interactive = handles.length > 0 || options.onDoubleClick !== undefined;
    canvas.tabIndex = interactive ? 0 : -1;
    // Touch drags move handles instead of scrolling the panel.
    if (handles.length > 0) canvas.dataset.touch = 'none';
    else delete canvas.dataset.touch;
  };
  updateInteractivity();

  const plot: Plot = {
    element: figure,
    canvas,
    setSeries(next) {
      series = next;
      schedule();
    },
    setMarkers(next) {
      markers = next;
      schedule();
    },
    setHandles(next) {
      handles = next;
      if (dragging && !handles.some((h) => h.id === dragging!.id)) {
        dragging = null;
        frozen = false;
      }
      updateInteractivity();
      schedule();
    },
    setCursor(x) {
      if (x === cursor) return;
      cursor = x;
      schedule();
    },
    setAxes(x, y) {
      if (x) xAxis = { ...xAxis, ...x };
      if (y) yAxis = { ...yAxis, ...y };
      schedule();
    },
    setTitle(next) {
      title = next;
      schedule();
    },
    setSummary(next) {
      customSummary = next;
      schedule();
    },
    render() {
      if (pending !== 0) cancelAnimationFrame(pending);
      draw();
    },
    get series() {
      return series;
    },
    get handles() {
      return handles;
    },
    get range() {
      return { x: xRange, y: yRange };
    },
    dataToPixel,
    pixelToData,
    dispose() {
      disposed = true;
      if (pending !== 0) cancelAnimationFrame(pending);
      resize.disconnect();
      canvas.removeEventListener('pointerdown', onPointerDown);
      canvas.removeEventListener('pointermove', onPointerMove);
      canvas.removeEventListener('pointerup', onPointerUp);
      canvas.removeEventListener('pointercancel', onPointerUp);
      canvas.removeEventListener('dblclick', onDoubleClick);
      canvas.removeEventListener('keydown', onKeyDown);
      figure.remove();
    },
  };
  plotsByElement.set(figure, plot);
  plotsByElement.set(canvas, plot);
  plot.render();
  return plot;
}
