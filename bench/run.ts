/**
 * `npm run bench`: runs every benchmark suite in turn. A suite prints its own table and writes
 * its results under bench/results/. Add a suite by appending it to the list.
 */
import { arcLengthSuite } from './arclength';
import { appSuite } from './app';
import type { BenchmarkSuite } from './suite';

const suites: readonly BenchmarkSuite[] = [arcLengthSuite, appSuite];

for (const suite of suites) {
  const start = performance.now();
  console.log(`\n## ${suite.name}\n`);
  await suite.run();
  console.log(`\n(${suite.name}: ${((performance.now() - start) / 1000).toFixed(1)} s)`);
}
