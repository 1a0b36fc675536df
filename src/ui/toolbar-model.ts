/**
 * The toolbar's view model: what its controls show for a scene and a selection, and the Scene
 * edit each control makes (plain TypeScript, no DOM; tests/ui/toolbar-model.test.ts). The DOM
 * part (toolbar.ts) only builds the controls and calls these.
 */
import type { CurveSpec, Scene } from '../sim/scene';
import { canBeSingleBezier, singleBezierMessage, SCENE_LIMITS } from '../sim/limits';
import { activeCurveId, setCurveVariant, variantOf, type CurveVariant } from '../sim/curves/edits';
import type { Selection } from './editor-state';

export interface ToolbarView {
  /** No curve to edit: the curve controls are disabled. */
  readonly hasCurve: boolean;
  readonly variant: CurveVariant | null;
  readonly closed: boolean;
  readonly tension: number;
  readonly tensionText: string;
  readonly order: number;
  readonly clamped: boolean;
  readonly showTension: boolean;
  readonly showBspline: boolean;
  readonly workPlane: Scene['view']['workPlane'];
  readonly hasPoint: boolean;
  /** The B-spline order's limits (SCENE_LIMITS.orderMin … orderMax). */
  readonly orderMin: number;
  readonly orderMax: number;
}

export function activeCurve(scene: Scene, selection: Selection): CurveSpec | null {
  const id = activeCurveId(scene, selection.curveId);
  return scene.curves.find((c) => c.id === id) ?? null;
}

export function toolbarView(scene: Scene, selection: Selection): ToolbarView {
  const curve = activeCurve(scene, selection);
  return {
    hasCurve: curve !== null,
    variant: curve === null ? null : variantOf(curve),
    closed: curve?.closed ?? false,
    tension: curve?.catmullRom.tension ?? 0,
    tensionText: curve === null ? '' : curve.catmullRom.tension.toFixed(2),
    order: curve?.bspline.order ?? SCENE_LIMITS.orderMin,
    clamped: curve?.bspline.clamped ?? false,
    showTension: curve?.type === 'catmull-rom',
    showBspline: curve?.type === 'bspline',
    workPlane: scene.view.workPlane,
    hasPoint: selection.pointIndex !== null,
    orderMin: SCENE_LIMITS.orderMin,
    orderMax: SCENE_LIMITS.orderMax,
  };
}

/** What choosing a curve family does: an edit, or a refusal with what to do instead. */
export type VariantChoice =
  | { readonly kind: 'edit'; readonly scene: Scene }
  | { readonly kind: 'none' }
  | {
      readonly kind: 'refused';
      /** Names the cap (SCENE_LIMITS.singleBezierPoints) and the degree the curve would have. */
      readonly message: string;
      /** The family offered instead (a button), and the scene it gives. */
      readonly offer: { readonly label: string; readonly scene: Scene };
    };

/**
 * Switching to one Bézier curve above the cap (limits.ts: 41 points, degree 40) would freeze the
 * tab (issue 13, item 1): refused with a message naming the cap, piecewise cubic offered.
 */
export function chooseVariant(
  scene: Scene,
  selection: Selection,
  variant: CurveVariant,
): VariantChoice {
  const curve = activeCurve(scene, selection);
  if (curve === null) return { kind: 'none' };
  if (variant === 'bezier-single' && !canBeSingleBezier(curve)) {
    return {
      kind: 'refused',
      message: singleBezierMessage(curve.points.length),
      offer: {
        label: 'Use piecewise cubic Bézier',
        scene: setCurveVariant(scene, curve.id, 'bezier-piecewise-cubic'),
      },
    };
  }
  return { kind: 'edit', scene: setCurveVariant(scene, curve.id, variant) };
}
