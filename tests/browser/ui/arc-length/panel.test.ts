// The arc-length method panel with a real SceneStore and an AppContext built here, in Chromium.
import { afterEach, describe, expect, it } from 'vitest';
import {
  createCurveSpec,
  createObject,
  createScene,
  DEFAULT_VIEW,
} from '../../../../src/sim/default-scene';
import { parametrizationOf } from '../../../../src/sim/build-curve';
import type { CurveSpec } from '../../../../src/sim/scene';
import { SceneStore } from '../../../../src/sim/store';
import type { AppContext, Panel } from '../../../../src/ui/context';
import { mountArcLengthPanel } from '../../../../src/ui/arc-length/panel';
import { arcLengthMethods, parameterMethods } from '../../../../src/ui/arc-length/methods';
import { curveOf } from '../../../../src/sim/build-curve';
import { plotOf } from '../../../../src/ui/plot/plot';
import { gaussLegendreArcLength } from '../../../../src/core/arc-length/gauss-legendre';
import type { Parameter } from '../../../../src/core/units';

let mounted: { panel: Panel; root: HTMLElement }[] = [];
afterEach(() => {
  mounted.forEach(({ panel, root }) => {
    panel.dispose();
    root.remove();
  });
  mounted = [];
});

const FIVE_POINTS = [
  [-4.5, 0, 1.5],
  [-3, 0, -1.5],
  [0.5, 0, -2],
  [1.5, 0, 1],
  [4.5, 0, 1.5],
] as const;

function harness(curve: CurveSpec) {
  const store = new SceneStore(
    createScene({
      curves: [curve],
      objects: [createObject(curve.id)],
      view: { ...DEFAULT_VIEW, beads: { count: 11, equalU: true, equalS: true } },
    }),
  );
  const context: AppContext = {
    store,
    getFrame: () => 0,
    setFrame: () => {},
    onFrame: () => () => {},
    getSelection: () => ({ curveId: curve.id, objectId: null, pointIndex: null }),
    onSelection: () => () => {},
    notify: () => {},
  };
  const root = document.createElement('div');
  root.style.width = '640px';
  document.body.append(root);
  const panel = mountArcLengthPanel(root, context);
  mounted.push({ panel, root });
  return { store, root };
}

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => resolve(null)));

function cells(root: HTMLElement, method: string): string[] {
  const row = root.querySelector(`tbody tr[data-method="${method}"]`)!;
  return [...row.children].map((c) => c.textContent ?? '');
}

describe('the arc-length method panel', () => {
  it('lists every method with its length, error, estimate, evaluations and time', () => {
    const spec = createCurveSpec({ points: FIVE_POINTS });
    const h = harness(spec);
    const ids = [...h.root.querySelectorAll('table')[0]!.querySelectorAll('tbody tr')].map(
      (r) => (r as HTMLElement).dataset.method,
    );
    expect(ids).toEqual([
      'forward-differences',
      'adaptive-forward-differences',
      'gauss-legendre',
      'adaptive-gauss',
      'analytic',
      'parametrization',
    ]);
    const L = parametrizationOf(spec).length;
    for (const id of ['adaptive-gauss', 'parametrization']) {
      expect(Number(cells(h.root, id)[1])).toBeCloseTo(L, 8);
    }
    // A cubic has no closed form: the analytic row says so instead of giving a number.
    expect(cells(h.root, 'analytic')[1]).toBe('n/a');
    expect(h.root.textContent).toContain('elliptic integral');
    // Gauss–Legendre spends 5 derivative evaluations per segment: 4 segments.
    expect(cells(h.root, 'gauss-legendre')[4]).toBe('20');
    expect(h.root.textContent).toContain('Supersample the curve at equal Δu');
  });

  it('ranks the methods as the lecture says: adaptive beats plain, Gauss beats chords', () => {
    const spec = createCurveSpec({ points: FIVE_POINTS });
    const { rows, reference } = arcLengthMethods(curveOf(spec), spec, parametrizationOf(spec));
    const byId = Object.fromEntries(rows.map((r) => [r.id, r]));
    // The reference agrees with an independent one: 24-point Gauss on 256 equal pieces.
    const curve = curveOf(spec);
    let composite = 0;
    for (let i = 0; i < 256; i++) {
      composite += gaussLegendreArcLength(
        curve,
        (i / 256) as Parameter,
        ((i + 1) / 256) as Parameter,
        24,
      ).value;
    }
    expect(Math.abs(reference - composite)).toBeLessThan(1e-13 * reference);
    expect(Math.abs(reference - parametrizationOf(spec).length)).toBeLessThan(1e-11 * reference);
    expect(byId['adaptive-forward-differences']!.error!).toBeLessThan(
      byId['forward-differences']!.error!,
    );
    expect(byId['gauss-legendre']!.error!).toBeLessThan(byId['forward-differences']!.error!);
    expect(byId['adaptive-gauss']!.error!).toBeLessThan(1e-9);
    // Chords are shorter than arcs: forward differences always underestimate.
    expect(byId['forward-differences']!.value!).toBeLessThan(reference);
    // Richardson's estimate of the table's error has the right size.
    const fd = byId['forward-differences']!;
    expect(fd.errorEstimate! / fd.error!).toBeGreaterThan(0.3);
    expect(fd.errorEstimate! / fd.error!).toBeLessThan(3);
  });

  it('gives the closed form for a polyline and for a quadratic Bézier', () => {
    const polyline = createCurveSpec({
      type: 'polyline',
      points: [
        [0, 0, 0],
        [3, 4, 0],
        [3, 4, 12],
      ],
    });
    const rows = arcLengthMethods(curveOf(polyline), polyline, parametrizationOf(polyline)).rows;
    expect(rows.find((r) => r.id === 'analytic')!.value).toBe(17);
    const quadratic = createCurveSpec({
      type: 'bezier',
      bezier: { mode: 'single' },
      points: [
        [0, 0, 0],
        [1, 2, 0],
        [2, 0, 0],
      ],
    });
    const q = arcLengthMethods(curveOf(quadratic), quadratic, parametrizationOf(quadratic));
    const analytic = q.rows.find((r) => r.id === 'analytic')!;
    expect(analytic.error!).toBeLessThan(1e-12);
    expect(analytic.evaluations).toBe(0);
  });

  it('updates the table while the user drags a point, once per animation frame', async () => {
    const spec = createCurveSpec({ points: FIVE_POINTS });
    const h = harness(spec);
    const before = cells(h.root, 'adaptive-gauss')[1];
    let moved = spec;
    for (let i = 1; i <= 5; i++) {
      moved = { ...moved, points: moved.points.map((p, j) => (j === 2 ? [0.5, i * 0.4, -2] : p)) };
      const next = moved;
      h.store.update((scene) => ({ ...scene, curves: [next] }), { coalesce: 'drag' });
    }
    expect(cells(h.root, 'adaptive-gauss')[1]).toBe(before);
    await nextFrame();
    await nextFrame();
    expect(Number(cells(h.root, 'adaptive-gauss')[1])).toBeCloseTo(
      parametrizationOf(moved).length,
      8,
    );
  });

  it('plots G(u) up to L and the speed, with equal-Δs beads equally spaced in s', async () => {
    const spec = createCurveSpec({ points: FIVE_POINTS });
    const h = harness(spec);
    await nextFrame();
    const [lengthPlot, speedPlot] = [...h.root.querySelectorAll('figure')].map((f) => plotOf(f)!);
    const g = lengthPlot!.series.find((s) => s.id === 'g')!.points;
    const L = parametrizationOf(spec).length;
    expect(g[0]).toEqual([0, 0]);
    expect(g[g.length - 1]![1]).toBeCloseTo(L, 12);
    expect(speedPlot!.series[0]!.points.every((p) => p[1] > 0)).toBe(true);
    expect(lengthPlot!.element.textContent).toContain('Arc length s = G(u)');
  });

  it('finds u given s by every method and names why plain Newton fails at a cusp', () => {
    const cusp = createCurveSpec({
      type: 'bezier',
      bezier: { mode: 'single' },
      points: [
        [-2, 0, 0],
        [2, 4, 0],
        [-2, 4, 0],
        [2, 0, 0],
      ],
    });
    const curve = curveOf(cusp);
    const parametrization = parametrizationOf(cusp);
    for (const fraction of [0.2, 0.5, 0.8]) {
      const { rows, reference } = parameterMethods(
        curve,
        parametrization,
        fraction * parametrization.length,
      );
      const bisection = rows.find((r) => r.id === 'bisection')!;
      const guarded = rows.find((r) => r.id === 'safeguarded-newton')!;
      expect(bisection.error!).toBeLessThan(1e-12);
      // At the cusp (s = L/2) s − s_c ∝ (u − u_c)²: an error δs in s is √(2δs/|P″|) in u,
      // ~1e-7 for δs ~ 1e-14.
      expect(guarded.error!).toBeLessThan(fraction === 0.5 ? 1e-6 : 1e-10);
      expect(
        Math.abs(
          parametrization.parameterAtArcLength((fraction * parametrization.length) as never) -
            reference,
        ),
      ).toBeLessThan(fraction === 0.5 ? 1e-6 : 1e-9);
      const newton = rows.find((r) => r.id === 'newton-raphson')!;
      if (newton.u === null)
        expect(newton.note).toMatch(/divides by zero|left \[0, 1\]|no convergence/);
    }
  });
});
