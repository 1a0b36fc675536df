import { describe, expect, it } from 'vitest';
import { defaultScene } from '../../../src/sim/default-scene';
import {
  DEFAULT_SURFACE,
  setSurfaceSpec,
  surfacePathsOf,
  withSurface,
} from '../../../src/sim/surface/edits';
import { surfaceView } from '../../../src/ui/surface/model';

describe('surface view model', () => {
  it('a syntax error is shown with a caret under its position', () => {
    const scene = setSurfaceSpec(withSurface(defaultScene(), DEFAULT_SURFACE), {
      kind: 'expression',
      text: 'x^2 + * z',
    });
    const view = surfaceView(scene);
    expect(view.choice).toBe('expression');
    const lines = view.error!.caret.split('\n');
    expect(lines[0]).toBe('x^2 + * z');
    expect(lines[1]!.indexOf('^')).toBe(view.error!.position);
    expect(view.rows).toBeNull();
  });

  it('rows wait for the paths, then list four lengths with the default three shown', () => {
    const scene = withSurface(defaultScene(), { ...DEFAULT_SURFACE });
    expect(surfaceView(scene).rows).toBeNull();
    surfacePathsOf(scene.surface!);
    const rows = surfaceView(scene).rows!;
    expect(rows.map((r) => r.kind)).toEqual(['planeCut', 'valley', 'greedy', 'geodesic']);
    expect(rows.filter((r) => r.shown).map((r) => r.kind)).toEqual([
      'planeCut',
      'valley',
      'geodesic',
    ]);
    for (const row of rows) expect(Number(row.length)).toBeGreaterThan(4.4);
  });

  it('A and B show their heights on the surface', () => {
    const view = surfaceView(withSurface(defaultScene(), DEFAULT_SURFACE));
    expect(view.heights.a).toBeGreaterThan(0);
    expect(view.heights.a).toBeLessThan(1.2);
  });
});
