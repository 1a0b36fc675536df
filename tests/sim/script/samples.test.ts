import { describe, expect, it } from 'vitest';
import { sampleScenes } from '../../../src/sim/default-scene';
import { compileScript } from '../../../src/sim/script';
import { KEYFRAME_LIMITS } from '../../../src/sim/inbetween/limits';
import { MAX_SCRIPT_LENGTH } from '../../../src/sim/script';

describe('the script lesson scenes', () => {
  for (const id of ['bouncing-ball-script', 'lecture-ease-script']) {
    it(`${id}: its script compiles to the scene it ships with`, () => {
      const sample = sampleScenes.find((s) => s.id === id)!;
      const source = sample.scene.script!.source;
      const result = compileScript(source, sample.scene);
      expect(result.diagnostics).toEqual([]);
      if (!result.ok) throw new Error('must compile');
      expect(result.scene.objects).toEqual(sample.scene.objects);
      expect(result.scene.timeline.frames).toBe(sample.scene.timeline.frames);
    });
  }

  it('the schema’s script cap is the parser’s', () => {
    expect(KEYFRAME_LIMITS.scriptCharacters).toBe(MAX_SCRIPT_LENGTH);
  });
});
