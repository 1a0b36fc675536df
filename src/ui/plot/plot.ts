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
import { drawAxes, drawCursor, drawHandle, drawMarker, drawSeries } from './draw';
import {
  cycledHandle,
  dataToPixel,
  fittedRanges,
  handleAt,
  HIT_RADIUS_MOUSE,
  HIT_RADIUS_TOUCH,
  MARGIN,
  nudged,
  pixelToData,
  plotHeight,
  plotSummary,
  plotWidth,
  type PlotContent,
} from './model';
import type { AxisRange } from './ticks';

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

let plotCount = 0;
const plotsByElement = new WeakMap<Element, Plot>();

/**
 * The plot whose `<figure>` or canvas this is, e.g. for a test that drags a handle at its data
 * position (`plotOf(figure).dataToPixel(x, y)`), or undefined.
 */
export function plotOf(node: Element): Plot | undefined {
  return plotsByElement.get(node);
}

/** What a plot shows and how it is drawn now; `width`, `x`, `y` are of the last drawing. */
interface PlotState extends PlotContent {
  title: string;
  xAxis: AxisSpec;
  yAxis: AxisSpec;
  series: readonly PlotSeries[];
  markers: readonly PlotMarker[];
  handles: readonly PlotHandle[];
  cursor: number | null;
  customSummary: string | null;
  width: number;
  readonly height: number;
  x: AxisRange;
  y: AxisRange;
  /** While a handle is dragged the ranges stay as they are. */
  frozen: boolean;
  dragging: { id: string; pointerId: number } | null;
  selectedByKeyboard: string | null;
}

interface PlotParts {
  readonly figure: HTMLElement;
  readonly caption: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly legend: HTMLElement;
  readonly summary: HTMLElement;
}

function plotParts(id: string, height: number): PlotParts {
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
  const figure = element('figure', {
    className: 'ml-plot',
    children: [caption, canvas, legend, summary],
  });
  return { figure, caption, canvas, legend, summary };
}

function showText(parts: PlotParts, state: PlotState): void {
  parts.caption.textContent = state.title;
  parts.legend.replaceChildren(
    ...state.series
      .filter((s) => s.label !== '')
      .map((s) => {
        const item = element('li', { text: s.label });
        // The series' colour (often a sim palette's) as a custom property, not a style attribute.
        item.style.setProperty('--swatch', s.color);
        return item;
      }),
  );
  parts.legend.hidden = parts.legend.childElementCount === 0;
  parts.summary.textContent = state.customSummary ?? plotSummary(state, state);
}

function drawPlot(parts: PlotParts, state: PlotState, container: HTMLElement): void {
  const { canvas } = parts;
  state.width = canvas.clientWidth || container.clientWidth || 320;
  const ratio = window.devicePixelRatio || 1;
  const width = Math.round(state.width * ratio);
  const backing = Math.round(state.height * ratio);
  if (canvas.width !== width) canvas.width = width;
  if (canvas.height !== backing) canvas.height = backing;
  if (!state.frozen) Object.assign(state, fittedRanges(state));
  showText(parts, state);
  // The geometry of this drawing, for tests and tools that point at data on the page.
  canvas.dataset.plotArea = `${MARGIN.left} ${MARGIN.top} ${plotWidth(state)} ${plotHeight(state)}`;
  canvas.dataset.xRange = `${state.x.min} ${state.x.max}`;
  canvas.dataset.yRange = `${state.y.min} ${state.y.max}`;
  const context = canvas.getContext('2d');
  if (!context) return;
  context.setTransform(ratio, 0, 0, ratio, 0, 0);
  context.clearRect(0, 0, state.width, state.height);
  const ink = getComputedStyle(parts.figure).color || '#222';
  drawAxes(context, state, state.xAxis, state.yAxis, ink);
  context.save();
  context.beginPath();
  context.rect(MARGIN.left, MARGIN.top, plotWidth(state), plotHeight(state));
  context.clip();
  for (const s of state.series) drawSeries(context, state, s);
  for (const m of state.markers) drawMarker(context, state, m);
  drawCursor(context, state, state.cursor);
  for (const h of state.handles) {
    drawHandle(context, state, h, ink, h.selected === true || h.id === state.selectedByKeyboard);
  }
  context.restore();
}

/** Pointer and keyboard input on the canvas; returns the function that removes the listeners. */
function bindInput(
  canvas: HTMLCanvasElement,
  state: PlotState,
  options: PlotOptions,
  schedule: () => void,
): () => void {
  const localPoint = (event: PointerEvent | MouseEvent): PlotPoint => {
    const box = canvas.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };
  const dataAt = (event: PointerEvent | MouseEvent): PlotPoint =>
    pixelToData(state, ...localPoint(event));
  const emitDrag = (id: string, x: number, y: number, phase: HandleDragEvent['phase']): void =>
    options.onHandleDrag?.({ id, x, y, phase });
  // Capture keeps the drag alive outside the canvas; a synthetic event has no active pointer.
  const capture = (pointerId: number, on: boolean): void => {
    try {
      if (on) canvas.setPointerCapture(pointerId);
      else canvas.releasePointerCapture(pointerId);
    } catch {
      // Not an active pointer (synthetic events): dragging still works inside the canvas.
    }
  };
  const onPointerDown = (event: PointerEvent) => {
    if (state.handles.length === 0 || event.button > 0) return;
    const [px, py] = localPoint(event);
    const radius = event.pointerType === 'touch' ? HIT_RADIUS_TOUCH : HIT_RADIUS_MOUSE;
    const hit = handleAt(state, state.handles, px, py, radius);
    state.selectedByKeyboard = hit?.id ?? null;
    options.onHandleSelect?.(hit?.id ?? null);
    if (!hit) return;
    event.preventDefault();
    canvas.focus({ preventScroll: true });
    state.dragging = { id: hit.id, pointerId: event.pointerId };
    state.frozen = true;
    capture(event.pointerId, true);
    emitDrag(hit.id, ...pixelToData(state, px, py), 'start');
  };
  const onPointerMove = (event: PointerEvent) => {
    if (!state.dragging || event.pointerId !== state.dragging.pointerId) {
      if (state.handles.length > 0) {
        const [px, py] = localPoint(event);
        if (handleAt(state, state.handles, px, py, HIT_RADIUS_MOUSE)) {
          canvas.dataset.cursor = 'grab';
        } else delete canvas.dataset.cursor;
      }
      return;
    }
    emitDrag(state.dragging.id, ...dataAt(event), 'move');
  };
  const onPointerUp = (event: PointerEvent) => {
    if (!state.dragging || event.pointerId !== state.dragging.pointerId) return;
    const [x, y] = dataAt(event);
    const id = state.dragging.id;
    state.dragging = null;
    state.frozen = false;
    capture(event.pointerId, false);
    emitDrag(id, x, y, 'end');
    schedule();
  };
  const onDoubleClick = (event: MouseEvent) => {
    if (!options.onDoubleClick) return;
    const [px, py] = localPoint(event);
    if (px < MARGIN.left || px > MARGIN.left + plotWidth(state)) return;
    options.onDoubleClick(...pixelToData(state, px, py));
  };
  const onKeyDown = (event: KeyboardEvent) => {
    const handles = state.handles;
    const selected =
      handles.find((h) => h.selected) ?? handles.find((h) => h.id === state.selectedByKeyboard);
    const target = selected ? nudged(selected, event.key, event.shiftKey, state) : null;
    if (selected && target) {
      event.preventDefault();
      emitDrag(selected.id, selected.x, selected.y, 'start');
      emitDrag(selected.id, ...target, 'move');
      emitDrag(selected.id, ...target, 'end');
      return;
    }
    if (handles.length > 0 && (event.key === 'n' || event.key === 'p')) {
      // Cycle through the handles without a pointer (and keep the key from the app's shortcuts).
      event.preventDefault();
      const next = cycledHandle(handles, selected?.id ?? null, event.key);
      state.selectedByKeyboard = next.id;
      options.onHandleSelect?.(next.id);
      schedule();
      return;
    }
    options.onKeyDown?.(event);
  };
  const listeners = [
    ['pointerdown', onPointerDown],
    ['pointermove', onPointerMove],
    ['pointerup', onPointerUp],
    ['pointercancel', onPointerUp],
    ['dblclick', onDoubleClick],
    ['keydown', onKeyDown],
  ] as const;
  for (const [type, listener] of listeners)
    canvas.addEventListener(type, listener as EventListener);
  return () => {
    for (const [type, listener] of listeners) {
      canvas.removeEventListener(type, listener as EventListener);
    }
  };
}

export function createPlot(container: HTMLElement, options: PlotOptions): Plot {
  const state: PlotState = {
    title: options.title,
    xAxis: options.x,
    yAxis: options.y,
    series: [],
    markers: [],
    handles: [],
    cursor: null,
    customSummary: null,
    width: 0,
    height: options.height ?? 180,
    x: { min: 0, max: 1 },
    y: { min: 0, max: 1 },
    frozen: false,
    dragging: null,
    selectedByKeyboard: null,
  };
  let pending = 0;
  let disposed = false;
  const parts = plotParts(`ml-plot-${++plotCount}`, state.height);
  const { figure, canvas } = parts;
  container.append(figure);

  const draw = (): void => {
    pending = 0;
    if (!disposed) drawPlot(parts, state, container);
  };
  const schedule = () => {
    if (pending === 0 && !disposed) pending = requestAnimationFrame(draw);
  };
  /** Set a field of the state and redraw on the next frame. */
  const set = <K extends keyof PlotState>(key: K, value: PlotState[K]): void => {
    state[key] = value;
    schedule();
  };
  const unbind = bindInput(canvas, state, options, schedule);
  const resize = new ResizeObserver(() => schedule());
  resize.observe(figure);

  const updateInteractivity = () => {
    const interactive = state.handles.length > 0 || options.onDoubleClick !== undefined;
    canvas.tabIndex = interactive ? 0 : -1;
    // Touch drags move handles instead of scrolling the panel.
    if (state.handles.length > 0) canvas.dataset.touch = 'none';
    else delete canvas.dataset.touch;
  };
  updateInteractivity();

  const plot: Plot = {
    element: figure,
    canvas,
    setSeries: (next) => set('series', next),
    setMarkers: (next) => set('markers', next),
    setHandles(next) {
      state.handles = next;
      if (state.dragging && !next.some((h) => h.id === state.dragging!.id)) {
        state.dragging = null;
        state.frozen = false;
      }
      updateInteractivity();
      schedule();
    },
    setCursor(x) {
      if (x !== state.cursor) set('cursor', x);
    },
    setAxes(x, y) {
      if (x) state.xAxis = { ...state.xAxis, ...x };
      if (y) state.yAxis = { ...state.yAxis, ...y };
      schedule();
    },
    setTitle: (next) => set('title', next),
    setSummary: (next) => set('customSummary', next),
    render() {
      if (pending !== 0) cancelAnimationFrame(pending);
      draw();
    },
    get series() {
      return state.series;
    },
    get handles() {
      return state.handles;
    },
    get range() {
      return { x: state.x, y: state.y };
    },
    dataToPixel: (x, y) => dataToPixel(state, x, y),
    pixelToData: (px, py) => pixelToData(state, px, py),
    dispose() {
      disposed = true;
      if (pending !== 0) cancelAnimationFrame(pending);
      resize.disconnect();
      unbind();
      figure.remove();
    },
  };
  plotsByElement.set(figure, plot);
  plotsByElement.set(canvas, plot);
  plot.render();
  return plot;
}
