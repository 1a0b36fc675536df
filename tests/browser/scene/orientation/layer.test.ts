// The orientation layer in a real WebGL renderer: ghosts interpolated by lerp, nlerp and slerp,
// body-axis traces on the unit sphere and the rotation-vector picture of S³, read back from the
// three.js objects the layer draws.
import { afterEach, describe, expect, it } from 'vitest';
import {
  Color,
  Line,
  PerspectiveCamera,
  Quaternion as ThreeQuaternion,
  Scene as ThreeScene,
  Vector3,
  WebGLRenderer,
  type Group,
} from 'three';
import { createCurveSpec, createObject, createScene } from '../../../../src/sim/default-scene';
import type { OrientationSpec, Quaternion, Scene } from '../../../../src/sim/scene';
import {
  createOrientationLayer,
  type OrientationLayer,
} from '../../../../src/scene/orientation/layer';

const FRAMES = 120;
const ANGLE = (170 * Math.PI) / 180;
const Q170: Quaternion = [Math.cos(ANGLE / 2), 0, Math.sin(ANGLE / 2), 0];
const IDENTITY: Quaternion = [1, 0, 0, 0];
const context = { selectedObjectId: null, selectedCurveId: null };

function sceneWith(orientation: Partial<OrientationSpec>): Scene {
  const curve = createCurveSpec({
    points: [
      [-2, 0, 0],
      [0, 0, 1],
      [2, 0, 0],
    ],
  });
  const object = createObject(curve.id, {
    orientation: {
      mode: 'keys',
      method: 'slerp',
      longPath: false,
      ghosts: true,
      keys: [
        { frame: 0, q: IDENTITY },
        { frame: FRAMES, q: Q170 },
      ],
      ...orientation,
    },
  });
  return createScene({
    curves: [curve],
    objects: [object],
    timeline: { frames: FRAMES, fps: 30, loop: false, frame: 0 },
  });
}

/** Signed angle of a ghost about +Y (the keys' axis), radians, from its world quaternion. */
function angleAboutY(group: Group): number {
  const q = group.quaternion;
  // Rotations about Y only: q = [cos(α/2), 0, sin(α/2), 0].
  expect(Math.abs(q.x)).toBeLessThan(1e-12);
  expect(Math.abs(q.z)).toBeLessThan(1e-12);
  return 2 * Math.atan2(q.y, q.w);
}

let layer: OrientationLayer | null = null;
afterEach(() => {
  layer?.dispose();
  layer = null;
});

describe('orientation ghosts', () => {
  it('two keys 170° apart: the slerp ghost turns at constant speed, lerp and nlerp do not', () => {
    layer = createOrientationLayer();
    const scene = sceneWith({});
    const angles = { lerp: [] as number[], nlerp: [] as number[], slerp: [] as number[] };
    const frames = [0, 15, 30, 45, 60, 75, 90, 105, 120];
    for (const f of frames) {
      layer.update(scene, f, context);
      for (const method of ['lerp', 'nlerp', 'slerp'] as const)
        angles[method].push(angleAboutY(layer.ghost(method)!));
    }
    // slerp: the angle is 170° · f / 120 (the same increment every 15 frames).
    frames.forEach((f, i) => expect(angles.slerp[i]).toBeCloseTo((ANGLE * f) / FRAMES, 10));
    // nlerp (and lerp, which has the same direction) follows the chord: its angle is
    // 2·atan2(u·sin(θ/2), 1 − u + u·cos(θ/2)), slow at the ends and fast in the middle.
    frames.forEach((f, i) => {
      const u = f / FRAMES;
      const chord = 2 * Math.atan2(u * Math.sin(ANGLE / 2), 1 - u + u * Math.cos(ANGLE / 2));
      expect(angles.nlerp[i]).toBeCloseTo(chord, 10);
      expect(angles.lerp[i]).toBeCloseTo(chord, 10);
    });
    const steps = angles.nlerp.slice(1).map((a, i) => a - angles.nlerp[i]!);
    // For 170° the middle step is 1.61 times the first (16.0° against 25.8° per 15 frames).
    expect(Math.max(...steps) / Math.min(...steps)).toBeGreaterThan(1.6);
    // The middle agrees for all three (symmetry), the quarter does not.
    expect(angles.nlerp[4]).toBeCloseTo(ANGLE / 2, 10);
    // At a quarter of the way: nlerp 35.8°, slerp 42.5°.
    expect(angles.slerp[2]! - angles.nlerp[2]!).toBeCloseTo((6.73 * Math.PI) / 180, 3);
  });

  it('the lerp ghost shrinks by |q|² mid-way, where lerp leaves the unit sphere', () => {
    layer = createOrientationLayer();
    const scene = sceneWith({});
    layer.update(scene, 0, context);
    const full = layer.ghost('lerp')!.scale.x;
    expect(layer.ghost('slerp')!.scale.x).toBeCloseTo(full, 12);
    layer.update(scene, 60, context);
    // |lerp(q₁, q₂, ½)|² = (1 + cos(θ/2)) / 2 for two keys θ apart.
    const expected = (1 + Math.cos(ANGLE / 2)) / 2;
    expect(layer.ghost('lerp')!.scale.x / full).toBeCloseTo(expected, 10);
    expect(layer.ghost('nlerp')!.scale.x).toBeCloseTo(full, 12);
  });

  it('the long path turns the other way round, 190° instead of 170°', () => {
    layer = createOrientationLayer();
    const short = sceneWith({});
    const long = sceneWith({ longPath: true });
    layer.update(short, 30, context);
    const shortAngle = angleAboutY(layer.ghost('slerp')!);
    layer.update(long, 30, context);
    const longAngle = angleAboutY(layer.ghost('slerp')!);
    expect(shortAngle).toBeCloseTo(ANGLE / 4, 10);
    expect(longAngle).toBeCloseTo(-(2 * Math.PI - ANGLE) / 4, 10);
    // Both end at the same orientation.
    layer.update(long, FRAMES, context);
    const end = layer.ghost('slerp')!.quaternion;
    const target = new ThreeQuaternion(Q170[1], Q170[2], Q170[3], Q170[0]);
    expect(Math.abs(end.dot(target))).toBeCloseTo(1, 12);
  });

  it('ghosts sit one above the other, apart from the object, and hide when toggled off', () => {
    layer = createOrientationLayer();
    layer.update(sceneWith({}), 40, context);
    const heights = (['lerp', 'nlerp', 'slerp'] as const).map((m) => layer!.ghost(m)!.position.y);
    expect(heights[0]).toBeGreaterThan(0);
    expect(heights[1]! - heights[0]!).toBeCloseTo(heights[0]!, 12);
    expect(heights[2]! - heights[1]!).toBeCloseTo(heights[0]!, 12);
    layer.update(sceneWith({ ghosts: false }), 40, context);
    expect(layer.object.getObjectByName('orientation-ghosts')!.visible).toBe(false);
    layer.update(sceneWith({ mode: 'tangent', ghosts: false }), 40, context);
    expect(layer.object.visible).toBe(false);
  });
});

describe('orientation pictures', () => {
  const vertices = (line: Line): Vector3[] => {
    const position = line.geometry.getAttribute('position');
    return Array.from({ length: position.count }, (_, i) =>
      new Vector3().fromBufferAttribute(position, i),
    );
  };

  it('the axis tips trace circles about Y on the unit sphere; the y axis stays put', () => {
    layer = createOrientationLayer();
    layer.update(sceneWith({}), 0, context);
    const [x, y, z] = ['x', 'y', 'z'].map(
      (axis) => layer!.object.getObjectByName(`orientation-trace-${axis}`) as Line,
    );
    const xs = vertices(x!);
    expect(xs.length).toBe(FRAMES + 1);
    for (const p of xs) {
      expect(p.length()).toBeCloseTo(1, 6);
      expect(p.y).toBeCloseTo(0, 6);
    }
    // The x tip ends at R_y(170°)·x̂ = (cos 170°, 0, −sin 170°).
    expect(xs.at(-1)!.x).toBeCloseTo(Math.cos(ANGLE), 6);
    expect(xs.at(-1)!.z).toBeCloseTo(-Math.sin(ANGLE), 6);
    for (const p of vertices(y!)) expect(p.distanceTo(new Vector3(0, 1, 0))).toBeLessThan(1e-6);
    expect(vertices(z!).length).toBe(FRAMES + 1);
  });

  it('S³ as rotation vectors: slerp is the segment to 170°·ŷ, the long path goes to −190°·ŷ', () => {
    layer = createOrientationLayer();
    layer.update(sceneWith({}), 0, context);
    const path = () =>
      vertices(layer!.object.getObjectByName('orientation-s3-path') as Line).map((p) =>
        p.toArray(),
      );
    const short = path();
    short.forEach(([px, py, pz], i) => {
      expect(px).toBeCloseTo(0, 6);
      expect(pz).toBeCloseTo(0, 6);
      expect(py).toBeCloseTo((ANGLE * i) / FRAMES, 5);
    });
    layer.update(sceneWith({ longPath: true }), 0, context);
    const long = path();
    expect(long.at(-1)![1]).toBeCloseTo(-(2 * Math.PI - ANGLE), 5);
    // Beyond the sphere of 180° rotations (radius π): the other sheet of the double cover.
    expect(Math.abs(long.at(-1)![1]!)).toBeGreaterThan(Math.PI);
  });

  it('beside squad, the slerp chain through the same keys is drawn faint; beside slerp it is not', () => {
    layer = createOrientationLayer();
    const middle: Quaternion = [Math.SQRT1_2, Math.SQRT1_2, 0, 0];
    const keys = [
      { frame: 0, q: IDENTITY },
      { frame: 60, q: middle },
      { frame: FRAMES, q: Q170 },
    ];
    layer.update(sceneWith({ method: 'squad', keys }), 0, context);
    const chain = layer.object.getObjectByName('orientation-trace-chain-z') as Line;
    const squad = layer.object.getObjectByName('orientation-trace-z') as Line;
    expect(chain.visible).toBe(true);
    expect(layer.object.getObjectByName('orientation-s3-chain')!.visible).toBe(true);
    // Both pass through the middle key's z tip, R_x(90°)·ẑ = −ŷ, at frame 60.
    expect(vertices(chain)[60]!.distanceTo(new Vector3(0, -1, 0))).toBeLessThan(1e-6);
    expect(vertices(squad)[60]!.distanceTo(new Vector3(0, -1, 0))).toBeLessThan(1e-6);
    // Between keys they differ: the chain runs on great circles, squad bends smoothly.
    expect(vertices(chain)[45]!.distanceTo(vertices(squad)[45]!)).toBeGreaterThan(1e-3);
    layer.update(sceneWith({ method: 'slerp', keys }), 0, context);
    expect(chain.visible).toBe(false);
  });

  it('draws: ghosts, sphere and ball put pixels on the canvas', () => {
    layer = createOrientationLayer();
    const canvas = document.createElement('canvas');
    canvas.width = 320;
    canvas.height = 200;
    document.body.append(canvas);
    const renderer = new WebGLRenderer({ canvas, preserveDrawingBuffer: true });
    const root = new ThreeScene();
    root.background = new Color(0xffffff);
    root.add(layer.object);
    const camera = new PerspectiveCamera(50, 320 / 200, 0.01, 100);
    camera.position.set(2, 3, 12);
    const target = new Vector3(2, 1, 0);
    camera.lookAt(target);
    layer.update(sceneWith({}), 60, context);
    layer.beforeRender(camera, target);
    renderer.render(root, camera);
    const gl = renderer.getContext();
    const pixels = new Uint8Array(320 * 200 * 4);
    gl.readPixels(0, 0, 320, 200, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let coloured = 0;
    for (let i = 0; i < pixels.length; i += 4)
      if (pixels[i] !== 255 || pixels[i + 1] !== 255 || pixels[i + 2] !== 255) coloured += 1;
    expect(coloured).toBeGreaterThan(500);
    renderer.dispose();
    canvas.remove();
  });
});
