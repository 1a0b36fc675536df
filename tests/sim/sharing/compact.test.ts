import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { compact, deepEqual, expand, VERSION_1_TEMPLATE } from '../../../src/sim/sharing/compact';
import {
  createCurveSpec,
  createObject,
  createScene,
  defaultScene,
} from '../../../src/sim/default-scene';
import { sceneArbitrary } from '../scene-arbitrary';

describe('compact / expand', () => {
  it('leaves out every default field of the default scene', () => {
    const out = compact(defaultScene(), VERSION_1_TEMPLATE) as Record<string, unknown>;
    expect(Object.keys(out).sort()).toEqual(['curves', 'notes', 'objects', 'title', 'version']);
    const curve = (out['curves'] as Record<string, unknown>[])[0]!;
    expect(Object.keys(curve).sort()).toEqual(['id', 'name', 'points']);
  });

  it('keeps the changed part of a nested object only', () => {
    const scene = defaultScene();
    const changed = { ...scene, view: { ...scene.view, grid: false } };
    const out = compact(changed, VERSION_1_TEMPLATE) as Record<string, unknown>;
    expect(out['view']).toEqual({ grid: false });
    expect(expand(out, VERSION_1_TEMPLATE)).toEqual(changed);
  });

  it('the version 1 template equals the current defaults (so default scenes stay short)', () => {
    // If a default changes, links stay correct (the template is frozen), only longer: this
    // test says so, and the fix is a new version with its own template.
    const scene = createScene({ curves: [createCurveSpec()], objects: [createObject('curve-1')] });
    const out = compact(scene, VERSION_1_TEMPLATE) as Record<string, unknown>;
    expect(Object.keys(out).sort()).toEqual(['curves', 'objects', 'title', 'version']);
  });

  it('expand(compact(x)) deep-equals x for random valid scenes', () => {
    fc.assert(
      fc.property(sceneArbitrary, (scene) => {
        expect(expand(compact(scene, VERSION_1_TEMPLATE), VERSION_1_TEMPLATE)).toEqual(scene);
      }),
      { numRuns: 200, seed: 11 },
    );
  });

  it('tells −0 from 0, so a −0 field is kept and restored', () => {
    expect(deepEqual(-0, 0)).toBe(false);
    expect(deepEqual([1, { a: [2] }], [1, { a: [2] }])).toBe(true);
    expect(deepEqual({ a: 1 }, { a: 1, b: undefined })).toBe(false);
  });

  it('passes values of the wrong type through for the schema to report', () => {
    expect(expand(5, VERSION_1_TEMPLATE)).toBe(5);
    const out = expand({ version: 1, curves: 'none', view: [] }, VERSION_1_TEMPLATE) as Record<
      string,
      unknown
    >;
    expect(out['curves']).toBe('none');
    expect(out['view']).toEqual([]);
  });
});
