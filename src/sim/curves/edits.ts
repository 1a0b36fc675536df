/**
 * The editor's changes to the curves of a scene, as pure functions Scene → Scene. Each returns a new value
 * (sharing what did not change), so the store can keep it as one undo step and the views can
 * tell by identity what changed. An edit that does not apply (no such curve, index out of range)
 * returns the scene unchanged, which the store ignores.
 */
import { catmullRomTangents } from '../../core/curves/catmull-rom';
import { hermiteTangentsOf } from '../../core/curves/spline';
import type { Vec3 } from '../../core/vector';
import { createCurveSpec, createObject } from '../default-scene';
import { SCENE_LIMITS } from '../schema';
import type { BezierMode, CatmullRomParametrization, CurveSpec, CurveType, Scene } from '../scene';

/** The curve families as the toolbar offers them: a type plus the option that picks a variant. */
export type CurveVariant =
  | 'polyline'
  | 'bezier-single'
  | 'bezier-piecewise-cubic'
  | 'hermite'
  | 'catmull-rom-uniform'
  | 'catmull-rom-centripetal'
  | 'catmull-rom-chordal'
  | 'bspline';

export const CURVE_VARIANTS: readonly { readonly value: CurveVariant; readonly label: string }[] = [
  { value: 'bezier-single', label: 'Bézier (one curve)' },
  { value: 'bezier-piecewise-cubic', label: 'Bézier (piecewise cubic)' },
  { value: 'hermite', label: 'Hermite' },
  { value: 'catmull-rom-uniform', label: 'Catmull-Rom, uniform' },
  { value: 'catmull-rom-centripetal', label: 'Catmull-Rom, centripetal' },
  { value: 'catmull-rom-chordal', label: 'Catmull-Rom, chordal' },
  { value: 'bspline', label: 'B-spline' },
  { value: 'polyline', label: 'Polyline' },
];

export function variantOf(spec: CurveSpec): CurveVariant {
  switch (spec.type) {
    case 'bezier':
      return spec.bezier.mode === 'single' ? 'bezier-single' : 'bezier-piecewise-cubic';
    case 'catmull-rom':
      return `catmull-rom-${spec.catmullRom.parametrization}`;
    default:
      return spec.type;
  }
}

export function withVariant(spec: CurveSpec, variant: CurveVariant): CurveSpec {
  if (variantOf(spec) === variant) return spec;
  if (variant === 'bezier-single' || variant === 'bezier-piecewise-cubic') {
    const mode: BezierMode = variant === 'bezier-single' ? 'single' : 'piecewise-cubic';
    return { ...spec, type: 'bezier', bezier: { mode } };
  }
  if (variant.startsWith('catmull-rom-')) {
    const parametrization = variant.slice('catmull-rom-'.length) as CatmullRomParametrization;
    return { ...spec, type: 'catmull-rom', catmullRom: { ...spec.catmullRom, parametrization } };
  }
  return { ...spec, type: variant as CurveType };
}

export function updateCurve(
  scene: Scene,
  curveId: string,
  change: (curve: CurveSpec) => CurveSpec,
): Scene {
  const index = scene.curves.findIndex((c) => c.id === curveId);
  if (index < 0) return scene;
  const current = scene.curves[index]!;
  const next = change(current);
  if (next === current) return scene;
  const curves = scene.curves.slice();
  curves[index] = next;
  return { ...scene, curves };
}

/**
 * A Hermite curve with explicit tangents keeps one tangent per point: a new point gets the
 * Catmull-Rom tangent τ(Pᵢ₊₁ − Pᵢ₋₁) of its new neighbours (the one it would have been derived
 * with), so inserting does not kink the curve. A partial list (from a link) is completed first,
 * so every tangent stays with its point; derived tangents (an empty list) stay derived.
 */
function tangentsWithInserted(spec: CurveSpec, index: number, points: readonly Vec3[]): Vec3[] {
  if (spec.tangents.length === 0) return [];
  const tangents = hermiteTangentsOf(spec).slice();
  const derived = catmullRomTangents(points, spec.closed, spec.catmullRom.tension);
  tangents.splice(index, 0, derived[index]!);
  return tangents;
}

/** Inserts `point` so that it becomes point number `index` of the curve. */
export function insertPoint(scene: Scene, curveId: string, index: number, point: Vec3): Scene {
  return updateCurve(scene, curveId, (curve) => {
    if (index < 0 || index > curve.points.length) return curve;
    const points = curve.points.slice();
    points.splice(index, 0, point);
    return { ...curve, points, tangents: tangentsWithInserted(curve, index, points) };
  });
}

export const appendPoint = (scene: Scene, curveId: string, point: Vec3): Scene => {
  const curve = scene.curves.find((c) => c.id === curveId);
  return curve ? insertPoint(scene, curveId, curve.points.length, point) : scene;
};

/**
 * Inserts a point between point `index` and the next one, at their midpoint (after the last
 * point of a closed curve, between it and the first; after the last point of an open curve, a
 * step beyond it in the direction of the last edge).
 */
export function insertAfter(scene: Scene, curveId: string, index: number): Scene {
  const curve = scene.curves.find((c) => c.id === curveId);
  if (!curve || index < 0 || index >= curve.points.length) return scene;
  const a = curve.points[index]!;
  const isLast = index === curve.points.length - 1;
  let point: Vec3;
  if (!isLast || curve.closed) {
    const b = curve.points[(index + 1) % curve.points.length]!;
    point = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];
  } else if (curve.points.length >= 2) {
    const previous = curve.points[index - 1]!;
    point = [
      a[0] + (a[0] - previous[0]) / 2,
      a[1] + (a[1] - previous[1]) / 2,
      a[2] + (a[2] - previous[2]) / 2,
    ];
  } else {
    point = [a[0] + 1, a[1], a[2]];
  }
  return insertPoint(scene, curveId, index + 1, point);
}

export function movePoint(scene: Scene, curveId: string, index: number, point: Vec3): Scene {
  return updateCurve(scene, curveId, (curve) => {
    const current = curve.points[index];
    if (current === undefined) return curve;
    if (current[0] === point[0] && current[1] === point[1] && current[2] === point[2]) return curve;
    const points = curve.points.slice();
    points[index] = point;
    return { ...curve, points };
  });
}

export function deletePoint(scene: Scene, curveId: string, index: number): Scene {
  return updateCurve(scene, curveId, (curve) => {
    if (index < 0 || index >= curve.points.length) return curve;
    const points = curve.points.filter((_, i) => i !== index);
    // Tangent i belongs to point i: it leaves with its point (a partial list stays partial).
    const tangents =
      index < curve.tangents.length ? curve.tangents.filter((_, i) => i !== index) : curve.tangents;
    return { ...curve, points, tangents };
  });
}

const sameVec3 = (a: Vec3, b: Vec3): boolean => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];

/**
 * The curve's tangents written into its spec: a Hermite curve whose tangents are derived (an
 * empty or partial list) gets the tangents it is drawn with now (core `hermiteTangentsOf`), so
 * it looks exactly the same but each tangent can then be edited without the others moving.
 * Unchanged for another family, for a curve without points, or when every tangent is given.
 */
export function materializeTangents(scene: Scene, curveId: string): Scene {
  return updateCurve(scene, curveId, (curve) =>
    curve.type !== 'hermite' ||
    curve.points.length === 0 ||
    curve.tangents.length === curve.points.length
      ? curve
      : { ...curve, tangents: hermiteTangentsOf(curve) },
  );
}

/**
 * Sets the tangent of point `index` of a Hermite curve (dP/du at the point, in the segments' own
 * parameter; its Bézier control point is P + T/3). Derived tangents are materialized first, so
 * only this one changes. Unchanged for another family, an index out of range, or the same value.
 */
export function setTangent(scene: Scene, curveId: string, index: number, tangent: Vec3): Scene {
  const curve = scene.curves.find((c) => c.id === curveId);
  if (curve === undefined || curve.type !== 'hermite') return scene;
  if (!Number.isInteger(index) || index < 0 || index >= curve.points.length) return scene;
  if (sameVec3(hermiteTangentsOf(curve)[index]!, tangent)) return scene;
  return updateCurve(materializeTangents(scene, curveId), curveId, (materialized) => {
    const tangents = materialized.tangents.slice();
    tangents[index] = tangent;
    return { ...materialized, tangents };
  });
}

/** Back to derived tangents (Catmull-Rom-style: an empty list); unchanged if already derived. */
export const deriveTangents = (scene: Scene, curveId: string): Scene =>
  updateCurve(scene, curveId, (curve) =>
    curve.tangents.length === 0 ? curve : { ...curve, tangents: [] },
  );

export const setCurveVariant = (scene: Scene, curveId: string, variant: CurveVariant): Scene =>
  updateCurve(scene, curveId, (curve) => withVariant(curve, variant));

export const setClosed = (scene: Scene, curveId: string, closed: boolean): Scene =>
  updateCurve(scene, curveId, (curve) => (curve.closed === closed ? curve : { ...curve, closed }));

export const setTension = (scene: Scene, curveId: string, tension: number): Scene =>
  updateCurve(scene, curveId, (curve) =>
    curve.catmullRom.tension === tension
      ? curve
      : { ...curve, catmullRom: { ...curve.catmullRom, tension } },
  );

export const setBsplineOrder = (scene: Scene, curveId: string, order: number): Scene =>
  updateCurve(scene, curveId, (curve) =>
    curve.bspline.order === order ? curve : { ...curve, bspline: { ...curve.bspline, order } },
  );

export const setBsplineClamped = (scene: Scene, curveId: string, clamped: boolean): Scene =>
  updateCurve(scene, curveId, (curve) =>
    curve.bspline.clamped === clamped
      ? curve
      : { ...curve, bspline: { ...curve.bspline, clamped } },
  );

/** Removes a curve and the objects that ride it (an object needs its curve to be valid). */
export function removeCurve(scene: Scene, curveId: string): Scene {
  if (!scene.curves.some((c) => c.id === curveId)) return scene;
  return {
    ...scene,
    curves: scene.curves.filter((c) => c.id !== curveId),
    objects: scene.objects.filter((o) => o.curveId !== curveId),
  };
}

/** The curve the toolbar and the editor act on: the selected one, else the first. */
export function activeCurveId(scene: Scene, selectedCurveId: string | null): string | null {
  if (selectedCurveId !== null && scene.curves.some((c) => c.id === selectedCurveId)) {
    return selectedCurveId;
  }
  return scene.curves[0]?.id ?? null;
}

/** Adds a point to the active curve, creating a curve (and an object to ride it) if none exists. */
export function addPoint(
  scene: Scene,
  selectedCurveId: string | null,
  point: Vec3,
): { scene: Scene; curveId: string; index: number } | null {
  const curveId = activeCurveId(scene, selectedCurveId);
  if (curveId === null) {
    const curve = createCurveSpec({ points: [point] }, []);
    const objects = scene.objects.length > 0 ? scene.objects : [createObject(curve.id)];
    return { scene: { ...scene, curves: [curve], objects }, curveId: curve.id, index: 0 };
  }
  const curve = scene.curves.find((c) => c.id === curveId)!;
  if (curve.points.length >= SCENE_LIMITS.pointsPerCurve) return null;
  return { scene: appendPoint(scene, curveId, point), curveId, index: curve.points.length };
}

/**
 * A new empty curve (the default family) with an object of its own to ride it, so what the user
 * draws next is animated at once. Null when the scene already holds the most curves or objects.
 */
export function addCurve(scene: Scene): { scene: Scene; curveId: string } | null {
  if (scene.curves.length >= SCENE_LIMITS.curves) return null;
  const curve = createCurveSpec(
    {},
    scene.curves.map((c) => c.id),
  );
  const objects =
    scene.objects.length < SCENE_LIMITS.objects
      ? [
          ...scene.objects,
          createObject(
            curve.id,
            {},
            scene.objects.map((o) => o.id),
          ),
        ]
      : scene.objects;
  return { scene: { ...scene, curves: [...scene.curves, curve], objects }, curveId: curve.id };
}
