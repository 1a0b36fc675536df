/**
 * `npm run bench`: runs every benchmark suite in turn. A suite is a module in bench/ that exports
 * a `BenchmarkSuite` (any export whose name ends in `Suite`); it prints its own table and writes
 * its results under bench/results/. Suites are found by listing the folder, so adding one is
 * adding a file. `npm run bench -- frames arclength` runs only the suites whose file names (or
 * suite names) contain one of the words given.
 */
import { readdirSync } from 'node:fs';
import { dirname } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import type { BenchmarkSuite } from './suite';

const here = dirname(fileURLToPath(import.meta.url));
const helpers = new Set(['run.ts', 'suite.ts', 'timing.ts']);
const wanted = process.argv.slice(2).map((word) => word.toLowerCase());

const isSuite = (value: unknown): value is BenchmarkSuite =>
  typeof value === 'object' &&
  value !== null &&
  typeof (value as BenchmarkSuite).name === 'string' &&
  typeof (value as BenchmarkSuite).run === 'function';

const suites: BenchmarkSuite[] = [];
for (const file of readdirSync(here).sort()) {
  if (!file.endsWith('.ts') || file.endsWith('.d.ts') || helpers.has(file)) continue;
  const module = (await import(pathToFileURL(`${here}/${file}`).href)) as Record<string, unknown>;
  for (const [name, value] of Object.entries(module)) {
    if (!name.endsWith('Suite') || !isSuite(value)) continue;
    const words = `${file} ${value.name}`.toLowerCase();
    if (wanted.length === 0 || wanted.some((word) => words.includes(word))) suites.push(value);
  }
}

for (const suite of suites) {
  const start = performance.now();
  console.log(`\n## ${suite.name}\n`);
  await suite.run();
  console.log(`\n(${suite.name}: ${((performance.now() - start) / 1000).toFixed(1)} s)`);
}
