// The plot's view model in Node: the data ↔ pixel maps, the fitted axis ranges, the summary,
// the handle a pointer hits, and the arrow and n/p keys.
import { describe, expect, it } from 'vitest';
import {
  axisRange,
  cycledHandle,
  dataToPixel,
  fittedRanges,
  handleAt,
  MARGIN,
  nudged,
  pixelToData,
  plotHeight,
  plotSummary,
  plotWidth,
  type PlotContent,
  type PlotGeometry,
} from '../../../src/ui/plot/model';
import type { PlotHandle } from '../../../src/ui/plot/plot';

// 400 × 200 CSS pixels: plot area 330 × 150 at (56, 10).
const geometry: PlotGeometry = {
  width: 400,
  height: 200,
  x: { min: 0, max: 10 },
  y: { min: -1, max: 1 },
};
const handle = (id: string, x: number, y: number): PlotHandle => ({
  id,
  x,
  y,
  color: '#000',
  label: id,
});
const content = (fields: Partial<PlotContent> = {}): PlotContent => ({
  xAxis: { label: 't', unit: 'frames' },
  yAxis: { label: 's' },
  series: [],
  markers: [],
  handles: [],
  cursor: null,
  ...fields,
});

describe('geometry', () => {
  it('the plot area is the canvas less the margins, at least one pixel', () => {
    expect(plotWidth(geometry)).toBe(400 - MARGIN.left - MARGIN.right);
    expect(plotHeight(geometry)).toBe(200 - MARGIN.top - MARGIN.bottom);
    expect(plotWidth({ ...geometry, width: 0 })).toBe(1);
  });

  it('data corners map to the plot area corners (y downwards) and back', () => {
    expect(dataToPixel(geometry, 0, -1)).toEqual([56, 160]);
    expect(dataToPixel(geometry, 10, 1)).toEqual([386, 10]);
    const [x, y] = pixelToData(geometry, ...dataToPixel(geometry, 3.7, 0.25));
    expect(x).toBeCloseTo(3.7, 12);
    expect(y).toBeCloseTo(0.25, 12);
  });
});

describe('ranges', () => {
  it('both fixed ends are kept; without data the defaults 0…1', () => {
    expect(axisRange({ label: 'u', min: 0, max: 1 }, [5, 7], 6)).toEqual({ min: 0, max: 1 });
    expect(axisRange({ label: 'u' }, [], 6)).toEqual({ min: 0, max: 1 });
    expect(axisRange({ label: 'u', min: 2 }, [], 6)).toEqual({ min: 2, max: 1 });
  });

  it('fitted to the finite data at nice numbers, a fixed min kept', () => {
    expect(axisRange({ label: 'u' }, [0.13, 9.2], 6)).toEqual({ min: 0, max: 10 });
    expect(axisRange({ label: 'r', min: 0 }, [0.3, 0.72], 5)).toEqual({ min: 0, max: 0.8 });
  });

  it('series, markers and handles all count; non-finite values do not', () => {
    const ranges = fittedRanges(
      content({
        series: [
          {
            id: 'a',
            label: 'a',
            color: '#000',
            points: [
              [0, 0],
              [4, Number.NaN],
            ],
          },
        ],
        markers: [{ x: 9.5, y: 0.5, color: '#000' }],
        handles: [handle('h', 1, -0.9)],
      }),
    );
    expect(ranges).toEqual({ x: { min: 0, max: 10 }, y: { min: -1, max: 0.5 } });
  });
});

describe('plotSummary', () => {
  it('names the axes with units, the ranges, each labelled series, the counts and the cursor', () => {
    const text = plotSummary(
      content({
        series: [
          {
            id: 'a',
            label: 'G(u)',
            color: '#000',
            points: [
              [0, 0],
              [1, 2.5],
            ],
          },
          { id: 'b', label: '', color: '#000', points: [[0, 1]] },
        ],
        markers: [{ x: 0, y: 0, color: '#000' }],
        handles: [handle('h', 0, 0), handle('k', 1, 1)],
        cursor: 0.25,
      }),
      geometry,
    );
    expect(text).toBe(
      's against t (frames); horizontal axis from 0 to 10, vertical axis from −1 to 1. ' +
        'G(u): 2 points, from 0 to 2.5. 1 markers. 2 draggable handles. Cursor at 0.25.',
    );
  });
});

describe('handles', () => {
  const handles = [handle('a', 5, 0), handle('b', 5, 0), handle('c', 0, -1)];

  it('the nearest within the radius; of two at one place the later (drawn on top)', () => {
    const [px, py] = dataToPixel(geometry, 5, 0);
    expect(handleAt(geometry, handles, px + 3, py, 9)?.id).toBe('b');
    expect(handleAt(geometry, handles, 57, 159, 9)?.id).toBe('c');
    expect(handleAt(geometry, handles, px + 10, py, 9)).toBeNull();
  });

  it('arrows move by 1 % of the axis range, 10 % with Shift; other keys not', () => {
    expect(nudged(handles[0]!, 'ArrowRight', false, geometry)).toEqual([5.1, 0]);
    expect(nudged(handles[0]!, 'ArrowDown', true, geometry)).toEqual([5, -0.2]);
    expect(nudged(handles[0]!, 'Delete', false, geometry)).toBeNull();
  });

  it('n and p cycle, wrapping; n with none selected picks the first', () => {
    expect(cycledHandle(handles, 'c', 'n').id).toBe('a');
    expect(cycledHandle(handles, 'a', 'p').id).toBe('c');
    expect(cycledHandle(handles, null, 'n').id).toBe('a');
  });
});
