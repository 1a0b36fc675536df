import { describe, expect, it } from 'vitest';
import { adaptiveGaussArcLength } from '../../src/core/arc-length/adaptive-gauss';
import type { Curve } from '../../src/core/curves/curve';
import { rotationDifference } from '../../src/core/rotation/quaternion';
import { rotateVector } from '../../src/core/rotation/rotate-vector';
import { easeParabolic } from '../../src/core/speed/ease-parabolic';
import { parameter } from '../../src/core/units';
import { distance, type Vec3 } from '../../src/core/vector';
import { curveOf, distanceTimeOf, parametrizationOf } from '../../src/sim/build-curve';
import {
  createCurveSpec,
  createObject,
  createScene,
  defaultScene,
  sampleScenes,
} from '../../src/sim/default-scene';
import { beadsOfCurve, evaluateObject, evaluateScene, tangentAt } from '../../src/sim/evaluate';
import { orientationAt } from '../../src/sim/orientation/paths';
import type { OrientationSpec, Quaternion, Scene } from '../../src/sim/scene';

const sample = (id: string): Scene => sampleScenes.find((s) => s.id === id)!.scene;
const norm = (q: Quaternion): number => Math.hypot(...q);

/** G(u) by the core's adaptive Gauss (independent of the parametrization's cell table). */
const lengthTo = (curve: Curve, u: number): number =>
  adaptiveGaussArcLength(curve, parameter(0), parameter(u), { tolerance: 1e-15 }).value;

/** u with G(u) = s by bisection on the reference G, to the last bit. */
function referenceParameter(curve: Curve, s: number): number {
  let low = 0;
  let high = 1;
  for (let i = 0; i < 60; i++) {
    const middle = 0.5 * (low + high);
    if (lengthTo(curve, middle) < s) low = middle;
    else high = middle;
  }
  return 0.5 * (low + high);
}

/** The first-page scene, not looping (so the last frame is the end of the motion). */
const once = (scene: Scene): Scene => ({ ...scene, timeline: { ...scene.timeline, loop: false } });

describe('evaluateScene', () => {
  it('puts an object at the curve start at frame 0', () => {
    const scene = defaultScene();
    const state = evaluateScene(scene, 0);
    expect(state.objects).toHaveLength(1);
    expect(state.objects[0]!.position).toEqual(scene.curves[0]!.points[0]);
    expect(state.objects[0]!.u).toBe(0);
    expect(state.objects[0]!.s).toBe(0);
  });

  it('puts a non-looping constant-speed object at the curve end on the last frame', () => {
    const scene = once(defaultScene());
    const end = evaluateScene(scene, scene.timeline.frames).objects[0]!;
    expect(end.position).toEqual(scene.curves[0]!.points.at(-1));
    expect(end.distanceFraction).toBe(1);
    expect(end.s).toBe(parametrizationOf(scene.curves[0]!).length);
    // Past the end it stays there.
    expect(evaluateScene(scene, 500).objects[0]!.position).toEqual(end.position);
  });

  it('moves at constant speed: arc length s = (f / frames) · L, checked by adaptive Gauss', () => {
    const scene = once(defaultScene());
    const spec = scene.curves[0]!;
    const curve = curveOf(spec);
    const length = lengthTo(curve, 1);
    for (const frame of [7, 30, 55.5, 90, 119]) {
      const object = evaluateScene(scene, frame).objects[0]!;
      const expected = (frame / scene.timeline.frames) * length;
      expect(Math.abs(object.s - expected)).toBeLessThan(1e-12 * length);
      // The position is at that arc length along the curve (independent G).
      expect(Math.abs(lengthTo(curve, object.u) - expected)).toBeLessThan(1e-9 * length);
      expect(object.position).toEqual(curve.point(object.u));
      expect(object.speed).toBeCloseTo(length / (scene.timeline.frames / scene.timeline.fps), 12);
    }
  });

  it('follows the parabolic ease of the lecture example', () => {
    const scene = sample('ease');
    const ease = easeParabolic(20 / 60, 35 / 60);
    for (const frame of [0, 10, 20, 27, 35, 50, 60]) {
      const object = evaluateScene(scene, frame).objects[0]!;
      expect(object.distanceFraction).toBe(ease.position(frame / 60));
    }
    expect(evaluateScene(scene, 60).objects[0]!.speed).toBeCloseTo(0, 12);
  });

  it('wraps a looping timeline and clamps a non-looping one', () => {
    const scene = defaultScene();
    expect(evaluateScene(scene, 130)).toEqual(evaluateScene(scene, 10));
    expect(evaluateScene(scene, 130).frame).toBe(10);
    expect(evaluateScene(once(scene), -5).frame).toBe(0);
  });

  it('faces along the path with no roll: +Z goes to the tangent, +X stays horizontal', () => {
    const scene = defaultScene();
    for (const frame of [0, 33, 77]) {
      const object = evaluateScene(scene, frame).objects[0]!;
      expect(norm(object.orientation)).toBeCloseTo(1, 14);
      const forward = rotateVector(object.orientation, [0, 0, 1]);
      forward.forEach((x, i) => expect(x).toBeCloseTo(object.tangent[i]!, 14));
      expect(rotateVector(object.orientation, [1, 0, 0])[1]).toBeCloseTo(0, 14);
    }
  });

  it('interpolates orientation keys by the object method, with lerp, nlerp and slerp ghosts', () => {
    const scene = sample('slerp');
    const keys = scene.objects[0]!.orientation.keys;
    const atStart = evaluateScene(scene, 0).objects[0]!;
    expect(atStart.orientation).toEqual(keys[0]!.q);
    const atEnd = evaluateScene(scene, 120).objects[0]!;
    atEnd.orientation.forEach((x, i) => expect(x).toBeCloseTo(keys[1]!.q[i]!, 15));
    const middle = evaluateScene(scene, 60).objects[0]!;
    expect(middle.ghosts).not.toBeNull();
    const ghosts = middle.ghosts!;
    expect(ghosts.slerp).toEqual(middle.orientation);
    // 170° apart: the lerp chord at the middle is far inside the unit sphere (|q| = cos 42.5°).
    expect(norm(ghosts.lerp)).toBeCloseTo(Math.cos((42.5 * Math.PI) / 180), 12);
    expect(norm(ghosts.nlerp)).toBeCloseTo(1, 14);
    // At the middle of two keys nlerp and slerp agree (symmetry); at a quarter they do not.
    const quarter = evaluateScene(scene, 30).objects[0]!.ghosts!;
    const angle = (q: Quaternion) => 2 * Math.atan2(Math.hypot(q[1], q[2], q[3]), q[0]);
    expect(angle(quarter.slerp)).toBeCloseTo((170 * Math.PI) / 180 / 4, 12);
    expect(Math.abs(angle(quarter.nlerp) - angle(quarter.slerp))).toBeGreaterThan(0.05);
  });

  it('draws a lerp-keyed object with a unit quaternion (the raw chord stays in the ghost)', () => {
    const base = sample('slerp');
    const object = base.objects[0]!;
    const orientation: OrientationSpec = { ...object.orientation, method: 'lerp' };
    const scene = { ...base, objects: [{ ...object, orientation }] };
    const middle = evaluateScene(scene, 60).objects[0]!;
    expect(norm(middle.orientation)).toBeCloseTo(1, 14);
    expect(norm(middle.ghosts!.lerp)).toBeLessThan(0.8);
  });

  it('two equal keys, lerp, the long way round: a unit quaternion where the chord passes through 0', () => {
    const base = sample('slerp');
    const object = base.objects[0]!;
    const key = object.orientation.keys[0]!.q;
    const orientation: OrientationSpec = {
      ...object.orientation,
      mode: 'keys',
      method: 'lerp',
      longPath: true,
      ghosts: true,
      keys: [
        { frame: 0, q: key },
        { frame: 120, q: key },
      ],
    };
    const scene = { ...base, objects: [{ ...object, orientation }] };
    // The long way makes the second key −q: the chord (1 − 2t)·q is [0, 0, 0, 0] at frame 60.
    const middle = evaluateScene(scene, 60).objects[0]!;
    expect(norm(middle.ghosts!.lerp)).toBe(0);
    expect(norm(middle.orientation)).toBeCloseTo(1, 15);
    expect(rotationDifference(middle.orientation, key)).toBeLessThan(1e-15);
    // The object and the orientation views show one rotation there (one fallback, in core).
    expect(middle.orientation).toEqual(orientationAt(orientation, 60, 'lerp')!.rotation);
    for (const frame of [0, 30, 59.999, 60.001, 90, 120]) {
      expect(norm(evaluateScene(scene, frame).objects[0]!.orientation)).toBeCloseTo(1, 15);
    }
  });

  it('falls back to facing along the tangent in keys mode without keys, and has no ghosts', () => {
    const base = defaultScene();
    const object = base.objects[0]!;
    const orientation: OrientationSpec = { ...object.orientation, mode: 'keys', ghosts: true };
    const scene = { ...base, objects: [{ ...object, orientation }] };
    const keyed = evaluateScene(scene, 40).objects[0]!;
    expect(keyed.orientation).toEqual(evaluateScene(base, 40).objects[0]!.orientation);
    expect(keyed.ghosts).toBeNull();
  });

  it('gives a unit tangent at the cusp of the cusp cubic (P′ = 0 there)', () => {
    const spec = sample('cusp').curves[0]!;
    const curve = curveOf(spec);
    expect(Math.hypot(...curve.firstDerivative(0.5))).toBeLessThan(1e-12);
    const tangent = tangentAt(spec, 0.5);
    expect(Math.hypot(...tangent)).toBeCloseTo(1, 14);
    // The limit from the right: the direction of P″(½).
    const second = curve.secondDerivative(0.5);
    tangent.forEach((x, i) => expect(x).toBeCloseTo(second[i]! / Math.hypot(...second), 14));
  });

  it('keeps objects on an empty or missing curve at a defined place', () => {
    const empty = createCurveSpec({ points: [] });
    const scene = createScene({ curves: [empty], objects: [createObject(empty.id)] });
    const object = evaluateScene(scene, 30).objects[0]!;
    expect(object.position).toEqual([0, 0, 0]);
    expect(object.tangent).toEqual([0, 0, 1]);
    expect(norm(object.orientation)).toBeCloseTo(1, 15);
    const dangling = { ...scene, objects: [createObject('nowhere')] };
    expect(evaluateObject(dangling, dangling.objects[0]!, 30).position).toEqual([0, 0, 0]);
  });

  it('moves across a repeated point (a double click) without stopping the page', () => {
    const spec = createCurveSpec({
      type: 'polyline',
      points: [
        [0, 0, 0],
        [2, 0, 0],
        [2, 0, 0],
        [2, 0, 2],
      ],
    });
    const scene = once(createScene({ curves: [spec], objects: [createObject(spec.id)] }));
    const middle = evaluateScene(scene, 60).objects[0]!;
    expect(middle.s).toBeCloseTo(2, 12);
    expect(middle.position[0]).toBeCloseTo(2, 10);
    expect(evaluateScene(scene, 90).objects[0]!.position[2]).toBeCloseTo(1, 10);
  });

  it('evaluates a Hermite curve holding fewer tangents than points (the rest derived)', () => {
    const spec = createCurveSpec({
      type: 'hermite',
      points: defaultScene().curves[0]!.points,
      tangents: [[1, 0, 0]],
    });
    const scene = createScene({ curves: [spec], objects: [createObject(spec.id)] });
    const object = evaluateScene(scene, 40).objects[0]!;
    expect(object.position.every(Number.isFinite)).toBe(true);
    expect(evaluateScene(scene, 0).objects[0]!.position).toEqual(spec.points[0]);
  });

  it('evaluates a scene of 128 objects on 32 curves of 50 points', () => {
    const curves = Array.from({ length: 32 }, (_, c) =>
      createCurveSpec({
        id: `curve-${c + 1}`,
        points: Array.from({ length: 50 }, (_, i): Vec3 => [i, Math.sin(i + c), Math.cos(i * c)]),
      }),
    );
    const objects = Array.from({ length: 128 }, (_, i) =>
      createObject(`curve-${(i % 32) + 1}`, { id: `object-${i + 1}` }),
    );
    const scene = createScene({ curves, objects });
    const state = evaluateScene(scene, 61);
    expect(state.objects).toHaveLength(128);
    for (const object of state.objects) expect(object.position.every(Number.isFinite)).toBe(true);
  });
});

describe('beadsOfCurve', () => {
  it('spaces the equal-Δs beads equally in arc length, to the parametrization bound', () => {
    for (const scene of [defaultScene(), sample('cusp'), sample('twenty-points')]) {
      const spec = scene.curves[0]!;
      const curve = curveOf(spec);
      const count = 20;
      const beads = beadsOfCurve(spec, count);
      const length = lengthTo(curve, 1);
      let maxSpeed = 0;
      for (let i = 0; i <= 200; i++) {
        maxSpeed = Math.max(maxSpeed, Math.hypot(...curve.firstDerivative(i / 200)));
      }
      beads.equalS.forEach((bead, i) => {
        const u = referenceParameter(curve, (i / (count - 1)) * length);
        // |u error| ≤ 1e-11 (the parametrization's bound) moves a point by at most |P′|max·1e-11.
        expect(distance(bead, curve.point(u))).toBeLessThan(10 * maxSpeed * 1e-11);
      });
    }
  });

  it('puts the equal-Δu beads at u = i/(n − 1), ends included', () => {
    const spec = defaultScene().curves[0]!;
    const beads = beadsOfCurve(spec, 9);
    const curve = curveOf(spec);
    beads.equalU.forEach((bead, i) => expect(bead).toEqual(curve.point(i / 8)));
    expect(beads.equalS[0]).toEqual(spec.points[0]);
    expect(beads.equalS[8]).toEqual(spec.points.at(-1));
  });

  it('divides a closed curve into n equal steps (the end is the start)', () => {
    const spec = { ...defaultScene().curves[0]!, closed: true };
    const beads = beadsOfCurve(spec, 10);
    const curve = curveOf(spec);
    beads.equalU.forEach((bead, i) => expect(bead).toEqual(curve.point(i / 10)));
    const length = lengthTo(curve, 1);
    const u = referenceParameter(curve, 0.3 * length);
    expect(distance(beads.equalS[3]!, curve.point(u))).toBeLessThan(1e-8);
  });

  it('gives no beads for count 0 and the start for count 1', () => {
    const spec = defaultScene().curves[0]!;
    expect(beadsOfCurve(spec, 0)).toEqual({ equalU: [], equalS: [] });
    expect(beadsOfCurve(spec, 1).equalU).toEqual([spec.points[0]]);
  });

  it('caches per spec object and count', () => {
    const spec = defaultScene().curves[0]!;
    expect(beadsOfCurve(spec, 20)).toBe(beadsOfCurve(spec, 20));
    expect(curveOf(spec)).toBe(curveOf(spec));
    expect(parametrizationOf(spec)).toBe(parametrizationOf(spec));
    const speed = defaultScene().objects[0]!.speed;
    expect(distanceTimeOf(speed)).toBe(distanceTimeOf(speed));
  });
});
