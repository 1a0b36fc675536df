import { describe, expect, it } from 'vitest';
import { fromEuler } from '../../../src/core/rotation/euler';
import { easeSine } from '../../../src/core/speed/ease-sine';
import { createDistanceTime } from '../../../src/core/speed/speed-function';
import { toRadians, degrees } from '../../../src/core/units';
import { createCamera } from '../../../src/sim/camera/edits';
import { evaluateScene } from '../../../src/sim/evaluate';
import { DEFAULT_FRAME_SPEC } from '../../../src/sim/frames/edits';
import type { Scene } from '../../../src/sim/scene';
import { validateScene } from '../../../src/sim/schema';
import { analyzeScript, compileScript, type CompileResult } from '../../../src/sim/script';
import { twoObjectScene } from './fixtures';

const ok = (result: CompileResult) => {
  if (!result.ok) throw new Error(result.diagnostics.map((d) => d.message).join('\n'));
  return result;
};
const ball = (result: CompileResult) => ok(result).scene.objects.find((o) => o.name === 'Ball')!;

describe('compileScript: follow and speed', () => {
  it('compiles a follow over the whole timeline to the exact ease spec', () => {
    const result = compileScript(
      'actor Ball is object "Ball"\nBall: follow curve 2 from 0 to 120 ease sine',
      twoObjectScene(),
    );
    expect(ball(result).curveId).toBe('curve-2');
    expect(ball(result).speed).toEqual({ kind: 'sine' });
    expect(ok(result).statements[0]!.note).toBeNull();
  });

  it('compiles the lecture’s accelerate / cruise / decelerate to the parabolic ease of the follow’s span', () => {
    const result = compileScript(
      `actor Ball is object "Ball"
       Ball {
         follow curve 1 from 0 to 60
         accelerate until 20, cruise, decelerate from 35
       }
       scene 60 frames`,
      twoObjectScene(),
    );
    expect(ball(result).speed).toEqual({ kind: 'parabolic', t1: 20 / 60, t2: 35 / 60 });
    expect(ok(result).scene.timeline.frames).toBe(60);
  });

  it('samples a follow on a sub-span to speed keys: held before and after, the ease in between', () => {
    const result = ok(
      compileScript(
        'actor Ball is object "Ball"\nBall: follow curve 1 from 0 to 80 ease sine',
        twoObjectScene(),
      ),
    );
    const spec = ball(result).speed;
    expect(spec.kind).toBe('keys');
    const speed = createDistanceTime(spec as never);
    for (const frame of [0, 10, 40, 79]) {
      expect(Math.abs(speed.position(frame / 120) - easeSine.position(frame / 80))).toBeLessThan(
        1e-5,
      );
    }
    expect(speed.position(100 / 120)).toBeCloseTo(1, 12);
    expect(result.statements[0]!.note).toMatch(/speed keys/);
    // The deviation the docs quote: 1.2e-7 of the path.
    let deviation = 0;
    for (let f = 0; f <= 80; f += 0.25) {
      deviation = Math.max(
        deviation,
        Math.abs(speed.position(f / 120) - easeSine.position(f / 80)),
      );
    }
    expect(deviation).toBeLessThan(2e-7);
  });

  it('reproduces a parabolic ease on a sub-span exactly with Hermite keys at its breakpoints', () => {
    const result = ok(
      compileScript(
        'actor Ball is object "Ball"\nBall { follow curve 1 from 30 to 90\n accelerate until 40, cruise, decelerate from 70 }',
        twoObjectScene(),
      ),
    );
    expect(result.statements[0]!.note).toMatch(/deviation (\d\.\de-1[3-9]|0\.0e\+0)/);
  });

  it('stops a constant-speed follow on a sub-span without running backwards before it starts', () => {
    const result = ok(
      compileScript(
        'actor Ball is object "Ball"\nBall: follow curve 1 from 30 to 60',
        twoObjectScene(),
      ),
    );
    const speed = createDistanceTime(ball(result).speed as never);
    for (let f = 0; f <= 30; f += 0.5)
      expect(speed.position(f / 120)).toBeGreaterThanOrEqual(-1e-9);
    expect(speed.position(45 / 120)).toBeCloseTo(0.5, 6);
  });

  it('reads the brief’s storyboard: ease sine with accelerate / cruise / decelerate is the sine-cruise ease', () => {
    const result = compileScript(
      'actor Ball is object "Ball"\nBall {\n follow curve 1 from 0 to 120 ease sine\n accelerate until 20, cruise, decelerate from 60 }',
      twoObjectScene(),
    );
    expect(ball(result).speed).toEqual({ kind: 'sine-cruise', t1: 20 / 120, t2: 60 / 120 });
  });

  it('takes lerp both as a method keyword and as a function of animated numbers', () => {
    const result = ok(
      compileScript(
        'actor Ball is object "Ball"\nBall: follow curve 1 from 0 to 120 ease = lerp(0, 1, t)\nBall: turn to (0, lerp(0, 90, 1), 0) by 130 lerp',
        twoObjectScene(),
      ),
    );
    expect(ball(result).orientation.method).toBe('lerp');
  });

  it('takes an ease written as a formula, with exact velocities from the formula', () => {
    const result = ok(
      compileScript(
        'actor Ball is object "Ball"\nBall: follow curve 1 from 0 to 120 ease = 3*t^2 - 2*t^3',
        twoObjectScene(),
      ),
    );
    const spec = ball(result).speed;
    if (spec.kind !== 'keys') throw new Error('keys expected');
    const mid = spec.keys.find((k) => Math.abs(k.t - 0.5) < 1e-12)!;
    expect(mid.s).toBeCloseTo(0.5, 15);
    expect(mid.v).toBeCloseTo(1.5, 14); // 6t − 6t² at ½
  });
});

describe('compileScript: orientation, trail and the scene', () => {
  it('turns to Euler angles in degrees with a key holding the previous orientation at the start', () => {
    const result = ok(
      compileScript(
        'actor Ball is object "Ball"\nBall: turn to (0, 90, 0) from 10 to 40 squad',
        twoObjectScene(),
      ),
    );
    const o = ball(result).orientation;
    expect(o.mode).toBe('keys');
    expect(o.method).toBe('squad');
    expect(o.keys.map((k) => k.frame)).toEqual([10, 40]);
    expect(o.keys[0]!.q).toEqual([1, 0, 0, 0]);
    const expected = fromEuler({
      x: toRadians(degrees(0)),
      y: toRadians(degrees(90)),
      z: toRadians(degrees(0)),
      order: 'XYZ',
    });
    o.keys[1]!.q.forEach((c, i) => expect(c).toBeCloseTo(expected[i]!, 15));
  });

  it('samples an animated turn every n frames (a full spin from 0 to 60 every 10: 7 keys)', () => {
    const result = ok(
      compileScript(
        'actor Ball is object "Ball"\nBall: turn to (0, 360 * t, 0) from 0 to 60 every 10',
        twoObjectScene(),
      ),
    );
    const keys = ball(result).orientation.keys;
    expect(keys.map((k) => k.frame)).toEqual([0, 10, 20, 30, 40, 50, 60]);
    expect(Math.abs(keys[3]!.q[0])).toBeLessThan(1e-15); // half a turn about y: w = cos 90° = 0
  });

  it('lets a turn use s, the actor’s distance along its path', () => {
    const result = ok(
      compileScript(
        'actor Ball is object "Ball"\nBall { follow curve 1 from 0 to 120 ease sine\n turn to (0, 180 * s, 0) from 0 to 120 every 60 }',
        twoObjectScene(),
      ),
    );
    const keys = ball(result).orientation.keys;
    // At frame 60, s = ½: a quarter turn about y.
    expect(keys[1]!.q[0]).toBeCloseTo(Math.cos(Math.PI / 4), 12);
  });

  it('sets the tangent mode for look along path, and the trail', () => {
    const result = ok(
      compileScript(
        'actor Ball is object "Ball"\nBall { look along path\n trail on }',
        twoObjectScene(),
      ),
    );
    expect(ball(result).orientation.mode).toBe('tangent');
    expect(ball(result).trail).toBe(true);
  });

  it('leaves objects no actor names untouched and gives a valid scene that evaluates', () => {
    const scene = twoObjectScene();
    const result = ok(
      compileScript('actor Ball is object "Ball"\nBall: follow curve 2 for 100 ease sine', scene),
    );
    expect(result.scene.objects[1]).toBe(scene.objects[1]);
    expect(validateScene(result.scene).ok).toBe(true);
    const at50 = evaluateScene(result.scene, 50).objects[0]!;
    expect(at50.curveId).toBe('curve-2');
    expect(Number.isFinite(at50.position[0])).toBe(true);
  });

  it('is deterministic: the same script and scene give equal scenes', () => {
    const source =
      'actor Ball is object "Ball"\nBall { follow curve 1 from 5 to 95 ease css(0.4, 0, 0.2, 1)\n turn to (10, 20, 30) at 20 by 50 }';
    expect(JSON.stringify(ok(compileScript(source, twoObjectScene())).scene)).toBe(
      JSON.stringify(ok(compileScript(source, twoObjectScene())).scene),
    );
  });
});

describe('compileScript: frame modes and cameras', () => {
  const withCamera = (): Scene => {
    const scene = twoObjectScene();
    return { ...scene, cameras: [createCamera('curve-1', { id: 'camera-1', name: 'Main' })] };
  };
  const errorOf = (source: string, scene: Scene = twoObjectScene()) => {
    const result = compileScript(source, scene);
    expect(result.ok).toBe(false);
    return result.diagnostics.find((d) => d.severity === 'error')!.message;
  };

  it('orient by sets the object’s frame mode (tangent orientation, the default frame options)', () => {
    const result = compileScript(
      'actor Ball is object "Ball"\nBall { follow curve 1 from 0 to 120\n orient by rotation_minimizing }',
      twoObjectScene(),
    );
    expect(ball(result).orientation.mode).toBe('tangent');
    expect(ball(result).frame).toEqual({ ...DEFAULT_FRAME_SPEC, mode: 'rotation-minimizing' });
    expect(validateScene(ok(result).scene).ok).toBe(true);
    // The evaluation goes through the frame mode (it reports the core's status and tilt).
    const evaluated = evaluateScene(ok(result).scene, 30).objects.find((o) => o.id === 'object-1')!;
    expect(evaluated.framing?.tiltDegrees).toBe(0);
    expect(evaluated.orientation.every(Number.isFinite)).toBe(true);
  });

  it('orient by keeps the frame options an object already has and changes only the mode', () => {
    const scene = twoObjectScene();
    const tilted = {
      ...scene,
      objects: scene.objects.map((o) =>
        o.id === 'object-1'
          ? { ...o, frame: { ...DEFAULT_FRAME_SPEC, tilt: [{ frame: 0, degrees: 15 }] } }
          : o,
      ),
    };
    const result = compileScript('actor Ball is object "Ball"\nBall: orient by frenet', tilted);
    expect(ball(result).frame).toEqual({
      ...DEFAULT_FRAME_SPEC,
      tilt: [{ frame: 0, degrees: 15 }],
      mode: 'frenet',
    });
  });

  it('orient by refuses an unknown frame, a span, a second mode and orientation keys', () => {
    const prelude = 'actor Ball is object "Ball"\n';
    expect(errorOf(prelude + 'Ball: orient by sideways')).toMatch(/2:1: unknown frame 'sideways'/);
    expect(errorOf(prelude + 'Ball: orient by frenet for 10')).toMatch(/it takes no span/);
    expect(errorOf(prelude + 'Ball { orient by frenet\n orient by banked }')).toMatch(
      /3:2: one frame mode per object/,
    );
    expect(errorOf(prelude + 'Ball { turn to (0, 90, 0) by 10\n orient by frenet }')).toMatch(
      /one orientation mode per object/,
    );
  });

  it('a camera actor follows a curve and looks at an object actor (its centre of interest)', () => {
    const result = ok(
      compileScript(
        `actor Ball is object "Ball"
         actor Cam is camera "Main"
         Cam { follow curve 2 from 0 to 120 ease sine
               look at Ball }`,
        withCamera(),
      ),
    );
    const camera = result.scene.cameras![0]!;
    expect(camera.curveId).toBe('curve-2');
    expect(camera.speed).toEqual({ kind: 'sine' });
    expect(camera.centerOfInterest).toEqual({ kind: 'object', objectId: 'object-1' });
    expect(camera.fovDegrees).toBe(50);
    expect(result.statements.map((s) => s.cameraId)).toEqual(['camera-1', 'camera-1']);
    expect(result.statements.map((s) => s.objectId)).toEqual([null, null]);
    expect(validateScene(result.scene).ok).toBe(true);
  });

  it('a camera on a sub-span gets sampled speed keys, as an object does', () => {
    const result = ok(
      compileScript(
        'actor Cam is camera "camera-1"\nCam { follow curve 1 from 10 to 70\n accelerate until 20, cruise, decelerate from 50 }',
        withCamera(),
      ),
    );
    const speed = result.scene.cameras![0]!.speed;
    expect(speed.kind).toBe('keys');
    const f = createDistanceTime(speed);
    expect(f.position(10 / 120)).toBeCloseTo(0, 12);
    expect(f.position(70 / 120)).toBeCloseTo(1, 12);
    // The parabolic ease on 10 … 70 with t₁ = 1/6, t₂ = 2/3: v₀ = 2/(1 + t₂ − t₁) = 4/3, and in
    // the cruise s = v₀(λ − t₁/2), 5/9 at λ = 1/2 (frame 40).
    expect(f.position(40 / 120)).toBeCloseTo(5 / 9, 12);
  });

  it('a camera refuses turns, trails, frame modes and looking at a non-object; an unknown camera is an error', () => {
    const prelude = 'actor Ball is object "Ball"\nactor Cam is camera "Main"\n';
    expect(errorOf(prelude + 'Cam: turn to (0, 10, 0) for 5', withCamera())).toMatch(
      /3:1: a camera takes follow.*no orientation keys/,
    );
    expect(errorOf(prelude + 'Cam: trail on', withCamera())).toMatch(/it has no trail/);
    expect(errorOf(prelude + 'Cam: orient by frenet', withCamera())).toMatch(/a frame mode/);
    expect(errorOf(prelude + 'Cam: look at Cam', withCamera())).toMatch(/Cam is not one/);
    expect(errorOf(prelude + 'Cam: look at Ball for 4', withCamera())).toMatch(/takes no span/);
    expect(errorOf('actor Cam is camera "Nobody"', withCamera())).toMatch(
      /1:1: no camera named or with id "Nobody"/,
    );
  });

  it('reports morph, shape actors and look at on an object as unsupported and compiles the rest', () => {
    const result = ok(
      compileScript(
        `actor Ball is object "Ball"
         actor Star is shape "Star"
         Ball { follow curve 1 from 0 to 120
                look at Ball
                morph Star to Circle for 10 }
         Star: morph Star to Circle from 0 to 30`,
        twoObjectScene(),
      ),
    );
    const unsupported = result.diagnostics.filter((d) => d.severity === 'unsupported');
    expect(unsupported.map((d) => d.line)).toEqual([2, 4, 5]);
    expect(unsupported[0]!.message).toMatch(/shape actors are not supported yet/);
    expect(unsupported[1]!.message).toMatch(/look at is not supported for objects yet/);
    expect(unsupported[2]!.message).toMatch(/morph is not supported yet/);
    expect(ball(result).curveId).toBe('curve-1');
  });
});

describe('compileScript: errors name line and column', () => {
  const errorsOf = (source: string) => {
    const result = compileScript(source, twoObjectScene());
    expect(result.ok).toBe(false);
    return result.diagnostics.filter((d) => d.severity === 'error');
  };

  it('a syntax error', () => {
    const [first] = errorsOf('actor Ball is object "Ball"\nBall: follow curve 1 frm 0 to 10');
    expect(first!.line).toBe(2);
    // 'frm' reads as the start of a new statement (an actor name), so the parser stops at '0'.
    expect(first!.column).toBe(26);
    expect(first!.message).toBe("2:26: unexpected '0'");
  });

  it('an unknown object, curve, actor or name', () => {
    expect(errorsOf('actor X is object "Nobody"')[0]!.message).toMatch(/1:1: no object named/);
    expect(
      errorsOf('actor Ball is object "Ball"\nBall: follow curve 9 for 10')[0]!.message,
    ).toMatch(/2:1: no curve 9/);
    expect(errorsOf('actor Ball is object "Ball"\nBob: wait for 3')[0]!.message).toMatch(
      /unknown actor Bob/,
    );
    expect(errorsOf('actor Ball is object "Ball"\nBall: wait for d')[0]!.message).toMatch(
      /2:16: unknown name 'd'/,
    );
  });

  it('t where a constant is needed, a span that ends before it starts, and a second follow', () => {
    expect(errorsOf('actor Ball is object "Ball"\nBall: wait for t')[0]!.message).toMatch(
      /only defined in an animated number/,
    );
    expect(
      errorsOf('actor Ball is object "Ball"\nBall: turn to (0,0,0) from 50 to 40')[0]!.message,
    ).toMatch(/before it starts/);
    expect(
      errorsOf(
        'actor Ball is object "Ball"\nBall { follow curve 1 for 10\nfollow curve 2 for 10 }',
      )[0]!.message,
    ).toMatch(/3:1: an object follows one curve/);
  });

  it('two methods on one object, and look along path with keys', () => {
    expect(
      errorsOf(
        'actor Ball is object "Ball"\nBall { turn to (0,1,0) by 5 slerp\n turn to (0,2,0) by 9 lerp }',
      )[0]!.message,
    ).toMatch(/one interpolation method per object/);
    expect(
      errorsOf('actor Ball is object "Ball"\nBall { turn to (0,1,0) by 5\n look along path }')[0]!
        .message,
    ).toMatch(/one orientation mode/);
  });

  it('a runaway repeat is rejected at compile time within the step budget', () => {
    const started = Date.now();
    const errors = errorsOf(
      'actor Ball is object "Ball"\nrepeat 1000 { repeat 1000 { Ball: wait for 1 } }',
    );
    expect(errors[0]!.message).toMatch(/more than 100000 steps/);
    expect(Date.now() - started).toBeLessThan(2000);
  });

  it('a non-finite number (1/0) is an error, never a NaN in the scene', () => {
    expect(errorsOf('actor Ball is object "Ball"\nBall: wait for 1/0')[0]!.message).toMatch(
      /not a finite number/,
    );
  });
});

describe('analyzeScript: relative timing', () => {
  const spans = (source: string) => analyzeScript(source).statements.map((s) => [s.start, s.end]);
  const prelude = 'actor A is object "Ball"\n';

  it('runs a sequence one after another and a parallel block together', () => {
    expect(
      spans(
        prelude +
          'A: wait for 10\nA: wait for 5\nparallel { A: wait for 3\nA: wait for 7 }\nA: wait for 1',
      ),
    ).toEqual([
      [0, 10],
      [10, 15],
      [15, 18],
      [15, 22],
      [22, 23],
    ]);
  });

  it('places by absolute time, +=, -=, with / after previous and labels', () => {
    expect(
      spans(
        prelude +
          `A: wait for 10
           A: wait at += 5 for 2
           A: wait at -= 1 for 4
           A: wait with previous + 1 for 1
           label mark at 50
           A: wait at mark + 2 for 3
           A: wait after previous - 1 for 1
           A: wait at 7 by 9`,
      ),
    ).toEqual([
      [0, 10],
      [15, 17],
      [16, 20],
      [17, 18],
      [52, 55],
      [54, 55],
      [7, 9],
    ]);
  });

  it('repeats a block as a sequence of copies, each run listed', () => {
    const analysis = analyzeScript(prelude + 'repeat 3 { A: wait for 4 }\nA: wait for 1');
    expect(analysis.statements[0]!.runs.map((r) => [r.start, r.end])).toEqual([
      [0, 4],
      [4, 8],
      [8, 12],
    ]);
    expect([analysis.statements[1]!.start, analysis.statements[1]!.end]).toEqual([12, 13]);
  });

  it('keeps each statement’s source range', () => {
    const source = prelude + 'A: wait for 10\n  A: turn to (0, 90, 0) by 40 slerp\n';
    const s = analyzeScript(source).statements[1]!;
    expect(source.slice(s.from, s.to)).toBe('A: turn to (0, 90, 0) by 40 slerp');
    expect([s.line, s.column]).toEqual([3, 3]);
  });
});
