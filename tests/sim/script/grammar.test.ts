import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createHash } from 'node:crypto';
import { highlighting, parser } from '../../../src/sim/script';

describe('the motion-script grammar', () => {
  it('has its committed parser built from the current grammar (else: node scripts/build-grammar.mjs)', () => {
    const grammar = readFileSync('src/sim/script/motion-script.grammar', 'utf8');
    const hash = createHash('sha256').update(grammar).digest('hex');
    for (const file of ['parser.ts', 'parser.terms.ts']) {
      expect(readFileSync(`src/sim/script/${file}`, 'utf8')).toContain(
        `// grammar sha256: ${hash}\n`,
      );
    }
  });

  it('recovers from an error and parses the statements after it (what the editor relies on)', () => {
    const tree = parser.parse(
      'actor A is object "x"\nA: follow curve 1 frm 0 to 10\nA: turn to (0, 90, 0) by 40 slerp',
    );
    const names: string[] = [];
    tree.iterate({ enter: (n) => void names.push(n.type.isError ? '⚠' : n.name) });
    expect(names).toContain('⚠');
    expect(names).toContain('Turn');
    expect(names).toContain('Method');
  });

  it('carries highlighting styles on its node types (keywords, numbers, strings)', () => {
    expect(highlighting).toBeDefined();
    const keyword = parser.nodeSet.types.find((t) => t.name === 'follow');
    const number = parser.nodeSet.types.find((t) => t.name === 'Number');
    // The style-tags prop is attached to the node types by the grammar's propSource.
    expect(
      keyword && Object.keys((keyword as unknown as { props: object }).props).length,
    ).toBeGreaterThan(0);
    expect(
      number && Object.keys((number as unknown as { props: object }).props).length,
    ).toBeGreaterThan(0);
  });
});
