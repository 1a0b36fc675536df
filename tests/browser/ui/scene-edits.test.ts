// The editor's edits as pure functions of the scene: each returns a new scene (or the same one
// when nothing changes, which the store ignores), and leaves what it does not touch shared.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { defaultScene } from '../../../src/sim/default-scene';
import { validateScene } from '../../../src/sim/schema';
import type { Scene } from '../../../src/sim/scene';
import {
  appendPoint,
  CURVE_VARIANTS,
  deletePoint,
  insertAfter,
  insertPoint,
  movePoint,
  removeCurve,
  setClosed,
  setCurveVariant,
  variantOf,
} from '../../../src/ui/scene-edits';

const scene = defaultScene();
const id = scene.curves[0]!.id;
const points = scene.curves[0]!.points;

describe('scene edits', () => {
  it('appends, inserts, moves and deletes points, sharing the untouched parts', () => {
    const appended = appendPoint(scene, id, [9, 0, 9]);
    expect(appended.curves[0]!.points).toEqual([...points, [9, 0, 9]]);
    expect(appended.objects).toBe(scene.objects);
    expect(appended.view).toBe(scene.view);
    const inserted = insertPoint(scene, id, 0, [7, 7, 7]);
    expect(inserted.curves[0]!.points[0]).toEqual([7, 7, 7]);
    const moved = movePoint(scene, id, 2, [1, 2, 3]);
    expect(moved.curves[0]!.points[2]).toEqual([1, 2, 3]);
    expect(moved.curves[0]!.points[1]).toBe(points[1]);
    const deleted = deletePoint(scene, id, 0);
    expect(deleted.curves[0]!.points).toEqual(points.slice(1));
  });

  it('inserts between the selected point and the next at their midpoint', () => {
    const next = insertAfter(scene, id, 1);
    const [a, b] = [points[1]!, points[2]!];
    expect(next.curves[0]!.points[2]).toEqual([
      (a[0] + b[0]) / 2,
      (a[1] + b[1]) / 2,
      (a[2] + b[2]) / 2,
    ]);
    expect(next.curves[0]!.points).toHaveLength(points.length + 1);
  });

  it('inserts after the last point of a closed curve between it and the first', () => {
    const closed = setClosed(scene, id, true);
    const next = insertAfter(closed, id, points.length - 1);
    const [a, b] = [points[points.length - 1]!, points[0]!];
    expect(next.curves[0]!.points[points.length]).toEqual([
      (a[0] + b[0]) / 2,
      (a[1] + b[1]) / 2,
      (a[2] + b[2]) / 2,
    ]);
  });

  it('extends an open curve past its last point along the last edge', () => {
    const next = insertAfter(scene, id, points.length - 1);
    const [a, b] = [points[points.length - 2]!, points[points.length - 1]!];
    expect(next.curves[0]!.points[points.length]).toEqual([
      b[0] + (b[0] - a[0]) / 2,
      b[1] + (b[1] - a[1]) / 2,
      b[2] + (b[2] - a[2]) / 2,
    ]);
  });

  it('returns the same scene for an edit that does not apply', () => {
    expect(movePoint(scene, id, 99, [0, 0, 0])).toBe(scene);
    expect(movePoint(scene, 'no-such-curve', 0, [0, 0, 0])).toBe(scene);
    expect(movePoint(scene, id, 0, points[0]!)).toBe(scene);
    expect(deletePoint(scene, id, -1)).toBe(scene);
    expect(insertAfter(scene, id, points.length)).toBe(scene);
    expect(setClosed(scene, id, false)).toBe(scene);
  });

  it('removes a curve together with the objects on it, keeping the scene valid', () => {
    const removed = removeCurve(scene, id);
    expect(removed.curves).toEqual([]);
    expect(removed.objects).toEqual([]);
    expect(validateScene(removed).ok).toBe(true);
    expect(removeCurve(scene, 'no-such-curve')).toBe(scene);
  });

  it('keeps one tangent per point on a Hermite curve with explicit tangents', () => {
    const hermite: Scene = {
      ...scene,
      curves: [
        { ...scene.curves[0]!, type: 'hermite', tangents: points.map(() => [1, 0, 0] as const) },
      ],
    };
    expect(insertAfter(hermite, id, 0).curves[0]!.tangents).toHaveLength(points.length + 1);
    expect(deletePoint(hermite, id, 0).curves[0]!.tangents).toHaveLength(points.length - 1);
    // Derived tangents (an empty list) stay derived.
    expect(insertAfter(scene, id, 0).curves[0]!.tangents).toEqual([]);
  });

  it('switches every curve family and back, each recognised by variantOf', () => {
    for (const { value } of CURVE_VARIANTS) {
      const switched = setCurveVariant(scene, id, value);
      expect(variantOf(switched.curves[0]!)).toBe(value);
      expect(validateScene(switched).ok).toBe(true);
    }
  });

  it('keeps a scene valid under any sequence of edits (property)', () => {
    const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
    const point = fc.tuple(coordinate, coordinate, coordinate);
    const edit = fc.oneof(
      point.map((p) => (s: Scene) => appendPoint(s, id, p)),
      fc.tuple(fc.nat(12), point).map(
        ([i, p]) =>
          (s: Scene) =>
            movePoint(s, id, i, p),
      ),
      fc.nat(12).map((i) => (s: Scene) => insertAfter(s, id, i)),
      fc.nat(12).map((i) => (s: Scene) => deletePoint(s, id, i)),
      fc.boolean().map((c) => (s: Scene) => setClosed(s, id, c)),
      fc.constantFrom(...CURVE_VARIANTS).map((v) => (s: Scene) => setCurveVariant(s, id, v.value)),
    );
    fc.assert(
      fc.property(fc.array(edit, { maxLength: 20 }), (edits) => {
        const result = edits.reduce((s, e) => e(s), scene);
        expect(validateScene(result).ok).toBe(true);
      }),
      { numRuns: 200 },
    );
  });
});
