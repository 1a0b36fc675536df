/**
 * A surface as plain data (what a scene and a link store) and the one factory that turns it into
 * a HeightField: a preset with its parameters, or a user's formula (expression.ts). A formula
 * that does not parse gives a typed failure with the message and the character position, so
 * the panel can underline it; nothing throws for text.
 */
import { requireFinite } from '../errors';
import {
  differentiateExpression,
  evaluateExpression,
  parseExpression,
  type ExpressionError,
} from './expression';
import { DEFAULT_BOUNDS, type HeightField, type SurfaceBounds } from './height-field';
import { createPresetSurface, type SurfacePreset } from './presets';

export type SurfaceSpec =
  | ({ readonly kind: 'preset'; readonly bounds?: SurfaceBounds } & SurfacePreset)
  | { readonly kind: 'expression'; readonly text: string; readonly bounds?: SurfaceBounds };

export type SurfaceResult =
  | { readonly ok: true; readonly surface: HeightField }
  | { readonly ok: false; readonly error: ExpressionError };

function checkBounds(bounds: SurfaceBounds): SurfaceBounds {
  const { minX, maxX, minZ, maxZ } = bounds;
  [minX, maxX, minZ, maxZ].forEach((v, i) =>
    requireFinite(v, ['minX', 'maxX', 'minZ', 'maxZ'][i]!),
  );
  if (!(maxX > minX && maxZ > minZ)) {
    throw new RangeError(
      `bounds must have maxX > minX and maxZ > minZ, got ${JSON.stringify(bounds)}`,
    );
  }
  return bounds;
}

export function createSurface(spec: SurfaceSpec): SurfaceResult {
  const bounds = checkBounds(spec.bounds ?? DEFAULT_BOUNDS);
  if (spec.kind === 'preset') return { ok: true, surface: createPresetSurface(spec, bounds) };
  const parsed = parseExpression(spec.text);
  if (!parsed.ok) return { ok: false, error: parsed.error };
  const tree = parsed.tree;
  return {
    ok: true,
    surface: {
      name: spec.text.trim(),
      bounds,
      height: (x, z) => evaluateExpression(tree, x, z),
      gradient: (x, z) => {
        const jet = differentiateExpression(tree, x, z);
        return [jet[1], jet[2]];
      },
      hessian: (x, z) => {
        const jet = differentiateExpression(tree, x, z);
        return [jet[3], jet[4], jet[5]];
      },
    },
  };
}

/** @internal The surface's height at a picked point, or a RangeError naming it. */
export function heightAt(surface: HeightField, x: number, z: number, name: string): number {
  requireFinite(x, `${name}.x`);
  requireFinite(z, `${name}.z`);
  const y = surface.height(x, z);
  if (!Number.isFinite(y)) {
    throw new RangeError(`the surface has no finite height at ${name} = (${x}, ${z}): got ${y}`);
  }
  return y;
}
