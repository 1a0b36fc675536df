import { describe, expect, it } from 'vitest';
import { decodeScene, encodeScene } from '../../../src/sim/sharing/codec';
import { sampleScenes } from '../../../src/sim/default-scene';
import { evaluateCameras } from '../../../src/sim/camera/evaluate';
import { evaluateScene } from '../../../src/sim/evaluate';
import { frameLabData } from '../../../src/sim/frames/lab';
import { validateScene } from '../../../src/sim/schema';
import type { Scene } from '../../../src/sim/scene';

const sample = (id: string): Scene => sampleScenes.find((s) => s.id === id)!.scene;
const IDS = [
  'frenet-flip',
  'straight-run',
  'two-circles',
  'knot-seam',
  'coaster',
  'arena-camera',
  'coi-modes',
];

describe('frame and camera examples', () => {
  it('every example is in the menu, passes the schema and evaluates without NaN', () => {
    for (const id of IDS) {
      const scene = sample(id);
      expect(validateScene(scene).ok, id).toBe(true);
      for (const frame of [0, 37, 90]) {
        const values = [
          ...evaluateScene(scene, frame).objects.flatMap((o) => [...o.position, ...o.orientation]),
          ...evaluateCameras(scene, frame).flatMap((c) => [...c.position, ...c.orientation]),
        ];
        expect(values.every(Number.isFinite), id).toBe(true);
      }
    }
  });

  it('each link stays short (under 1,200 characters)', async () => {
    for (const id of IDS) expect((await encodeScene(sample(id))).length, id).toBeLessThan(1200);
  });

  it('the S-curve: Frenet flips once, at the inflection (the middle, by symmetry)', () => {
    const data = frameLabData(sample('frenet-flip'))!;
    expect(data.flips.length).toBe(1);
    expect(Math.abs(data.flips[0]!.s - data.length / 2)).toBeLessThan(data.length / 96 + 1e-9);
    expect(data.flips[0]!.angle).toBeGreaterThan(Math.PI / 2);
  });

  it('the straight run: one undefined run, filled by the interpolated fix', () => {
    const data = frameLabData(sample('straight-run'))!;
    expect(data.undefinedRuns.length).toBe(1);
    expect(data.undefinedRuns[0]!.fix).toBe('interpolated');
    expect(Math.abs(data.undefinedRuns[0]!.twist)).toBeGreaterThan(0.3);
  });

  it('two circles: the curvature vector jumps at the joint and turns by ≈ 180°', () => {
    const data = frameLabData(sample('two-circles'))!;
    const turns = data.curvatureJumps.map((j) => j.normalTurn ?? 0);
    expect(Math.max(...turns)).toBeGreaterThan(3);
  });

  it('the knot: a seam angle is reported (closed curve)', () => {
    const data = frameLabData(sample('knot-seam'))!;
    expect(data.seamAngle).not.toBeNull();
    expect(Math.abs(data.seamAngle!)).toBeGreaterThan(0.01);
  });

  it('the coaster banks (nonzero, within its 60° limit)', () => {
    const scene = sample('coaster');
    const banks = [20, 80, 150, 200].map(
      (f) => evaluateScene(scene, f).objects[0]!.framing!.bankDegrees,
    );
    expect(Math.max(...banks.map(Math.abs))).toBeGreaterThan(5);
    expect(Math.max(...banks.map(Math.abs))).toBeLessThanOrEqual(60 + 1e-9);
  });

  it('every example survives encode and decode unchanged', async () => {
    for (const id of IDS) {
      const decoded = await decodeScene(await encodeScene(sample(id)));
      expect(decoded.ok && decoded.scene, id).toEqual(sample(id));
    }
  });
});
