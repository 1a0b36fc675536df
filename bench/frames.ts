/**
 * Frames benchmark: Frenet, the rotation method and the rotation-minimizing frame by double
 * reflection against three.js `Curve.computeFrenetFrames` (a rotation method on finite-difference
 * tangents at arc-length steps) on the same helix, in one run.
 *
 * Per method and step count: the end-angle error (angle between the last frame's normal and the
 * exact one: the helix's closed-form rotation-minimizing frame from the same first normal for the
 * transported methods, its closed-form Frenet frame for Frenet), the orthonormality drift (largest
 * `orthonormalityError` over all frames), and the time per 1,000 frames (µs, median of
 * interleaved trials against three.js at the same step count). Ours includes sampling the curve
 * (u(s) from the prebuilt arc-length parametrization, exact P, P′, P″); three's includes its
 * tangents (getTangentAt on its cached arc-length table). Writes bench/results/frames.json.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Curve as ThreeCurve, Vector3 } from 'three';
import { createArcLengthParametrization } from '../src/core/arc-length/parametrization';
import { createHelix, type HelixCurve } from '../src/core/curves/helix';
import { doubleReflectionFrames } from '../src/core/frames/double-reflection';
import { orthonormalityError, signedAngleAbout, type Frame } from '../src/core/frames/frame';
import { frenetFrames } from '../src/core/frames/frenet';
import { helixFrenetFrame, helixRotationMinimizingFrame } from '../src/core/frames/helix-frame';
import { rotationMethodFrames } from '../src/core/frames/rotation-method';
import { samplePath, samplePositionsAndTangents } from '../src/core/frames/samples';
import { cross, dot, length, type Vec3 } from '../src/core/vector';
import type { BenchmarkSuite } from './suite';
import { compare, sink } from './timing';

export interface FramesRow {
  readonly method: string;
  readonly curve: string;
  readonly steps: number;
  /** What endAngleError is measured against. */
  readonly reference: 'exact rotation-minimizing frame' | 'exact Frenet frame';
  readonly endAngleError: number;
  readonly orthonormalityDrift: number;
  readonly microsPerThousandFrames: number;
  readonly threeMicrosPerThousandFrames: number;
}

/** The same helix for three.js: exact points, three's own tangents and arc-length table. */
class ThreeHelix extends ThreeCurve<Vector3> {
  constructor(private readonly helix: HelixCurve) {
    super();
  }
  override getPoint(t: number, target = new Vector3()): Vector3 {
    const p = this.helix.point(t);
    return target.set(p[0], p[1], p[2]);
  }
}

const HELIX = createHelix(1, 0.5, 2);
const CURVE_NAME = 'helix r = 1, c = 0.5, 2 turns';
const STEPS = [16, 64, 256, 1000];
const TRIALS = 15;

const angle = (a: Vec3, b: Vec3): number => Math.atan2(length(cross(a, b)), dot(a, b));

interface Method {
  readonly name: string;
  readonly reference: FramesRow['reference'];
  frames(steps: number): Frame[];
}

const path = createArcLengthParametrization(HELIX);

const methods: readonly Method[] = [
  {
    name: 'Frenet (lecture)',
    reference: 'exact Frenet frame',
    frames: (steps) => frenetFrames(samplePath(path, steps), path.length).frames.slice(),
  },
  {
    name: 'rotation method (exact tangents)',
    reference: 'exact rotation-minimizing frame',
    frames: (steps) => rotationMethodFrames(samplePositionsAndTangents(path, steps).tangents),
  },
  {
    name: 'double reflection',
    reference: 'exact rotation-minimizing frame',
    frames: (steps) => {
      const samples = samplePositionsAndTangents(path, steps);
      return doubleReflectionFrames(samples.positions, samples.tangents);
    },
  },
];

/** The exact end frame for a transported frame that started with `firstNormal` at u = 0. */
function exactEnd(reference: FramesRow['reference'], firstNormal: Vec3): Frame {
  if (reference === 'exact Frenet frame') return helixFrenetFrame(HELIX, 1);
  const start = helixFrenetFrame(HELIX, 0);
  const roll = signedAngleAbout(start.tangent, start.normal, firstNormal);
  return helixRotationMinimizingFrame(HELIX, 1, roll);
}

function threeFrames(curve: ThreeHelix, steps: number): Frame[] {
  const f = curve.computeFrenetFrames(steps, false);
  const v = (x: Vector3): Vec3 => [x.x, x.y, x.z];
  return f.tangents.map((t, i) => ({
    tangent: v(t),
    normal: v(f.normals[i] as Vector3),
    binormal: v(f.binormals[i] as Vector3),
  }));
}

function measure(): FramesRow[] {
  const three = new ThreeHelix(HELIX);
  three.getLengths(); // build three's cached arc-length table once, as ours is prebuilt
  const rows: FramesRow[] = [];
  for (const steps of STEPS) {
    const threeRun = (count: number): void => {
      let sum = 0;
      for (let k = 0; k < count; k++)
        sum += three.computeFrenetFrames(steps, false).normals[steps]!.x;
      sink.value += sum;
    };
    const count = Math.max(1, Math.round(4000 / steps));
    const perThousand = 1000 / (steps + 1);
    let threeMicros = 0;
    for (const method of methods) {
      const frames = method.frames(steps);
      const end = frames[steps] as Frame;
      const timing = compare(
        (n) => {
          let sum = 0;
          for (let k = 0; k < n; k++) sum += method.frames(steps)[steps]!.normal[0];
          sink.value += sum;
        },
        threeRun,
        count,
        TRIALS,
      );
      threeMicros = timing.theirs * perThousand;
      rows.push({
        method: method.name,
        curve: CURVE_NAME,
        steps,
        reference: method.reference,
        endAngleError: angle(
          end.normal,
          exactEnd(method.reference, (frames[0] as Frame).normal).normal,
        ),
        orthonormalityDrift: Math.max(...frames.map(orthonormalityError)),
        microsPerThousandFrames: timing.ours * perThousand,
        threeMicrosPerThousandFrames: threeMicros,
      });
    }
    const frames = threeFrames(three, steps);
    rows.push({
      method: 'three.js computeFrenetFrames',
      curve: CURVE_NAME,
      steps,
      reference: 'exact rotation-minimizing frame',
      endAngleError: angle(
        (frames[steps] as Frame).normal,
        exactEnd('exact rotation-minimizing frame', (frames[0] as Frame).normal).normal,
      ),
      orthonormalityDrift: Math.max(...frames.map(orthonormalityError)),
      microsPerThousandFrames: threeMicros,
      threeMicrosPerThousandFrames: threeMicros,
    });
  }
  return rows;
}

const format = (x: number): string =>
  x === 0 ? '0' : x < 1e-3 || x >= 1e5 ? x.toExponential(2) : x.toPrecision(3);

function printTable(rows: readonly FramesRow[]): void {
  const header = [
    'steps',
    'method',
    'end angle err (rad)',
    'orthonormality',
    'µs/1000 frames',
    '×three',
  ];
  const lines = rows.map((r) => [
    String(r.steps),
    r.method,
    format(r.endAngleError),
    format(r.orthonormalityDrift),
    format(r.microsPerThousandFrames),
    format(r.microsPerThousandFrames / r.threeMicrosPerThousandFrames),
  ]);
  const all = [header, ...lines];
  const widths = header.map((_, c) => Math.max(...all.map((line) => (line[c] as string).length)));
  const show = (line: readonly string[]) =>
    console.log(line.map((cell, c) => cell.padEnd(widths[c] as number)).join('  '));
  show(header);
  show(widths.map((w) => '-'.repeat(w)));
  lines.forEach(show);
}

export const framesSuite: BenchmarkSuite = {
  name: 'frames: Frenet, rotation method, double reflection vs three.js computeFrenetFrames',
  run() {
    const rows = measure();
    printTable(rows);
    const pick = (method: string, steps: number) =>
      rows.find((r) => r.method === method && r.steps === steps) as FramesRow;
    const reflection1000 = pick('double reflection', 1000);
    const reflection64 = pick('double reflection', 64);
    const three64 = pick('three.js computeFrenetFrames', 64);
    const speedRatio =
      reflection1000.microsPerThousandFrames / reflection1000.threeMicrosPerThousandFrames;
    const accuracyRatio = three64.endAngleError / reflection64.endAngleError;
    console.log(
      `\nTargets: double reflection at 1,000 samples ×three.js time ${format(speedRatio)} ` +
        `(target ≤ 1.0: ${speedRatio <= 1 ? 'met' : 'NOT met'}); end-angle error at 64 steps ` +
        `${format(accuracyRatio)}× smaller than three.js (target ≥ 100: ${accuracyRatio >= 100 ? 'met' : 'NOT met'})`,
    );
    const out = join(dirname(fileURLToPath(import.meta.url)), 'results', 'frames.json');
    mkdirSync(dirname(out), { recursive: true });
    writeFileSync(out, `${JSON.stringify(rows, null, 2)}\n`);
    console.log(`wrote ${out}`);
  },
};
