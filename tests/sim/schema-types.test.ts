// Compile-time proof that the schema and the Scene type describe the same value: each is
// assignable to the other (checked by `tsc`; the run-time assertion only keeps vitest happy).
import { describe, expect, expectTypeOf, it } from 'vitest';
import type { Scene } from '../../src/sim/scene';
import type { SceneSchemaOutput } from '../../src/sim/schema';

describe('schema types', () => {
  it('the schema output is assignable to Scene and Scene to the schema output', () => {
    expectTypeOf<SceneSchemaOutput>().toExtend<Scene>();
    expectTypeOf<Scene>().toExtend<SceneSchemaOutput>();
    const fromSchema = (value: SceneSchemaOutput): Scene => value;
    const toSchema = (value: Scene): SceneSchemaOutput => value;
    expect(typeof fromSchema).toBe('function');
    expect(typeof toSchema).toBe('function');
  });
});
