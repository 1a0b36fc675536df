import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createCamera } from '../../../src/sim/camera/edits';
import type { Scene } from '../../../src/sim/scene';
import { compileScript } from '../../../src/sim/script';
import { twoObjectScene } from './fixtures';

const examples = [...readFileSync('docs/script.md', 'utf8').matchAll(/```\n([\s\S]*?)```/g)]
  .map((m) => m[1]!)
  .filter((block) => !block.startsWith('Script'));

// The docs' scene: two objects ("Ball", "Arrow"), two curves ("Path", "Loop") and a camera "Main".
const scene: Scene = {
  ...twoObjectScene(),
  cameras: [createCamera('curve-1', { id: 'camera-1', name: 'Main' })],
};

describe('docs/script.md', () => {
  it('has examples', () => expect(examples.length).toBeGreaterThanOrEqual(4));

  it.each(examples.map((source, i) => [i, source] as const))(
    'example %i compiles without errors',
    (_, source) => {
      const result = compileScript(source, scene);
      expect(result.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
      expect(result.ok).toBe(true);
    },
  );
});
