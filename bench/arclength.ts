/**
 * Arc length benchmark: Motion Lab's arc-length parametrization against three.js
 * `getPointAt` / `getUtoTmapping` (default 200 divisions) on the same curves, in one run, with
 * the other methods of the lecture as rivals.
 *
 * Per curve and method: max error in u against a high-accuracy reference (adaptive Gauss with a
 * 10-point rule to 1e-15, then bisection to adjacent doubles), relative error of the length, build
 * time (µs, median over interleaved trials), and point-at-arc-length queries per second. three's
 * u error is measured the way it is used: getUtoTmapping(f) against the reference u at s = f·L.
 * Writes bench/results/arclength.json.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  CatmullRomCurve3,
  CubicBezierCurve3,
  QuadraticBezierCurve3,
  Vector3,
  type Curve as ThreeCurve,
} from 'three';
import {
  adaptiveForwardDifferenceTable,
  adaptiveGaussArcLength,
  createArcLengthParametrization,
  forwardDifferenceTable,
  parameterFromTable,
  safeguardedNewtonParameter,
  totalEvaluations,
  type ArcLengthTable,
  type TableInterpolation,
} from '../src/core/arc-length';
import { createCubicBezier, createQuadraticBezier } from '../src/core/curves/bezier';
import { createCatmullRom } from '../src/core/curves/catmull-rom';
import type { Curve } from '../src/core/curves/curve';
import type { ArcLength, Parameter } from '../src/core/units';
import type { Vec3 } from '../src/core/vector';
import type { BenchmarkSuite } from './suite';
import { compare, randomFractions, sink } from './timing';

interface BenchmarkCurve {
  readonly name: string;
  readonly curve: Curve;
  readonly three: ThreeCurve<Vector3>;
}

const vector = (p: Vec3): Vector3 => new Vector3(p[0], p[1], p[2]);

function cubic(name: string, p: readonly [Vec3, Vec3, Vec3, Vec3]): BenchmarkCurve {
  return {
    name,
    curve: createCubicBezier(...p),
    three: new CubicBezierCurve3(vector(p[0]), vector(p[1]), vector(p[2]), vector(p[3])),
  };
}

const CATMULL_ROM_POINTS: readonly Vec3[] = [
  [0, 0, 0],
  [1, 0.6, 0],
  [2, 0.2, 0.4],
  [3, 0.8, 0],
  [4, 0, 0],
  [3.1, 0.7, 0], // the sharp turn: back almost the way it came
  [4.5, 1.6, 0.3],
  [5.5, 1.2, 0.6],
];

export const BENCHMARK_CURVES: readonly BenchmarkCurve[] = [
  cubic('gentle cubic', [
    [0, 0, 0],
    [1, 2, 0],
    [3, 2, 1],
    [4, 0, 0],
  ]),
  cubic('cusp cubic (u = 1/2)', [
    [0, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [1, 0, 0],
  ]),
  cubic('cusp cubic (u = 1/3)', [
    [0, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0, -3, 0],
  ]),
  {
    name: 'centripetal Catmull-Rom (8 points, sharp turn)',
    curve: createCatmullRom(CATMULL_ROM_POINTS, { parametrization: 'centripetal' }),
    three: new CatmullRomCurve3(CATMULL_ROM_POINTS.map(vector), false, 'centripetal'),
  },
  {
    name: 'quadratic Bézier',
    curve: createQuadraticBezier([0, 0, 0], [1, 2, 0.5], [3, 0, 0]),
    three: new QuadraticBezierCurve3(vector([0, 0, 0]), vector([1, 2, 0.5]), vector([3, 0, 0])),
  },
];

// ---------------------------------------------------------------------------------------------
// The reference: cumulative lengths on a fine grid by adaptive Gauss to 1e-15, then bisection.

const REFERENCE_GRID = 64;
const referenceOptions = { tolerance: 1e-15, points: 10 } as const;

export class Reference {
  readonly grid: Float64Array;
  readonly length: number;

  constructor(readonly curve: Curve) {
    this.grid = new Float64Array(REFERENCE_GRID + 1);
    for (let i = 0; i < REFERENCE_GRID; i++) {
      const piece = adaptiveGaussArcLength(
        curve,
        (i / REFERENCE_GRID) as Parameter,
        ((i + 1) / REFERENCE_GRID) as Parameter,
        referenceOptions,
      ).value;
      this.grid[i + 1] = (this.grid[i] as number) + piece;
    }
    this.length = this.grid[REFERENCE_GRID] as number;
  }

  parameterAt(s: number): number {
    const grid = this.grid;
    let cell = 0;
    while (cell < REFERENCE_GRID - 1 && (grid[cell + 1] as number) < s) cell++;
    let lo = cell / REFERENCE_GRID;
    let hi = (cell + 1) / REFERENCE_GRID;
    let arcLo = grid[cell] as number;
    for (;;) {
      const middle = 0.5 * (lo + hi);
      if (!(middle > lo && middle < hi)) break;
      const arcMiddle =
        arcLo +
        adaptiveGaussArcLength(this.curve, lo as Parameter, middle as Parameter, referenceOptions)
          .value;
      if (arcMiddle < s) {
        lo = middle;
        arcLo = arcMiddle;
      } else {
        hi = middle;
      }
    }
    return 0.5 * (lo + hi);
  }
}

// ---------------------------------------------------------------------------------------------

export interface ArcLengthRow {
  readonly curve: string;
  readonly method: string;
  readonly maxUError: number;
  readonly lengthRelError: number;
  readonly buildMicros: number;
  readonly buildEvaluations: number;
  readonly queriesPerSecond: number;
  readonly threeQueriesPerSecond: number;
  readonly threeBuildMicros: number;
  readonly threeMaxUError: number;
  readonly threeLengthRelError: number;
  /** ours / three's, from the same interleaved trials (< 1 is faster to build). */
  readonly buildRatio: number;
  /** ours / three's queries per second (> 1 is faster). */
  readonly queryRatio: number;
}

/** A method under test: build once, then answer u(s) and P(u(s)). */
interface Method {
  readonly name: string;
  /** Build on the curve; returns the length and a query. */
  build(curve: Curve): {
    length: number;
    evaluations: number;
    parameterAt(s: number): number;
    pointAt(s: number): Vec3;
  };
  /** The build alone, as timed (returns the length, so the work cannot be dropped). */
  buildOnly(curve: Curve): number;
  /** Fewer timed queries for slow methods. */
  readonly queryCount: number;
}

const parametrizationMethod: Method = {
  name: 'Motion Lab parametrization',
  queryCount: 100_000,
  buildOnly: (curve) => createArcLengthParametrization(curve).length,
  build(curve) {
    const p = createArcLengthParametrization(curve);
    return {
      length: p.length,
      evaluations: totalEvaluations(p.evaluations),
      parameterAt: (s) => p.parameterAtArcLength(s as ArcLength),
      pointAt: (s) => p.pointAtArcLength(s as ArcLength),
    };
  },
};

function tableMethod(
  name: string,
  make: (curve: Curve) => ArcLengthTable,
  evaluationsOf: (curve: Curve) => number,
  interpolation: TableInterpolation,
): Method {
  return {
    name,
    queryCount: 50_000,
    buildOnly: (curve) => {
      const lengths = make(curve).lengths;
      return lengths[lengths.length - 1] as number;
    },
    build(curve) {
      const table = make(curve);
      return {
        length: table.lengths[table.lengths.length - 1] as number,
        evaluations: evaluationsOf(curve),
        parameterAt: (s) => parameterFromTable(table, s as ArcLength, interpolation).value,
        pointAt: (s) => curve.point(parameterFromTable(table, s as ArcLength, interpolation).value),
      };
    },
  };
}

const forwardDifferences = (interpolation: TableInterpolation): Method =>
  tableMethod(
    `forward differences, 200 intervals, ${interpolation}`,
    (curve) => forwardDifferenceTable(curve, 200).value,
    () => 201,
    interpolation,
  );

const adaptiveForwardDifferences: Method = (() => {
  const options = { tolerance: 1e-9 };
  return tableMethod(
    'adaptive forward differences (1e-9), cubic',
    (curve) => adaptiveForwardDifferenceTable(curve, options).value,
    (curve) => totalEvaluations(adaptiveForwardDifferenceTable(curve, options).evaluations),
    'cubic',
  );
})();

const gaussNewtonMethod: Method = {
  name: 'adaptive Gauss + safeguarded Newton per query',
  queryCount: 1_000,
  buildOnly: (curve) => adaptiveGaussArcLength(curve, 0 as Parameter, 1 as Parameter).value,
  build(curve) {
    const length = adaptiveGaussArcLength(curve, 0 as Parameter, 1 as Parameter);
    const parameterAt = (s: number): number => {
      const result = safeguardedNewtonParameter(curve, s as ArcLength);
      return result.ok ? result.value : NaN;
    };
    return {
      length: length.value,
      evaluations: totalEvaluations(length.evaluations),
      parameterAt,
      pointAt: (s) => curve.point(parameterAt(s)),
    };
  },
};

const METHODS: readonly Method[] = [
  parametrizationMethod,
  forwardDifferences('linear'),
  forwardDifferences('cubic'),
  adaptiveForwardDifferences,
  gaussNewtonMethod,
];

/**
 * Every build and query on every curve, untimed, before anything is measured: the JIT then
 * has seen all the curve types (so no curve is timed on code that a later one deoptimizes) and
 * every side is measured at its steady state, three.js's included.
 */
function warmUp(): void {
  const target = new Vector3();
  const fractions = randomFractions(2_000, 99);
  for (let round = 0; round < 3; round++) {
    for (const { curve, three } of BENCHMARK_CURVES) {
      for (const method of METHODS) {
        const builds = method === gaussNewtonMethod ? 20 : 300;
        for (let k = 0; k < builds; k++) sink.value += method.buildOnly(curve);
        const built = method.build(curve);
        const queries = Math.min(method.queryCount, fractions.length);
        for (let k = 0; k < queries; k++) {
          sink.value += built.pointAt((fractions[k] as number) * built.length)[0];
        }
      }
      for (let k = 0; k < 300; k++) three.updateArcLengths();
      for (let k = 0; k < fractions.length; k++) {
        sink.value += three.getPointAt(fractions[k] as number, target).x;
      }
    }
  }
}

const ERROR_SAMPLES = 400;
const TRIALS = 21;

function measureCurve(entry: BenchmarkCurve): ArcLengthRow[] {
  const { curve, three } = entry;
  const reference = new Reference(curve);
  const L = reference.length;
  // Error samples: deterministic random fractions plus both ends.
  const fractions = [0, 1, ...randomFractions(ERROR_SAMPLES - 2, 777)];
  const referenceU = fractions.map((f) => reference.parameterAt(f * L));

  // three.js at its default (arcLengthDivisions = 200).
  three.updateArcLengths();
  const threeLength = three.getLength();
  let threeMaxUError = 0;
  fractions.forEach((f, i) => {
    threeMaxUError = Math.max(
      threeMaxUError,
      // distance 0 (falsy) makes three use the fraction f, as getPointAt does
      Math.abs(three.getUtoTmapping(f, 0) - (referenceU[i] as number)),
    );
  });
  const threeBuild = (count: number) => {
    for (let k = 0; k < count; k++) three.updateArcLengths();
    sink.value += three.getLength();
  };
  const target = new Vector3();
  const queryFractions = randomFractions(100_000, 4242);
  const threeQuery = (count: number) => {
    let sum = 0;
    for (let k = 0; k < count; k++) {
      three.getPointAt(queryFractions[k % queryFractions.length] as number, target);
      sum += target.x;
    }
    sink.value += sum;
  };

  const rows: ArcLengthRow[] = [];
  for (const method of METHODS) {
    const built = method.build(curve);
    let maxUError = 0;
    fractions.forEach((f, i) => {
      maxUError = Math.max(
        maxUError,
        Math.abs(built.parameterAt(f * L) - (referenceU[i] as number)),
      );
    });
    const buildCount = method === gaussNewtonMethod ? 20 : 200;
    const build = compare(
      (count) => {
        let sum = 0;
        for (let k = 0; k < count; k++) sum += method.buildOnly(curve);
        sink.value += sum;
      },
      threeBuild,
      buildCount,
      TRIALS,
    );
    const queryS = queryFractions.map((f) => f * built.length);
    const queries = compare(
      (count) => {
        let sum = 0;
        for (let k = 0; k < count; k++)
          sum += built.pointAt(queryS[k % queryS.length] as number)[0];
        sink.value += sum;
      },
      threeQuery,
      method.queryCount,
      TRIALS,
    );
    rows.push({
      curve: entry.name,
      method: method.name,
      maxUError,
      lengthRelError: Math.abs(built.length - L) / L,
      buildMicros: build.ours,
      buildEvaluations: built.evaluations,
      queriesPerSecond: 1e6 / queries.ours,
      threeQueriesPerSecond: 1e6 / queries.theirs,
      threeBuildMicros: build.theirs,
      threeMaxUError,
      threeLengthRelError: Math.abs(threeLength - L) / L,
      buildRatio: build.ratio,
      queryRatio: 1 / queries.ratio,
    });
  }
  return rows;
}

const format = (x: number): string =>
  x === 0 ? '0' : x < 1e-3 || x >= 1e5 ? x.toExponential(1) : x.toPrecision(3);

function printTable(rows: readonly ArcLengthRow[]): void {
  const header = [
    'curve',
    'method',
    'max u err',
    'len rel err',
    'build µs',
    'evals',
    'build ×three',
    'Mq/s',
    'q ×three',
  ];
  const lines = rows.map((r) => [
    r.curve,
    r.method,
    format(r.maxUError),
    format(r.lengthRelError),
    format(r.buildMicros),
    String(r.buildEvaluations),
    format(r.buildRatio),
    format(r.queriesPerSecond / 1e6),
    format(r.queryRatio),
  ]);
  const threeLines = [...new Set(rows.map((r) => r.curve))].map((name) => {
    const r = rows.find(
      (row) => row.curve === name && row.method === parametrizationMethod.name,
    ) as ArcLengthRow;
    return [
      name,
      'three.js getPointAt (200 divisions)',
      format(r.threeMaxUError),
      format(r.threeLengthRelError),
      format(r.threeBuildMicros),
      '201',
      '1',
      format(r.threeQueriesPerSecond / 1e6),
      '1',
    ];
  });
  const all = [header, ...threeLines, ...lines];
  const widths = header.map((_, c) => Math.max(...all.map((line) => (line[c] as string).length)));
  const show = (line: readonly string[]) =>
    console.log(line.map((cell, c) => cell.padEnd(widths[c] as number)).join('  '));
  show(header);
  show(widths.map((w) => '-'.repeat(w)));
  threeLines.forEach(show);
  show(widths.map((w) => '-'.repeat(w)));
  lines.forEach(show);
}

export const arcLengthSuite: BenchmarkSuite = {
  name: 'arc length: Motion Lab vs three.js',
  run() {
    warmUp();
    const rows = BENCHMARK_CURVES.flatMap(measureCurve);
    printTable(rows);
    const ours = rows.filter((r) => r.method === parametrizationMethod.name);
    console.log(
      `\nMotion Lab parametrization: worst max u error ${format(Math.max(...ours.map((r) => r.maxUError)))}, ` +
        `worst length error ${format(Math.max(...ours.map((r) => r.lengthRelError)))}, ` +
        `build ×three.js ${format(Math.min(...ours.map((r) => r.buildRatio)))}–${format(Math.max(...ours.map((r) => r.buildRatio)))} (< 1 is faster), ` +
        `queries ×three.js ${format(Math.min(...ours.map((r) => r.queryRatio)))}–${format(Math.max(...ours.map((r) => r.queryRatio)))} (> 1 is faster)`,
    );
    const out = join(dirname(fileURLToPath(import.meta.url)), 'results', 'arclength.json');
    mkdirSync(dirname(out), { recursive: true });
    writeFileSync(out, `${JSON.stringify(rows, null, 2)}\n`);
    console.log(`wrote ${out}`);
  },
};
