// The layer rule, checked on the source text as well as by ESLint and tsconfig.core.json:
// src/core imports neither three.js nor the DOM, and no layer imports from one above it.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = join(import.meta.dirname, '..', '..');

function filesUnder(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? filesUnder(path) : path.endsWith('.ts') ? [path] : [];
  });
}

const importsOf = (path: string): string[] =>
  [...readFileSync(path, 'utf8').matchAll(/(?:from|import)\s*\(?\s*['"]([^'"]+)['"]/g)].map(
    (m) => m[1] ?? '',
  );

const layerOf = (path: string): string => relative(join(root, 'src'), path).split(/[\\/]/)[0] ?? '';

describe('layers', () => {
  it('src/core imports no three.js and uses no DOM global', () => {
    for (const file of filesUnder(join(root, 'src', 'core'))) {
      const text = readFileSync(file, 'utf8');
      expect(
        importsOf(file).filter((s) => s === 'three' || s.startsWith('three/')),
        file,
      ).toEqual([]);
      expect(/\b(document|window)\s*\./.test(text), `${file} uses the DOM`).toBe(false);
    }
  });

  it('no layer imports from a layer above it', () => {
    const above: Record<string, string[]> = {
      core: ['sim', 'scene', 'ui', 'app'],
      sim: ['scene', 'ui', 'app'],
      scene: ['ui', 'app'],
    };
    for (const [layer, forbidden] of Object.entries(above)) {
      for (const file of filesUnder(join(root, 'src', layer))) {
        for (const spec of importsOf(file).filter((s) => s.startsWith('.'))) {
          const target = layerOf(join(file, '..', spec));
          expect(forbidden.includes(target), `${relative(root, file)} imports ${spec}`).toBe(false);
        }
      }
    }
  });
});
