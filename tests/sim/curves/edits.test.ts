// The editor's edits as pure functions of the scene: each returns a new scene (or the same one
// when nothing changes, which the store ignores), and leaves what it does not touch shared.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createScene, defaultScene } from '../../../src/sim/default-scene';
import { SCENE_LIMITS, validateScene } from '../../../src/sim/schema';
import type { Scene } from '../../../src/sim/scene';
import { catmullRomTangents } from '../../../src/core/curves/catmull-rom';
import type { Vec3 } from '../../../src/core/vector';
import { curveOf } from '../../../src/sim/build-curve';
import { decodeScene, encodeScene } from '../../../src/sim/sharing/codec';
import {
  activeCurveId,
  addCurve,
  addPoint,
  appendPoint,
  CURVE_VARIANTS,
  deletePoint,
  deriveTangents,
  materializeTangents,
  setTangent,
  insertAfter,
  insertPoint,
  movePoint,
  removeCurve,
  setClosed,
  setCurveVariant,
  variantOf,
} from '../../../src/sim/curves/edits';

const scene = defaultScene();
const id = scene.curves[0]!.id;
const points = scene.curves[0]!.points;

describe('scene edits', () => {
  it('the toolbar and the editor act on the selected curve, else the first one', () => {
    const scene = defaultScene();
    expect(activeCurveId(scene, null)).toBe('curve-1');
    expect(activeCurveId(scene, 'curve-9')).toBe('curve-1');
    expect(activeCurveId({ ...scene, curves: [] }, null)).toBeNull();
  });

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

/** The default scene's curve as a Hermite curve with derived tangents (an empty list). */
const hermiteScene = (closed = false): Scene => ({
  ...scene,
  curves: [{ ...scene.curves[0]!, type: 'hermite', tangents: [], closed }],
});

/** Largest distance between two curves' points at 401 equal steps of u. */
function curveDistance(a: Scene, b: Scene): number {
  const ca = curveOf(a.curves[0]!);
  const cb = curveOf(b.curves[0]!);
  let largest = 0;
  for (let i = 0; i <= 400; i += 1) {
    const p = ca.point(i / 400);
    const q = cb.point(i / 400);
    largest = Math.max(largest, Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
  }
  return largest;
}

describe('Hermite tangent edits', () => {
  it('materializes derived tangents as the Catmull-Rom tangents, drawing the same curve', () => {
    for (const closed of [false, true]) {
      const derived = hermiteScene(closed);
      const materialized = materializeTangents(derived, id);
      const spec = derived.curves[0]!;
      expect(materialized.curves[0]!.tangents).toEqual(
        catmullRomTangents(spec.points, closed, spec.catmullRom.tension),
      );
      expect(curveDistance(derived, materialized)).toBe(0);
      // Already materialized, or not a Hermite curve: nothing to do.
      expect(materializeTangents(materialized, id)).toBe(materialized);
      expect(materializeTangents(scene, id)).toBe(scene);
    }
  });

  it('sets one tangent of a derived curve and leaves the others where they were drawn', () => {
    const derived = hermiteScene();
    const drawn = materializeTangents(derived, id).curves[0]!.tangents;
    const edited = setTangent(derived, id, 2, [4, 1, -2]);
    const tangents = edited.curves[0]!.tangents;
    expect(tangents).toHaveLength(points.length);
    tangents.forEach((t, i) => expect(t).toEqual(i === 2 ? [4, 1, -2] : drawn[i]));
    expect(edited.curves[0]!.points).toBe(points);
    expect(edited.objects).toBe(scene.objects);
    expect(validateScene(edited).ok).toBe(true);
    // Only the two segments that meet at point 2 change (u in [1/n, 3/n] of n segments).
    const n = points.length - 1;
    const before = curveOf(derived.curves[0]!);
    const after = curveOf(edited.curves[0]!);
    for (let i = 0; i <= 100; i += 1) {
      const u = i / 100;
      const distance = Math.hypot(
        ...([0, 1, 2] as const).map((k) => before.point(u)[k] - after.point(u)[k]),
      );
      if (u <= 1 / n || u >= 3 / n) expect(distance, `u = ${u}`).toBeLessThan(1e-12);
    }
    expect(curveDistance(derived, edited)).toBeGreaterThan(0.05);
    // Its end is the Hermite end condition: P'(u) = n T at point 2 (u = 2/n, m = n segments).
    const velocity = after.firstDerivative(2 / n);
    expect(velocity.map((c) => c / n)).toEqual([4, 1, -2].map((c) => expect.closeTo(c, 12)));
  });

  it('refuses a tangent edit that does not apply, returning the same scene', () => {
    const derived = hermiteScene();
    const drawn = materializeTangents(derived, id).curves[0]!.tangents;
    expect(setTangent(derived, id, 1, drawn[1]!)).toBe(derived);
    expect(setTangent(derived, id, points.length, [1, 0, 0])).toBe(derived);
    expect(setTangent(derived, id, -1, [1, 0, 0])).toBe(derived);
    expect(setTangent(derived, 'no-such-curve', 0, [1, 0, 0])).toBe(derived);
    // Tangents are Hermite data: the default Catmull-Rom curve has none to set.
    expect(setTangent(scene, id, 0, [1, 0, 0])).toBe(scene);
  });

  it('derives the tangents again: an empty list and the Catmull-Rom curve back', () => {
    const derived = hermiteScene();
    const edited = setTangent(derived, id, 0, [0, 5, 0]);
    const reset = deriveTangents(edited, id);
    expect(reset.curves[0]!.tangents).toEqual([]);
    expect(curveDistance(derived, reset)).toBe(0);
    expect(deriveTangents(reset, id)).toBe(reset);
  });

  it('keeps each explicit tangent with its point when points are inserted and deleted', () => {
    const edited = setTangent(hermiteScene(), id, 1, [2, 2, 2]);
    const tangents = edited.curves[0]!.tangents;
    const inserted = insertAfter(edited, id, 1).curves[0]!;
    expect(inserted.tangents).toHaveLength(points.length + 1);
    expect(inserted.tangents[1]).toEqual([2, 2, 2]);
    expect(inserted.tangents.slice(3)).toEqual(tangents.slice(2));
    // The new point gets the tangent Catmull-Rom would derive there: τ(P₃ − P₁).
    const tension = inserted.catmullRom.tension;
    const expected = ([0, 1, 2] as const).map(
      (k) => tension * (inserted.points[3]![k] - inserted.points[1]![k]),
    );
    expect(inserted.tangents[2]).toEqual(expected.map((c) => expect.closeTo(c, 14)));
    const deleted = deletePoint(edited, id, 0).curves[0]!;
    expect(deleted.tangents).toEqual(tangents.slice(1));
    expect(deleted.tangents[0]).toEqual([2, 2, 2]);
  });

  it('keeps a partial tangent list (from a link) aligned with its points on delete and insert', () => {
    const partial: Scene = {
      ...scene,
      curves: [{ ...scene.curves[0]!, type: 'hermite', tangents: [[1, 0, 0] as Vec3, [0, 1, 0]] }],
    };
    expect(deletePoint(partial, id, 0).curves[0]!.tangents).toEqual([[0, 1, 0]]);
    expect(deletePoint(partial, id, 3).curves[0]!.tangents).toEqual([
      [1, 0, 0],
      [0, 1, 0],
    ]);
    const inserted = insertPoint(partial, id, 0, [9, 9, 9]).curves[0]!;
    expect(inserted.tangents).toHaveLength(inserted.points.length);
    expect(inserted.tangents.slice(1, 3)).toEqual([
      [1, 0, 0],
      [0, 1, 0],
    ]);
  });

  it('carries an edited tangent through the link: encode, then decode, gives it back exactly', async () => {
    const edited = setTangent(hermiteScene(), id, 3, [0.1, -2.75, 1 / 3]);
    const decoded = await decodeScene(await encodeScene(edited));
    expect(decoded.ok).toBe(true);
    if (!decoded.ok) return;
    expect(decoded.scene.curves[0]!.tangents).toEqual(edited.curves[0]!.tangents);
    expect(decoded.scene.curves[0]!.tangents[3]).toEqual([0.1, -2.75, 1 / 3]);
    const derived = await decodeScene(await encodeScene(deriveTangents(edited, id)));
    expect(derived.ok && derived.scene.curves[0]!.tangents).toEqual([]);
  });

  it('keeps a Hermite scene valid under any sequence of point and tangent edits (property)', () => {
    const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
    const vector = fc.tuple(coordinate, coordinate, coordinate);
    const edit = fc.oneof(
      fc.tuple(fc.nat(12), vector).map(
        ([i, t]) =>
          (s: Scene) =>
            setTangent(s, id, i, t),
      ),
      fc.nat(12).map((i) => (s: Scene) => insertAfter(s, id, i)),
      fc.nat(12).map((i) => (s: Scene) => deletePoint(s, id, i)),
      vector.map((p) => (s: Scene) => appendPoint(s, id, p)),
      fc.constant((s: Scene) => deriveTangents(s, id)),
      fc.boolean().map((c) => (s: Scene) => setClosed(s, id, c)),
    );
    fc.assert(
      fc.property(fc.array(edit, { maxLength: 20 }), (edits) => {
        const result = edits.reduce((s, e) => e(s), hermiteScene());
        const curve = result.curves[0]!;
        expect(validateScene(result).ok).toBe(true);
        // Explicit tangents are always one per point, or derived (none).
        expect([0, curve.points.length]).toContain(curve.tangents.length);
      }),
      { numRuns: 200 },
    );
  });
});

describe('drawing new points and curves', () => {
  it('adds a point to the active curve, or a first curve with an object to ride it', () => {
    const added = addPoint(scene, null, [9, 0, 9])!;
    expect(added.curveId).toBe(id);
    expect(added.index).toBe(points.length);
    expect(added.scene.curves[0]!.points.at(-1)).toEqual([9, 0, 9]);
    const empty = createScene({ curves: [], objects: [] });
    const first = addPoint(empty, null, [1, 2, 3])!;
    expect(first.index).toBe(0);
    expect(first.scene.curves).toHaveLength(1);
    expect(first.scene.curves[0]!.points).toEqual([[1, 2, 3]]);
    expect(first.scene.objects.map((o) => o.curveId)).toEqual([first.curveId]);
    expect(validateScene(first.scene).ok).toBe(true);
  });

  it('refuses a point beyond the per-curve limit, and a curve beyond the curve limit', () => {
    const full = Array.from({ length: SCENE_LIMITS.pointsPerCurve }, (_, i) => [i, 0, 0] as Vec3);
    const crowded: Scene = {
      ...scene,
      curves: [{ ...scene.curves[0]!, points: full, tangents: [] }],
    };
    expect(addPoint(crowded, id, [0, 1, 0])).toBeNull();
    const many: Scene = {
      ...scene,
      curves: Array.from({ length: SCENE_LIMITS.curves }, (_, i) => ({
        ...scene.curves[0]!,
        id: `curve-${i + 1}`,
      })),
    };
    expect(addCurve(many)).toBeNull();
  });

  it('adds an empty curve with an object of its own, with fresh ids', () => {
    const added = addCurve(scene)!;
    expect(added.scene.curves).toHaveLength(scene.curves.length + 1);
    expect(added.scene.curves.at(-1)!.id).toBe(added.curveId);
    expect(added.scene.curves.at(-1)!.points).toEqual([]);
    expect(added.scene.objects.at(-1)!.curveId).toBe(added.curveId);
    expect(new Set(added.scene.curves.map((c) => c.id)).size).toBe(added.scene.curves.length);
  });
});
