import { describe, expect, it } from 'vitest';
import { bankedFrameAt, createObjectFrames, type Frame } from '../../../src/core/frames';
import { facingRotation } from '../../../src/core/rotation/facing-rotation';
import { rotateVector } from '../../../src/core/rotation/rotate-vector';
import type { Vec3 } from '../../../src/core/vector';
import { parametrizationOf } from '../../../src/sim/build-curve';
import { decodeScene, encodeScene } from '../../../src/sim/sharing/codec';
import {
  createCurveSpec,
  createObject,
  createScene,
  defaultScene,
} from '../../../src/sim/default-scene';
import { evaluateObject, evaluateScene } from '../../../src/sim/evaluate';
import { coreFrameMode, tiltAt } from '../../../src/sim/frames/evaluate';
import { DEFAULT_FRAME_SPEC, setFrameMode, setFrameOptions } from '../../../src/sim/frames/edits';
import type { FrameModeKind, Quaternion, Scene } from '../../../src/sim/scene';
import { validateScene } from '../../../src/sim/schema';

const MODES: readonly FrameModeKind[] = [
  'frenet',
  'rotation-method',
  'rotation-minimizing',
  'up-vector',
  'banked',
  'anticipating',
];

const close = (a: Vec3, b: Vec3, tolerance: number): void => {
  for (let i = 0; i < 3; i++) expect(Math.abs(a[i]! - b[i]!)).toBeLessThan(tolerance);
};

/** The body axes of an orientation: forward +Z, up +Y. */
const axes = (q: Quaternion) => ({
  forward: rotateVector(q, [0, 0, 1]),
  up: rotateVector(q, [0, 1, 0]),
});

/** A bumpy 3D Catmull-Rom: curvature everywhere, with an inflection. */
const bumpy = (): Scene => {
  const curve = createCurveSpec({
    points: [
      [-4, 0, 0],
      [-2, 1, 2],
      [0, 0, 0],
      [2, -1, -2],
      [4, 0.5, 0],
    ],
  });
  return createScene({ curves: [curve], objects: [createObject(curve.id)] });
};

describe('frame modes in the scene', () => {
  it('an old scene (no frame field) faces exactly as before: facingRotation of the tangent', () => {
    const scene = defaultScene();
    for (const frame of [0, 17, 60, 119]) {
      const object = evaluateObject(scene, scene.objects[0]!, frame);
      expect(object.orientation).toEqual(facingRotation(object.tangent));
      expect(object.framing).toBeUndefined();
    }
  });

  it('the up-vector mode with world up equals the original facing to 1e-12 on a planar curve', () => {
    const scene = setFrameMode(defaultScene(), 'object-1', 'up-vector');
    for (const frame of [0, 31, 77, 119]) {
      const object = evaluateObject(scene, scene.objects[0]!, frame);
      const old = facingRotation(object.tangent);
      const a = axes(object.orientation);
      const b = axes(old);
      close(a.forward, b.forward, 1e-12);
      close(a.up, b.up, 1e-12);
    }
  });

  it("each mode gives the core's frame: forward is its tangent and up its normal (1e-12)", () => {
    const base = bumpy();
    const spec = base.curves[0]!;
    for (const mode of MODES) {
      const scene = setFrameMode(base, 'object-1', mode);
      const frameSpec = scene.objects[0]!.frame!;
      const core = createObjectFrames(parametrizationOf(spec), coreFrameMode(frameSpec), {
        steps: 256,
        closed: false,
      });
      for (const frame of [5, 40, 90]) {
        const object = evaluateObject(scene, scene.objects[0]!, frame);
        const expected: Frame = core.frameAt(object.s, { speed: object.speed }).frame;
        const a = axes(object.orientation);
        close(a.forward, expected.tangent, 1e-12);
        close(a.up, expected.normal, 1e-12);
        expect(object.framing?.status).toBeDefined();
      }
    }
  });

  it('the modes differ from each other on a 3D curve (picking a mode changes the rotation)', () => {
    const base = bumpy();
    const ups = MODES.map((mode) => {
      const scene = setFrameMode(base, 'object-1', mode);
      return axes(evaluateObject(scene, scene.objects[0]!, 40).orientation).up;
    });
    const distinct = new Set(ups.map((u) => u.map((x) => x.toFixed(6)).join(',')));
    expect(distinct.size).toBeGreaterThanOrEqual(4);
  });

  it('a constant tilt of 90° turns up onto the binormal side (roll about the tangent)', () => {
    const scene0 = setFrameMode(bumpy(), 'object-1', 'rotation-minimizing');
    const scene90 = setFrameOptions(scene0, 'object-1', { tilt: [{ frame: 0, degrees: 90 }] });
    const a = axes(evaluateObject(scene0, scene0.objects[0]!, 50).orientation);
    const b = axes(evaluateObject(scene90, scene90.objects[0]!, 50).orientation);
    close(a.forward, b.forward, 1e-12);
    const dot = a.up[0] * b.up[0] + a.up[1] * b.up[1] + a.up[2] * b.up[2];
    expect(Math.abs(dot)).toBeLessThan(1e-12);
    expect(evaluateObject(scene90, scene90.objects[0]!, 50).framing?.tiltDegrees).toBe(90);
  });

  it('tilt keys interpolate linearly by frame and hold at the ends', () => {
    const keys = [
      { frame: 10, degrees: 0 },
      { frame: 30, degrees: 40 },
    ];
    expect(tiltAt([], 5)).toBe(0);
    expect(tiltAt(keys, 0)).toBe(0);
    expect(tiltAt(keys, 20)).toBe(20);
    expect(tiltAt(keys, 99)).toBe(40);
  });

  it("banking uses the object's real speed: the core's bankedFrameAt at v = s'(t)·L/T", () => {
    const R = 5;
    const points: Vec3[] = [];
    for (let i = 0; i < 24; i++) {
      const a = (i / 24) * 2 * Math.PI;
      points.push([R * Math.cos(a), 0, R * Math.sin(a)]);
    }
    const curve = createCurveSpec({ points, closed: true });
    let scene = createScene({
      curves: [curve],
      objects: [createObject(curve.id, { speed: { kind: 'sine' } })],
    });
    scene = setFrameMode(scene, 'object-1', 'banked');
    scene = setFrameOptions(scene, 'object-1', { bank: { limitDegrees: 90 } });
    const path = parametrizationOf(curve);
    for (const frame of [10, 60]) {
      const object = evaluateObject(scene, scene.objects[0]!, frame);
      const core = bankedFrameAt(path, object.s, object.speed, {
        limit: Math.PI / 2,
        closed: true,
      });
      expect(object.framing!.bankDegrees).toBeCloseTo((core.angle * 180) / Math.PI, 12);
      // On this near-circle the bank is close to atan(v²/(gR)).
      const level = (Math.atan((object.speed * object.speed) / (9.81 * R)) * 180) / Math.PI;
      expect(Math.abs(Math.abs(object.framing!.bankDegrees) - level)).toBeLessThan(
        0.1 * level + 0.5,
      );
    }
    // The sine ease is slower at frame 10 than at 60: the bank is smaller there.
    const slow = evaluateObject(scene, scene.objects[0]!, 10).framing!.bankDegrees;
    const fast = evaluateObject(scene, scene.objects[0]!, 60).framing!.bankDegrees;
    expect(Math.abs(slow)).toBeLessThan(Math.abs(fast));
  });

  it('the frame mode survives the link (encode, decode) and the schema', async () => {
    let scene = setFrameMode(bumpy(), 'object-1', 'banked');
    scene = setFrameOptions(scene, 'object-1', {
      tilt: [
        { frame: 0, degrees: 10 },
        { frame: 60, degrees: -20 },
      ],
      bank: { scale: 0.5, direction: 'outward', lookAhead: 1.5 },
    });
    expect(validateScene(scene).ok).toBe(true);
    const decoded = await decodeScene(await encodeScene(scene));
    expect(decoded.ok).toBe(true);
    if (!decoded.ok) return;
    expect(decoded.scene.objects[0]!.frame).toEqual(scene.objects[0]!.frame);
    expect(evaluateScene(decoded.scene, 33)).toEqual(evaluateScene(scene, 33));
  });

  it('an old link (no frame field) decodes with no frame field and the original facing', async () => {
    const scene = defaultScene();
    const decoded = await decodeScene(await encodeScene(scene));
    expect(decoded.ok && decoded.scene.objects[0]!.frame).toBeUndefined();
    expect(decoded.ok && decoded.scene.cameras).toBeUndefined();
  });

  it('the schema refuses a zero up vector and names the field', () => {
    const scene = setFrameOptions(setFrameMode(bumpy(), 'object-1', 'up-vector'), 'object-1', {
      up: [0, 0, 0],
    });
    const result = validateScene(scene);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.issues[0].path).toBe('objects[0].frame.up');
  });

  it("'facing' removes the frame field again (the original facing)", () => {
    const framed = setFrameMode(defaultScene(), 'object-1', 'frenet');
    expect(framed.objects[0]!.frame).toEqual({ ...DEFAULT_FRAME_SPEC, mode: 'frenet' });
    const back = setFrameMode(framed, 'object-1', 'facing');
    expect('frame' in back.objects[0]!).toBe(false);
    expect(setFrameMode(back, 'object-1', 'facing')).toBe(back);
  });
});
