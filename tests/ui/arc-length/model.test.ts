// The arc-length panel's view model in Node: the measured curve, the table cells and the plots'
// data checked against closed forms on a straight line.
import { describe, expect, it } from 'vitest';
import { curveOf, parametrizationOf } from '../../../src/sim/build-curve';
import { createCurveSpec, createScene } from '../../../src/sim/default-scene';
import {
  arcLengthPlots,
  measuredCurve,
  methodCells,
  queryText,
  rootCells,
} from '../../../src/ui/arc-length/model';

const line = createCurveSpec({
  type: 'polyline',
  points: [
    [0, 0, 0],
    [3, 4, 0],
  ],
});
const lone = createCurveSpec({ points: [[1, 1, 1]] });

describe('measuredCurve', () => {
  it('the selected curve when it has two points, else the first that has', () => {
    const scene = createScene({ curves: [lone, line], objects: [] });
    expect(measuredCurve(scene, line.id)).toBe(scene.curves[1]);
    expect(measuredCurve(scene, lone.id)).toBe(scene.curves[1]);
    expect(measuredCurve(createScene({ curves: [lone], objects: [] }), null)).toBeNull();
  });
});

describe('cells', () => {
  it('a method row: 10 significant digits, dashes where a method has no number', () => {
    expect(
      methodCells({
        id: 'x',
        name: 'x',
        explanation: '',
        value: 5,
        error: null,
        errorEstimate: 1e-9,
        evaluations: 40,
        microseconds: null,
        note: '',
      }),
    ).toEqual(['5.000000000', '—', '1.0e-9', '40', '—']);
  });

  it('a root row that fails says why', () => {
    const cells = rootCells({
      id: 'newton',
      name: 'Newton',
      explanation: '',
      u: null,
      error: null,
      iterations: null,
      evaluations: 12,
      microseconds: 3,
      note: 'left-domain',
    });
    expect(cells[0]).toBe('fails: left-domain');
    expect(cells[3]).toBe('12');
  });

  it('the query line names s and the percentage of L', () => {
    expect(queryText(0.5, 5)).toBe('s = 2.5 (50 % of L)');
  });
});

describe('arcLengthPlots', () => {
  it('on a straight line of length 5: G(u) = 5u, speed 5, beads at equal Δu and Δs coincide', () => {
    const curve = curveOf(line);
    const parametrization = parametrizationOf(line);
    const data = arcLengthPlots(
      curve,
      parametrization,
      { count: 5, equalU: true, equalS: true },
      1000,
    );
    for (const [u, s] of data.length) expect(s).toBeCloseTo(5 * u, 12);
    for (const [, speed] of data.speed) expect(speed).toBeCloseTo(5, 12);
    expect(data.tableSteps).toBe(512);
    expect(data.table.at(-1)![1]).toBeCloseTo(5, 12);
    expect(data.lengthMarkers).toHaveLength(10);
    const us = data.lengthMarkers.slice(0, 5).map((m) => m.x);
    const ss = data.lengthMarkers.slice(5).map((m) => m.x);
    us.forEach((u, i) => expect(ss[i]).toBeCloseTo(u, 10));
  });

  it('beads switched off leave no markers', () => {
    const data = arcLengthPlots(
      curveOf(line),
      parametrizationOf(line),
      { count: 5, equalU: false, equalS: false },
      16,
    );
    expect(data.lengthMarkers).toEqual([]);
    expect(data.tableSteps).toBe(16);
  });
});
