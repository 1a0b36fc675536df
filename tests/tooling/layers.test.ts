// The layer rule, checked on the source text as well as by ESLint and tsconfig.core.json:
// core (math) -> sim (scene model, edits, derived drawable data) -> scene (three.js) and ui (DOM),
// which are siblings that never import each other -> app (wiring). src/core imports neither
// three.js nor the DOM; src/sim and src/ui import no three.js; src/ui does no math of its own.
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

/** The source without its comments, so prose ("a window. …") is not read as code. */
const codeOf = (path: string): string =>
  readFileSync(path, 'utf8')
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .replace(/(^|[^:'"`\\])\/\/.*$/gm, '$1');

const layerOf = (path: string): string => relative(join(root, 'src'), path).split(/[\\/]/)[0] ?? '';

const threeImports = (file: string): string[] =>
  importsOf(file).filter((s) => s === 'three' || s.startsWith('three/'));

/** Every relative import of a file in `layer` that lands in one of `forbidden`. */
function importsInto(layer: string, forbidden: readonly string[]): string[] {
  return filesUnder(join(root, 'src', layer)).flatMap((file) =>
    importsOf(file)
      .filter((spec) => spec.startsWith('.') && forbidden.includes(layerOf(join(file, '..', spec))))
      .map((spec) => `${relative(root, file)} imports ${spec}`),
  );
}

describe('layers', () => {
  it('src/core imports no three.js and uses no DOM global', () => {
    for (const file of filesUnder(join(root, 'src', 'core'))) {
      expect(threeImports(file), file).toEqual([]);
      expect(/\b(document|window)\s*\./.test(codeOf(file)), `${file} uses the DOM`).toBe(false);
    }
  });

  it('no layer imports from a layer above it', () => {
    const above: Record<string, string[]> = {
      core: ['sim', 'scene', 'ui', 'app'],
      sim: ['scene', 'ui', 'app'],
      scene: ['app'],
      ui: ['app'],
    };
    for (const [layer, forbidden] of Object.entries(above)) {
      expect(importsInto(layer, forbidden)).toEqual([]);
    }
  });

  it('src/ui and src/scene are siblings: neither imports the other', () => {
    expect(importsInto('ui', ['scene'])).toEqual([]);
    expect(importsInto('scene', ['ui'])).toEqual([]);
  });

  it('src/sim and src/ui import no three.js', () => {
    for (const layer of ['sim', 'ui']) {
      for (const file of filesUnder(join(root, 'src', layer))) {
        expect(threeImports(file), relative(root, file)).toEqual([]);
      }
    }
  });

  it('src/ui does no trigonometry, exponentials or logarithms (that math lives in src/core)', () => {
    const math =
      /\bMath\.(sin|cos|tan|asin|acos|atan2?|exp|expm1|log|log1p|log2|hypot|cbrt|pow|sinh|cosh|tanh)\b/;
    for (const file of filesUnder(join(root, 'src', 'ui'))) {
      expect(math.exec(codeOf(file))?.[0] ?? null, relative(root, file)).toBeNull();
    }
  });
});
