// The 2D plot component in a real Chromium: what it draws (pixels), its ticks, and handle drags.
import { afterEach, describe, expect, it } from 'vitest';
import { createPlot, type HandleDragEvent, type Plot } from '../../../../src/ui/plot/plot';
import { formatTick, niceRange, niceTicks } from '../../../../src/ui/plot/ticks';

let plots: Plot[] = [];
let hosts: HTMLElement[] = [];

function host(width = 400): HTMLElement {
  const element = document.createElement('div');
  element.style.width = `${width}px`;
  element.style.color = 'rgb(0, 0, 0)';
  document.body.append(element);
  hosts.push(element);
  return element;
}

afterEach(() => {
  plots.forEach((p) => p.dispose());
  hosts.forEach((h) => h.remove());
  plots = [];
  hosts = [];
});

/** The RGBA of the canvas at a CSS-pixel position (the backing store is devicePixelRatio times). */
function pixel(plot: Plot, px: number, py: number): readonly number[] {
  const ratio = plot.canvas.width / plot.canvas.clientWidth;
  const context = plot.canvas.getContext('2d')!;
  return [...context.getImageData(Math.round(px * ratio), Math.round(py * ratio), 1, 1).data];
}

function pointer(plot: Plot, type: string, x: number, y: number, pointerType = 'mouse'): void {
  const box = plot.canvas.getBoundingClientRect();
  const [px, py] = plot.dataToPixel(x, y);
  plot.canvas.dispatchEvent(
    new PointerEvent(type, {
      bubbles: true,
      clientX: box.left + px,
      clientY: box.top + py,
      pointerId: 7,
      pointerType,
      button: 0,
    }),
  );
}

describe('ticks at nice numbers', () => {
  it('puts ticks at multiples of 1, 2 or 5 times a power of ten inside the range', () => {
    expect(niceTicks({ min: 0, max: 1 }, 6).values).toEqual([0, 0.2, 0.4, 0.6, 0.8, 1]);
    expect(niceTicks({ min: 0, max: 60 }, 6).values).toEqual([0, 10, 20, 30, 40, 50, 60]);
    const { step } = niceTicks({ min: -3.7, max: 12.2 }, 5);
    expect(step).toBe(5);
  });

  it('widens a data span to the nearest ticks and a constant series to a visible band', () => {
    expect(niceRange(0.03, 0.97)).toEqual({ min: 0, max: 1 });
    const flat = niceRange(2, 2);
    expect(flat.min).toBeLessThan(2);
    expect(flat.max).toBeGreaterThan(2);
  });

  it('labels ticks with the decimals the step needs', () => {
    expect(formatTick(0.4, 0.2)).toBe('0.4');
    expect(formatTick(20, 10)).toBe('20');
    expect(formatTick(-0.05, 0.05)).toBe('−0.05');
  });
});

describe('a plot', () => {
  it('draws the frame of the axes and a series in its colour at the right pixels', () => {
    const plot = createPlot(host(), {
      title: 'Speed |P′(u)|',
      x: { label: 'u', min: 0, max: 1 },
      y: { label: '|P′|', unit: 'units', min: 0, max: 2 },
    });
    plots.push(plot);
    plot.setSeries([
      {
        id: 'line',
        label: 'horizontal line',
        color: 'rgb(255, 0, 0)',
        points: [
          [0, 1],
          [1, 1],
        ],
        width: 3,
      },
    ]);
    plot.render();
    const [mx, my] = plot.dataToPixel(0.5, 1);
    expect(pixel(plot, mx, my)).toEqual([255, 0, 0, 255]);
    // Away from the line, inside the plot area: empty (transparent) or a faint grid line.
    const [, above] = plot.dataToPixel(0.5, 1.5);
    expect(pixel(plot, mx + 3, above + 3)[3]).toBeLessThan(100);
    // The left axis is a dark vertical line at x = 0.
    const [ax, ay] = plot.dataToPixel(0, 0.5);
    const axisPixel = pixel(plot, ax, ay);
    expect(axisPixel[0]).toBeLessThan(80);
    expect(axisPixel[3]).toBeGreaterThan(150);
  });

  it('names itself by the title and describes its ranges and series in text', () => {
    const plot = createPlot(host(), {
      title: 'Arc length s = G(u)',
      x: { label: 'u' },
      y: { label: 's', unit: 'scene units' },
    });
    plots.push(plot);
    plot.setSeries([
      {
        id: 'g',
        label: 'G(u)',
        color: '#1f77b4',
        points: [
          [0, 0],
          [0.5, 1.1],
          [1, 2.4],
        ],
      },
    ]);
    plot.render();
    const label = document.getElementById(plot.canvas.getAttribute('aria-labelledby')!);
    expect(label?.textContent).toBe('Arc length s = G(u)');
    const summary = document.getElementById(plot.canvas.getAttribute('aria-describedby')!);
    expect(summary?.textContent).toContain('s (scene units) against u');
    expect(summary?.textContent).toContain('G(u): 3 points, from 0 to 2.4');
    expect(plot.element.querySelector('.ml-plot-legend')?.textContent).toBe('G(u)');
    // The fitted y range ends on nice ticks around the data.
    expect(plot.range.y.min).toBe(0);
    expect(plot.range.y.max).toBeGreaterThanOrEqual(2.4);
    expect(plot.range.y.max).toBeLessThanOrEqual(3);
  });

  it('draws the current-frame cursor as a vertical line', () => {
    const plot = createPlot(host(), {
      title: 'cursor',
      x: { label: 't', min: 0, max: 60 },
      y: { label: 's', min: 0, max: 1 },
    });
    plots.push(plot);
    plot.setCursor(30);
    plot.render();
    const [cx, top] = plot.dataToPixel(30, 0.9);
    const [, bottom] = plot.dataToPixel(30, 0.1);
    for (const py of [top, bottom]) {
      const [r, g, b, a] = pixel(plot, cx, py);
      expect(a).toBeGreaterThan(200);
      expect(r).toBeGreaterThan(g!);
      expect(g).toBeGreaterThan(b!);
    }
  });

  it('breaks a line at a non-finite value instead of joining across it', () => {
    const plot = createPlot(host(), {
      title: 'gap',
      x: { label: 'x', min: 0, max: 4 },
      y: { label: 'y', min: 0, max: 2 },
    });
    plots.push(plot);
    plot.setSeries([
      {
        id: 'broken',
        label: '',
        color: 'rgb(0, 0, 255)',
        points: [
          [0, 1],
          [1, 1],
          [2, Number.NaN],
          [3, 1],
          [4, 1],
        ],
      },
    ]);
    plot.render();
    const [solidX, y] = plot.dataToPixel(0.5, 1);
    const [gapX] = plot.dataToPixel(2, 1);
    expect(pixel(plot, solidX, y)).toEqual([0, 0, 255, 255]);
    expect(pixel(plot, gapX, y)[2]).toBeLessThan(200);
  });

  it('scales its backing store by devicePixelRatio and follows the container width', async () => {
    const element = host(300);
    const plot = createPlot(element, {
      title: 'resize',
      x: { label: 'x' },
      y: { label: 'y' },
      height: 120,
    });
    plots.push(plot);
    expect(plot.canvas.width).toBe(Math.round(300 * window.devicePixelRatio));
    expect(plot.canvas.height).toBe(Math.round(120 * window.devicePixelRatio));
    element.style.width = '500px';
    await new Promise((resolve) => setTimeout(resolve, 100));
    await new Promise((resolve) => requestAnimationFrame(resolve));
    expect(plot.canvas.width).toBe(Math.round(500 * window.devicePixelRatio));
  });

  it('reports a handle drag in data coordinates from start to end, touch included', () => {
    const events: HandleDragEvent[] = [];
    const selected: (string | null)[] = [];
    const plot = createPlot(host(), {
      title: 'drag',
      x: { label: 't', min: 0, max: 60 },
      y: { label: 's', min: 0, max: 1 },
      onHandleDrag: (e) => events.push(e),
      onHandleSelect: (id) => selected.push(id),
    });
    plots.push(plot);
    plot.setHandles([{ id: 'key-1', x: 20, y: 0.5, color: '#333', label: 'key 1' }]);
    plot.render();
    pointer(plot, 'pointerdown', 20.3, 0.51, 'touch');
    pointer(plot, 'pointermove', 30, 0.6, 'touch');
    pointer(plot, 'pointerup', 40, 0.7, 'touch');
    expect(selected).toEqual(['key-1']);
    expect(events.map((e) => e.phase)).toEqual(['start', 'move', 'end']);
    expect(events[1]!.x).toBeCloseTo(30, 0);
    expect(events[1]!.y).toBeCloseTo(0.6, 1);
    expect(events[2]!.x).toBeCloseTo(40, 0);
    // A press away from every handle clears the selection and starts no drag.
    pointer(plot, 'pointerdown', 50, 0.1);
    expect(selected).toEqual(['key-1', null]);
    expect(events).toHaveLength(3);
  });

  it('moves the selected handle with the arrow keys and forwards Delete', () => {
    const events: HandleDragEvent[] = [];
    const keys: string[] = [];
    const plot = createPlot(host(), {
      title: 'keyboard',
      x: { label: 't', min: 0, max: 100 },
      y: { label: 's', min: 0, max: 1 },
      onHandleDrag: (e) => events.push(e),
      onKeyDown: (e) => keys.push(e.key),
    });
    plots.push(plot);
    plot.setHandles([
      { id: 'a', x: 10, y: 0.2, color: '#333', label: 'a', selected: true },
      { id: 'b', x: 60, y: 0.8, color: '#333', label: 'b' },
    ]);
    plot.render();
    expect(plot.canvas.tabIndex).toBe(0);
    plot.canvas.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight', bubbles: true }));
    plot.canvas.dispatchEvent(new KeyboardEvent('keydown', { key: 'Delete', bubbles: true }));
    const move = events.find((e) => e.phase === 'move')!;
    expect(move.id).toBe('a');
    expect(move.x).toBeCloseTo(11, 10);
    expect(move.y).toBeCloseTo(0.2, 10);
    expect(keys).toEqual(['Delete']);
  });

  it('reports a double click as a data position', () => {
    const clicks: [number, number][] = [];
    const plot = createPlot(host(), {
      title: 'double click',
      x: { label: 't', min: 0, max: 60 },
      y: { label: 's', min: 0, max: 1 },
      onDoubleClick: (x, y) => clicks.push([x, y]),
    });
    plots.push(plot);
    const box = plot.canvas.getBoundingClientRect();
    const [px, py] = plot.dataToPixel(45, 0.25);
    plot.canvas.dispatchEvent(
      new MouseEvent('dblclick', { bubbles: true, clientX: box.left + px, clientY: box.top + py }),
    );
    expect(clicks).toHaveLength(1);
    expect(clicks[0]![0]).toBeCloseTo(45, 0);
    expect(clicks[0]![1]).toBeCloseTo(0.25, 1);
  });
});
