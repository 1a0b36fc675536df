// The toolbar's view model in Node: what the controls show, and the family switch that would
// freeze the tab (one Bézier above the cap, issue 13 item 1) refused with piecewise offered.
import { describe, expect, it } from 'vitest';
import { defaultScene } from '../../src/sim/default-scene';
import { SCENE_LIMITS } from '../../src/sim/limits';
import type { Scene } from '../../src/sim/scene';
import { NO_SELECTION } from '../../src/ui/editor-state';
import { chooseVariant, toolbarView } from '../../src/ui/toolbar-model';

const withPoints = (scene: Scene, count: number): Scene => ({
  ...scene,
  curves: scene.curves.map((c, i) =>
    i === 0
      ? { ...c, points: Array.from({ length: count }, (_, k) => [k, 0, (k * k) % 7] as const) }
      : c,
  ),
});

describe('toolbarView', () => {
  it('shows the default curve: centripetal Catmull-Rom with its tension, B-spline options hidden', () => {
    const view = toolbarView(defaultScene(), NO_SELECTION);
    expect(view.hasCurve).toBe(true);
    expect(view.variant).toBe('catmull-rom-centripetal');
    expect(view.tension).toBe(0.5);
    expect(view.tensionText).toBe('0.50');
    expect(view.showTension).toBe(true);
    expect(view.showBspline).toBe(false);
    expect(view.hasPoint).toBe(false);
    expect([view.orderMin, view.orderMax]).toEqual([2, 10]);
  });

  it('an empty scene disables the curve controls', () => {
    const scene = { ...defaultScene(), curves: [], objects: [] };
    const view = toolbarView(scene, NO_SELECTION);
    expect(view.hasCurve).toBe(false);
    expect(view.variant).toBeNull();
  });
});

describe('chooseVariant', () => {
  it('at the cap (41 points) one Bézier is an edit', () => {
    const scene = withPoints(defaultScene(), SCENE_LIMITS.singleBezierPoints);
    const choice = chooseVariant(scene, NO_SELECTION, 'bezier-single');
    expect(choice.kind).toBe('edit');
    if (choice.kind !== 'edit') return;
    expect(choice.scene.curves[0]!.type).toBe('bezier');
    expect(choice.scene.curves[0]!.bezier.mode).toBe('single');
  });

  it('above the cap it is refused, the message names the cap, piecewise cubic is offered', () => {
    const scene = withPoints(defaultScene(), 300);
    const choice = chooseVariant(scene, NO_SELECTION, 'bezier-single');
    expect(choice.kind).toBe('refused');
    if (choice.kind !== 'refused') return;
    expect(choice.message).toContain('300 points would have degree 299');
    expect(choice.message).toContain('at most 41 points (degree 40)');
    expect(choice.offer.label).toBe('Use piecewise cubic Bézier');
    expect(choice.offer.scene.curves[0]!.bezier.mode).toBe('piecewise-cubic');
    expect(choice.offer.scene.curves[0]!.type).toBe('bezier');
    expect(choice.offer.scene.curves[0]!.points).toBe(scene.curves[0]!.points);
  });

  it('other families are edits whatever the length', () => {
    const scene = withPoints(defaultScene(), 300);
    const choice = chooseVariant(scene, NO_SELECTION, 'bspline');
    expect(choice.kind === 'edit' && choice.scene.curves[0]!.type).toBe('bspline');
  });

  it('no curve: nothing to do', () => {
    const scene = { ...defaultScene(), curves: [], objects: [] };
    expect(chooseVariant(scene, NO_SELECTION, 'polyline')).toEqual({ kind: 'none' });
  });
});
