// The fitting panel and the fit layer with a real SceneStore and an AppContext built here.
import { afterEach, describe, expect, it } from 'vitest';
import { fitBSpline, fittedPosition } from '../../../../src/core/fitting/bspline-fit';
import { LECTURE_FIT_SAMPLES } from '../../../../src/core/fitting/lecture-example';
import { createCurveSpec, createObject, createScene } from '../../../../src/sim/default-scene';
import { evaluateObject } from '../../../../src/sim/evaluate';
import type { FitSpec } from '../../../../src/sim/scene';
import { SceneStore } from '../../../../src/sim/store';
import type { AppContext, Panel } from '../../../../src/ui/context';
import { mountFittingPanel } from '../../../../src/ui/fitting/panel';
import { deviationBetweenSamples, wiggleTable } from '../../../../src/sim/fitting/edits';
import { createFitLayer } from '../../../../src/scene/fitting/fit-layer';
import type { FitState } from '../../../../src/sim/fitting/fit-tracker';

let mounted: { panel: Panel; root: HTMLElement }[] = [];
afterEach(() => {
  mounted.forEach(({ panel, root }) => {
    panel.dispose();
    root.remove();
  });
  mounted = [];
});

function harness(fit: FitSpec | null = null) {
  const curve = createCurveSpec({
    points: [
      [0, 0, 0],
      [2, 0, 1],
      [4, 0, 0],
    ],
  });
  const object = createObject(curve.id);
  const store = new SceneStore(
    createScene({
      curves: [curve],
      objects: [object],
      timeline: { frames: 120, fps: 30, loop: false, frame: 0 },
      fit,
    }),
  );
  let frame = 0;
  const notes: string[] = [];
  const context: AppContext = {
    store,
    getFrame: () => frame,
    setFrame: (f) => {
      frame = f;
    },
    onFrame: () => () => {},
    getSelection: () => ({ curveId: curve.id, objectId: object.id, pointIndex: null }),
    onSelection: () => () => {},
    notify: (message) => notes.push(message),
  };
  const root = document.createElement('div');
  root.style.width = '560px';
  document.body.append(root);
  const panel = mountFittingPanel(root, context);
  mounted.push({ panel, root });
  return { store, context, root, notes };
}

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => resolve(null)));
const buttonNamed = (root: HTMLElement, text: string) =>
  [...root.querySelectorAll('button')].find((b) => b.textContent === text)!;
const layerContext = { selectedObjectId: null, selectedCurveId: null };

describe('the fitting panel', () => {
  it('loads the lecture example in frames and shows residuals and the condition number', async () => {
    const h = harness();
    buttonNamed(h.root, 'Load lecture example').click();
    const fit = h.store.scene.fit!;
    expect(fit.samples.map((s) => s.t)).toEqual(LECTURE_FIT_SAMPLES.map((s) => s.t * 30));
    expect([fit.order, fit.controlPoints, fit.solver]).toEqual([4, 5, 'qr']);
    await nextFrame();
    const rows = h.root.querySelectorAll('tbody')[0]!.rows;
    expect(rows).toHaveLength(7);
    const expected = fitBSpline(fit.samples, { order: 4, controlPoints: 5, solver: 'qr' });
    if (!expected.ok) throw new Error('the lecture example must fit');
    expect(rows[3]!.cells[5]!.textContent).not.toBe('—');
    expect(Number(rows[3]!.cells[5]!.textContent)).toBeCloseTo(expected.residualLengths[3]!, 3);
    expect(h.root.textContent).toContain('κ(N) =');
    expect(h.root.querySelector('.ml-error')!.textContent).toBe('');
  });

  it('says "too few points" when there are fewer samples than control points', async () => {
    const h = harness();
    buttonNamed(h.root, 'Load lecture example').click();
    const count = h.root.querySelector<HTMLInputElement>('input[data-field="control-points"]')!;
    count.value = '8';
    count.dispatchEvent(new Event('change'));
    expect(h.store.scene.fit!.controlPoints).toBe(8);
    await nextFrame();
    expect(h.root.querySelector('.ml-error')!.textContent).toBe(
      'Too few points: 8 control points need at least 8 samples, got 7.',
    );
  });

  it('names the rank deficiency when a knot span has no samples of its own', async () => {
    // Six samples, all but one early in time: the control points acting late are not determined.
    const samples = [0, 1, 2, 3, 4, 100].map((t) => ({ t, p: [t, 0, 0] as const }));
    const h = harness({ samples, order: 4, controlPoints: 6, solver: 'qr' });
    await nextFrame();
    const text = h.root.querySelector('.ml-error')!.textContent!;
    expect(text.startsWith('Rank deficient')).toBe(true);
    expect(text).toContain('control point');
  });

  it('shows the normal equations failing on ill-conditioned samples where QR still fits', async () => {
    const h = harness();
    buttonNamed(h.root, 'Load ill-conditioned example').click();
    const spec = h.store.scene.fit!;
    expect(spec.solver).toBe('normal-equations');
    await nextFrame();
    const error = h.root.querySelector('.ml-error')!.textContent!;
    expect(error.startsWith('The normal equations fail')).toBe(true);
    expect(error).toContain('QR');
    const select = h.root.querySelector<HTMLSelectElement>('select[data-field="solver"]')!;
    select.value = 'qr';
    select.dispatchEvent(new Event('change'));
    await nextFrame();
    expect(h.root.querySelector('.ml-error')!.textContent).toBe('');
    const qr = fitBSpline(h.store.scene.fit!.samples, {
      order: 4,
      controlPoints: 12,
      solver: 'qr',
    });
    if (!qr.ok) throw new Error('QR must fit');
    expect(qr.conditionNumber).toBeGreaterThan(1e7);
    expect(h.root.textContent).toContain(
      `κ(N) = ${qr.conditionNumber.toExponential(3).replace('e+', 'e')}`,
    );
  });

  it('switches the solver through the store, undoably', () => {
    const h = harness();
    buttonNamed(h.root, 'Load lecture example').click();
    const select = h.root.querySelector<HTMLSelectElement>('select[data-field="solver"]')!;
    select.value = 'normal-equations';
    select.dispatchEvent(new Event('change'));
    expect(h.store.scene.fit!.solver).toBe('normal-equations');
    h.store.undo();
    expect(h.store.scene.fit!.solver).toBe('qr');
  });

  it('adds the moving object’s position at the current frame as a sample', () => {
    const h = harness();
    h.context.setFrame(40);
    buttonNamed(h.root, 'Add object position').click();
    const scene = h.store.scene;
    const position = evaluateObject(scene, scene.objects[0]!, 40).position;
    expect(scene.fit!.samples).toHaveLength(1);
    expect(scene.fit!.samples[0]!.t).toBe(40);
    scene.fit!.samples[0]!.p.forEach((c, i) => expect(c).toBeCloseTo(position[i]!, 8));
  });

  it('edits a sample in the table', async () => {
    const h = harness();
    buttonNamed(h.root, 'Load lecture example').click();
    await nextFrame();
    const input = h.root.querySelector<HTMLInputElement>('input[aria-label="sample 2 y"]')!;
    input.value = '2.5';
    input.dispatchEvent(new Event('change'));
    expect(h.store.scene.fit!.samples[1]!.p[1]).toBe(2.5);
  });

  it('shows more wiggle between samples at higher order, and "Use" picks that order', async () => {
    const h = harness();
    buttonNamed(h.root, 'Load lecture example').click();
    await nextFrame();
    const fit = h.store.scene.fit!;
    // Six control points for seven samples: the higher orders are longer and turn more.
    const rows = wiggleTable({ ...fit, controlPoints: 6 });
    expect(rows.map((r) => r.order)).toEqual([2, 3, 4, 5, 6]);
    expect(rows[4]!.extraLength!).toBeGreaterThan(rows[0]!.extraLength!);
    expect(rows[4]!.extraLength!).toBeGreaterThan(rows[2]!.extraLength!);
    expect(rows[4]!.turning!).toBeGreaterThan(2 * rows[0]!.turning!);
    const table = h.root.querySelectorAll('tbody')[1]!;
    expect(table.rows).toHaveLength(5);
    const useThree = table.rows[1]!.querySelector('button')!;
    useThree.click();
    expect(h.store.scene.fit!.order).toBe(3);
  });
});

describe('the fit layer', () => {
  it('draws the fitted curve through the fit, its control points and the current-frame marker', () => {
    const h = harness();
    buttonNamed(h.root, 'Load lecture example').click();
    const scene = h.store.scene;
    const layer = createFitLayer();
    layer.update(scene, 60, layerContext);
    const state = layer.state();
    const fit = fitBSpline(scene.fit!.samples, { order: 4, controlPoints: 5, solver: 'qr' });
    if (!fit.ok) throw new Error('the lecture example must fit');
    expect(state.controlPoints).toEqual(fit.controlPoints);
    expect(state.samples).toHaveLength(7);
    expect(state.curve).toHaveLength(401);
    expect(state.curve[0]).toEqual(fittedPosition(fit, 0));
    expect(state.marker).toEqual(fittedPosition(fit, 60));
    expect(deviationBetweenSamples(fit, scene.fit!.samples)).toBeGreaterThan(0);
    layer.update({ ...scene, fit: null }, 60, layerContext);
    expect(layer.state()).toEqual({ curve: [], controlPoints: [], samples: [], marker: null });
    layer.dispose();
  });

  it('shows only the samples when the fit fails', () => {
    const layer = createFitLayer();
    const h = harness({
      samples: [{ t: 0, p: [0, 0, 0] }],
      order: 4,
      controlPoints: 5,
      solver: 'qr',
    });
    layer.update(h.store.scene, 0, layerContext);
    const state = layer.state();
    expect(state.samples).toEqual([[0, 0, 0]]);
    expect(state.curve).toEqual([]);
    expect(state.marker).toBeNull();
    layer.dispose();
  });
});

describe('a fit computed in the worker (context.fits)', () => {
  it('shows "Computing the fit… 40 %" while the tracker computes, then the fit when it reports', async () => {
    const spec: FitSpec = {
      samples: LECTURE_FIT_SAMPLES.map(({ t, p }) => ({ t, p })),
      order: 4,
      controlPoints: 5,
      solver: 'qr',
    };
    const curve = createCurveSpec({
      points: [
        [0, 0, 0],
        [1, 0, 0],
      ],
    });
    const store = new SceneStore(createScene({ curves: [curve], fit: spec }));
    const listeners: ((state: FitState) => void)[] = [];
    let computing = true;
    const fits = {
      jobsStarted: 1,
      stateOf: (s: FitSpec | null) =>
        s === null
          ? ({ kind: 'none' } as const)
          : computing
            ? ({ kind: 'computing', spec: s, progress: 0.4 } as const)
            : ({ kind: 'ready', spec: s, fit: fitBSpline(s.samples, s) } as const),
      subscribe: (listener: (state: FitState) => void) => {
        listeners.push(listener);
        return () => {};
      },
      dispose: () => {},
    };
    const context: AppContext = {
      store,
      getFrame: () => 0,
      setFrame: () => {},
      onFrame: () => () => {},
      getSelection: () => ({ curveId: curve.id, objectId: null, pointIndex: null }),
      onSelection: () => () => {},
      notify: () => {},
      fits,
    };
    const root = document.createElement('div');
    document.body.append(root);
    const panel = mountFittingPanel(root, context);
    mounted.push({ panel, root });
    expect(root.textContent).toContain('Computing the fit… 40 %');
    computing = false;
    listeners.forEach((listener) => listener(fits.stateOf(spec)));
    await new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
    expect(root.textContent).not.toContain('Computing the fit');
  });
});
