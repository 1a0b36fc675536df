import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { compileScript } from '../../../src/sim/script';
import { twoObjectScene } from './fixtures';

const examples = [...readFileSync('docs/script.md', 'utf8').matchAll(/```\n([\s\S]*?)```/g)]
  .map((m) => m[1]!)
  .filter((block) => !block.startsWith('Script'));

describe('docs/script.md', () => {
  it('has examples', () => expect(examples.length).toBeGreaterThanOrEqual(3));

  it.each(examples.map((source, i) => [i, source] as const))(
    'example %i compiles without errors',
    (_, source) => {
      const result = compileScript(source, twoObjectScene());
      expect(result.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
      expect(result.ok).toBe(true);
    },
  );
});
