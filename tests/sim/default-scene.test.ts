import { describe, expect, it } from 'vitest';
import { parametrizationOf } from '../../src/sim/build-curve';
import {
  createCurveSpec,
  createObject,
  createScene,
  defaultScene,
  nextId,
  OBJECT_COLORS,
  sampleScenes,
} from '../../src/sim/default-scene';
import { beadsOfCurve } from '../../src/sim/evaluate';
import { validateScene } from '../../src/sim/schema';
import { distance } from '../../src/core/vector';

describe('defaultScene', () => {
  it('is valid and the same value every time (no randomness)', () => {
    expect(validateScene(defaultScene())).toEqual({ ok: true, scene: defaultScene() });
  });

  it('is the brief’s first page: one curve in the XZ plane, one arrow at constant speed, 120 frames at 30 fps looping, 20 beads of each kind', () => {
    const scene = defaultScene();
    expect(scene.curves).toHaveLength(1);
    const curve = scene.curves[0]!;
    expect(curve.type).toBe('catmull-rom');
    expect(curve.catmullRom.parametrization).toBe('centripetal');
    expect(curve.points).toHaveLength(5);
    expect(curve.points.every((p) => p[1] === 0)).toBe(true);
    expect(scene.objects).toEqual([
      expect.objectContaining({ shape: 'arrow', curveId: curve.id, speed: { kind: 'constant' } }),
    ]);
    expect(scene.timeline).toEqual({ frames: 120, fps: 30, loop: true, frame: 0 });
    expect(scene.view.beads).toEqual({ count: 20, equalU: true, equalS: true });
    expect(scene.view.workPlane).toBe('xz');
  });

  it('shows the lecture’s point: equal Δu beads are visibly unequal in arc length', () => {
    const spec = defaultScene().curves[0]!;
    const { equalU } = beadsOfCurve(spec, 20);
    const gaps = equalU.slice(1).map((p, i) => distance(p, equalU[i]!));
    expect(Math.max(...gaps) / Math.min(...gaps)).toBeGreaterThan(1.5);
    expect(parametrizationOf(spec).length).toBeGreaterThan(10);
  });

  it('has a camera looking at the curve from above and in front', () => {
    const { position, target } = defaultScene().view.camera;
    expect(position[1]).toBeGreaterThan(target[1]);
    expect(target).toEqual([0, 0, 0]);
  });
});

describe('lesson scenes', () => {
  it('are valid, with unique ids', () => {
    const ids = sampleScenes.map((s) => s.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const sample of sampleScenes) expect(validateScene(sample.scene).ok, sample.id).toBe(true);
  });

  it('include the cusp cubic of length 4(2√2 − 1) and a 20-point scene', () => {
    const cusp = sampleScenes.find((s) => s.id === 'cusp')!.scene.curves[0]!;
    expect(parametrizationOf(cusp).length).toBeCloseTo(4 * (2 * Math.SQRT2 - 1), 12);
    const twenty = sampleScenes.find((s) => s.id === 'twenty-points')!.scene.curves[0]!;
    expect(twenty.points).toHaveLength(20);
  });
});

describe('ids and constructors', () => {
  it('nextId takes the first free number', () => {
    expect(nextId('curve', [])).toBe('curve-1');
    expect(nextId('curve', ['curve-1', 'curve-3'])).toBe('curve-2');
    expect(nextId('object', ['object-1', 'object-2'])).toBe('object-3');
  });

  it('createCurveSpec fills defaults and takes the next free id', () => {
    const curve = createCurveSpec({ points: [[1, 2, 3]] }, ['curve-1']);
    expect(curve).toEqual({
      id: 'curve-2',
      name: 'Curve 2',
      type: 'catmull-rom',
      points: [[1, 2, 3]],
      tangents: [],
      closed: false,
      catmullRom: { parametrization: 'centripetal', tension: 0.5 },
      bspline: { order: 4, clamped: true },
      bezier: { mode: 'piecewise-cubic' },
    });
  });

  it('createObject cycles the colours by its number and keeps given fields', () => {
    const third = createObject('curve-1', {}, ['object-1', 'object-2']);
    expect(third.id).toBe('object-3');
    expect(third.color).toBe(OBJECT_COLORS[2]);
    expect(createObject('curve-1', { shape: 'box', trail: true })).toMatchObject({
      id: 'object-1',
      shape: 'box',
      trail: true,
    });
  });

  it('createScene gives a valid empty scene', () => {
    expect(validateScene(createScene()).ok).toBe(true);
  });
});
