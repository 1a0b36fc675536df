import { describe, expect, it } from 'vitest';
import { DEFAULT_CAPTURE, importCsv, withCapture } from '../../../src/sim/capture/edits';
import { defaultScene } from '../../../src/sim/default-scene';
import {
  captureView,
  parameterFields,
  smootherLabel,
  withParameter,
} from '../../../src/ui/capture/model';

describe('capture view model', () => {
  it('the lecture example shows three rows with four readouts and a 129-point response each', () => {
    const view = captureView(withCapture(defaultScene(), DEFAULT_CAPTURE));
    expect(view.samples).toBe(241);
    expect(view.rows.map((r) => r.label)).toEqual([
      '3-point average ×1',
      '5-point cubic',
      'Gaussian σ = 2',
    ]);
    for (const row of view.rows) {
      expect(row.cells).toHaveLength(4);
      expect(row.response).toHaveLength(129);
      expect(row.response[0]![1]).toBeCloseTo(1, 12);
    }
    // The 3-point average's noise gain is 1/16 + 1/4 + 1/16 = 3/8.
    expect(view.rows[0]!.cells[3]).toBe('0.375');
    expect(view.linkMessage).toBeNull();
  });

  it('an imported file has no truth: the RMS cell is a dash', () => {
    const csv = Array.from({ length: 20 }, (_, i) => `${i / 10},${i},${(i * i) % 3},0`).join('\n');
    const scene = importCsv(withCapture(defaultScene(), DEFAULT_CAPTURE), csv, 'walk.csv').scene!;
    const view = captureView(scene);
    expect(view.summary).toMatch(/^Imported walk\.csv: 20 samples/);
    expect(view.rows[0]!.cells[0]).toBe('—');
  });

  it('a Savitzky–Golay window set even becomes the next odd one, the order kept below it', () => {
    const next = withParameter({ method: 'savitzky-golay', window: 7, order: 5 }, 'window', 4);
    expect(next).toEqual({ method: 'savitzky-golay', window: 5, order: 4 });
  });

  it('names and fields of the One Euro filter', () => {
    const spec = { method: 'one-euro', minCutoff: 1, beta: 0.7 } as const;
    expect(smootherLabel(spec)).toBe('One Euro 1 Hz, β = 0.7');
    expect(parameterFields(spec).map((f) => f.key)).toEqual(['minCutoff', 'beta']);
    expect(withParameter(spec, 'beta', 2)).toEqual({ ...spec, beta: 2 });
  });
});
