// The fitting panel's view model in Node: which fit and lines it shows (here, from the worker's
// tracker, or while computing), the residual column, the plot series, the wiggle rows, and the
// Scene edit of each input.
import { describe, expect, it } from 'vitest';
import { createScene } from '../../../src/sim/default-scene';
import type { FitSpec } from '../../../src/sim/scene';
import type { FitState } from '../../../src/sim/fitting/fit-tracker';
import {
  EMPTY_FIT,
  fitOf,
  illConditionedFit,
  lectureFit,
  withFit,
} from '../../../src/sim/fitting/edits';
import { formatValue } from '../../../src/ui/plot/ticks';
import {
  addRowEdit,
  changeFit,
  componentSeries,
  fitView,
  loadLectureEdit,
  residualSeries,
  residualText,
  sampleFieldName,
  sampleMarkers,
  wiggleView,
} from '../../../src/ui/fitting/model';

const lecture = lectureFit(24);
const tracker = (state: FitState) => ({ stateOf: () => state });

describe('fitView', () => {
  it('no fit or no samples: no message and the hint to add points', () => {
    const expected = {
      fit: null,
      message: '',
      stats: 'No samples yet: load the lecture’s example or add points.',
    };
    expect(fitView(null)).toEqual(expected);
    expect(fitView(EMPTY_FIT)).toEqual(expected);
  });

  it('the lecture example fits exactly enough: no message, κ(N) and κ² and the residuals', () => {
    const view = fitView(lecture);
    expect(view.message).toBe('');
    expect(view.fit?.ok).toBe(true);
    const fit = fitOf(lecture);
    if (!fit.ok) throw new Error('lecture fit fails');
    expect(view.stats).toContain(`κ(N) = ${formatValue(fit.conditionNumber)};`);
    expect(view.stats).toMatch(/^κ\(N\) = .+; the normal equations solve with κ\(NᵀN\) = κ² = /);
    expect(view.stats).toContain(`rms residual ${formatValue(fit.rmsResidual)},`);
    expect(view.stats).toContain('Normal equations and QR differ by');
  });

  it('a computing fit shows its progress in percent and keeps the statistics line', () => {
    const view = fitView(lecture, tracker({ kind: 'computing', spec: lecture, progress: 0.426 }));
    expect(view).toEqual({ fit: null, message: 'Computing the fit… 43 %', stats: null });
  });

  it('a ready fit from the tracker is the one shown', () => {
    const fit = fitOf(lecture);
    expect(fitView(lecture, tracker({ kind: 'ready', spec: lecture, fit })).fit).toBe(fit);
  });

  it('the ill-conditioned example with the normal equations: "The normal equations fail"', () => {
    const view = fitView(illConditionedFit('normal-equations'));
    expect(view.fit?.ok).toBe(false);
    expect(view.message).toMatch(/^The normal equations fail: .+\.$/);
    expect(view.stats).toBe('');
  });

  it('too few points: the lead names it, no statistics', () => {
    const spec: FitSpec = { ...lecture, samples: lecture.samples.slice(0, 2) };
    const view = fitView(spec);
    expect(view.message).toMatch(/^Too few points: /);
    expect(view.stats).toBe('');
  });

  it('two samples at one time are named as averaged', () => {
    const first = lecture.samples[0]!;
    const spec: FitSpec = {
      ...lecture,
      samples: [first, { ...first, p: [9, 9, 9] }, ...lecture.samples.slice(1)],
    };
    expect(fitView(spec).stats).toContain(
      'Samples 1 and 2 share a time: their positions are averaged.',
    );
  });
});

describe('table and plots', () => {
  it('residual cells: the value with a fit, a dash without one', () => {
    const fit = fitOf(lecture);
    expect(residualText(null, 0)).toBe('—');
    if (!fit.ok) throw new Error('lecture fit fails');
    expect(residualText(fit, 0)).toBe(formatValue(fit.residualLengths[0]!));
  });

  it('sample field names say the sample and the coordinate', () => {
    expect(sampleFieldName(1, 't')).toBe('sample 2 time (frame)');
    expect(sampleFieldName(0, 2)).toBe('sample 1 z');
  });

  it('three markers per sample, one per coordinate, at the sample time', () => {
    const markers = sampleMarkers(lecture.samples);
    expect(markers).toHaveLength(3 * lecture.samples.length);
    expect(markers[1]).toEqual({
      x: lecture.samples[0]!.t,
      y: lecture.samples[0]!.p[1],
      color: '#2f9e44',
    });
  });

  it('component series: x, y, z with 201 points over the time range; none without a fit', () => {
    const fit = fitOf(lecture);
    if (!fit.ok) throw new Error('lecture fit fails');
    const series = componentSeries(fit);
    expect(series.map((s) => s.id)).toEqual(['x', 'y', 'z']);
    expect(series[0]!.points).toHaveLength(201);
    expect(series[0]!.points[0]![0]).toBe(fit.timeRange[0]);
    expect(series[0]!.points[200]![0]).toBeCloseTo(fit.timeRange[1], 12);
    expect(componentSeries(null)).toEqual([]);
  });

  it('residual series: one point per sample at its time with its |residual|', () => {
    const fit = fitOf(lecture);
    if (!fit.ok) throw new Error('lecture fit fails');
    const [series] = residualSeries(lecture.samples, fit);
    expect(series!.points).toEqual(lecture.samples.map((s, j) => [s.t, fit.residualLengths[j]]));
    expect(residualSeries(lecture.samples, null)).toEqual([]);
  });
});

describe('wiggleView', () => {
  it('k = 2…6, the current order marked; nothing without a fit', () => {
    const view = wiggleView(lecture, fitOf(lecture));
    expect(view.noteHidden).toBe(false);
    expect(view.rows.map((r) => r.order)).toEqual([2, 3, 4, 5, 6]);
    expect(view.rows.filter((r) => r.current).map((r) => r.order)).toEqual([lecture.order]);
    expect(wiggleView(lecture, null)).toEqual({ rows: [], noteHidden: false });
    expect(wiggleView(null, null)).toEqual({ rows: [], noteHidden: false });
  });
});

describe('edits', () => {
  const scene = createScene({ timeline: { ...createScene().timeline, fps: 24 } });

  it('load lecture keeps the chosen solver, QR by default', () => {
    expect(loadLectureEdit(withFit(scene, null)).fit).toEqual(lectureFit(24, 'qr'));
    const withNormal = withFit(scene, { ...EMPTY_FIT, solver: 'normal-equations' });
    expect(loadLectureEdit(withNormal).fit?.solver).toBe('normal-equations');
  });

  it('add row: frame 0 at the origin on an empty fit, then ten frames after the last sample', () => {
    const one = addRowEdit(EMPTY_FIT);
    expect(one.samples).toEqual([{ t: 0, p: [0, 0, 0] }]);
    const two = addRowEdit({ ...one, samples: [{ t: 5, p: [1, 2, 3] }] });
    expect(two.samples[1]).toEqual({ t: 15, p: [1, 2, 3] });
  });

  it('changeFit edits the empty fit when the scene has none', () => {
    const edited = changeFit((fit) => ({ ...fit, order: 3 }))(withFit(scene, null));
    expect(edited.fit).toEqual({ ...EMPTY_FIT, order: 3 });
  });
});
