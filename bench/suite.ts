/** One benchmark module run by `npm run bench` (bench/run.ts). */
export interface BenchmarkSuite {
  readonly name: string;
  run(): Promise<void> | void;
}
