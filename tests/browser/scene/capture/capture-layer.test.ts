// The capture layer in a real Chromium: the raw samples are the capture's, each smoother's line
// is its core output, and the truth of a generated capture is drawn.
import { describe, expect, it } from 'vitest';
import { createCaptureLayer } from '../../../../src/scene/capture/capture-layer';
import {
  captureData,
  DEFAULT_CAPTURE,
  smootherResults,
  withCapture,
} from '../../../../src/sim/capture/edits';
import { defaultScene } from '../../../../src/sim/default-scene';

describe('capture layer', () => {
  it('draws the raw samples, the truth and one line per smoother, equal to the core’s output', () => {
    const layer = createCaptureLayer();
    layer.update(withCapture(defaultScene(), DEFAULT_CAPTURE), 0, {
      selectedObjectId: null,
      selectedCurveId: null,
    });
    const state = layer.state();
    const data = captureData(DEFAULT_CAPTURE);
    expect(state.raw).toEqual(data.points);
    expect(state.truth).toEqual(data.truth);
    const results = smootherResults(DEFAULT_CAPTURE);
    expect(Object.keys(state.smoothed)).toEqual(results.map((r) => r.smoother.id));
    for (const r of results) {
      if (!r.outcome.ok) throw new Error(r.outcome.message);
      expect(state.smoothed[r.smoother.id]).toEqual(r.outcome.smoothing.points);
    }
    layer.dispose();
  });
});
