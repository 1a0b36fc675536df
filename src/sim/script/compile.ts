/**
 * The motion script compiled to the scene model: the scene stays the one source of truth, the
 * script is a way to write it. `compileScript(source, scene)` returns a new Scene value in which
 * every actor's object has the curve, speed function, orientation keys and trail its statements
 * say (objects no actor names are untouched), plus the statements with their source ranges and
 * time spans for the timeline. On any error the result is `ok: false` with every error's line
 * and column — the caller keeps the last scene that compiled.
 *
 * How statements map onto the model (frames F = `scene N frames`, else the larger of the scene's
 * frames and the script's end):
 *
 * - `follow curve C from a to b [ease E]` sets the object's curve and its distance–time function.
 *   Spanning the whole timeline (a = 0, b = F) it is the exact spec (constant, sine, CSS
 *   cubic-bezier, parabolic or sine-cruise with `accelerate until …`). A sub-span cannot be said
 *   by the model's speed specs (they cover the whole timeline), so it compiles to speed keys:
 *   held at the start before a, the ease sampled at its breakpoints (and at 32 intervals where it
 *   is not piecewise polynomial) with exact velocities, held at the end after b. Piecewise
 *   quadratic and linear eases are reproduced exactly by the cubic Hermite keys; the others to
 *   the deviation the statement's note reports (1.2e-7 of the path for the sine ease from frame 0 to 80 of 120, tested).
 * - `accelerate until u, cruise, decelerate from d [smoothly]` makes the follow's ease the
 *   lecture's parabolic one (sine-cruise with `smoothly`), t₁ = (u − a)/(b − a), t₂ = (d − a)/(b − a).
 * - `turn to (x, y, z) [timing] [method] [every n]` — Euler angles in degrees (XYZ order, three.js's
 *   meaning) — adds an orientation key at its end (and one holding the previous orientation at
 *   its start, when it has a duration); an animated turn (angles using t, frame or s) is sampled
 *   every n frames (default 5). `face (x, y, z)` sets the orientation at an instant. The method
 *   (slerp by default) is the object's; two different methods on one object are an error.
 * - `look along path` is the model's tangent mode; with orientation keys on the same object it is
 *   an error (one mode per object).
 * - `trail on|off` sets the object's trail.
 * - `orient by F` sets the object's frame mode (sim/frames; tangent orientation, its other frame
 *   options kept), for the whole timeline.
 * - Camera actors bind to `scene.cameras` (by name, then id): `follow` sets the camera's curve and
 *   speed as for an object, `look at Actor` its centre of interest (that actor's object).
 * - Not supported yet by the scene model, reported as 'unsupported' and skipped: `morph` and shape
 *   actors (the key shapes have no names), `look at` on an object (only cameras have a centre of
 *   interest).
 */
import { fromEuler } from '../../core/rotation/euler';
import { constantSpeed } from '../../core/speed/constant-speed';
import { cssCubicBezier } from '../../core/speed/css-cubic-bezier';
import type { DistanceTime } from '../../core/speed/distance-time';
import { easeParabolic } from '../../core/speed/ease-parabolic';
import { easeSine } from '../../core/speed/ease-sine';
import { easeSineCruise } from '../../core/speed/ease-sine-cruise';
import { createDistanceTime } from '../../core/speed/speed-function';
import { toRadians, degrees } from '../../core/units';
import type {
  CameraSpec,
  CurveSpec,
  FrameModeKind,
  MovingObject,
  OrientationKey,
  OrientationMethod,
  Quaternion,
  Scene,
  SpeedKey,
  SpeedSpec,
} from '../scene';
import { DEFAULT_FRAME_SPEC } from '../frames/edits';
import { createSceneValidator } from '../schema';
import {
  analyzeScript,
  format,
  STEP_BUDGET,
  type EaseSpec,
  type Effect,
  type ScriptAnalysis,
  type ScriptStatement,
  type StatementRun,
} from './analyze';
import { evaluate, ScriptError, type Budget, type Dual } from './expression';
import { diagnostic, type ScriptDiagnostic } from './source-position';

/** Samples per interval of an ease that is not piecewise polynomial, when sampled to keys. */
export const EASE_SAMPLES = 32;
/**
 * Width (fraction of the timeline) of the ramp that stands for a velocity jump where a follow on
 * a sub-span starts or ends in motion (constant speed, most CSS curves): speed keys carry one
 * velocity each, so the hold key sits this much before the start (after the end). 1e-9 of a
 * timeline is far below a frame (1e-9 · 120 frames) and the Hermite piece across it dips by at
 * most 4/27 · v · 1e-9 of the path.
 */
export const JUMP_WIDTH = 1e-9;

/** Default sampling step (frames) of an animated turn. */
export const TURN_STEP = 5;

export interface CompiledStatement extends ScriptStatement {
  /** The scene object it writes (null for camera and shape actors and failed statements). */
  readonly objectId: string | null;
  /** The scene camera it writes (null for other actors). */
  readonly cameraId: string | null;
  /** How it was compiled, when worth saying (sampled to keys, with the deviation). */
  readonly note: string | null;
}

export type CompileResult =
  | {
      readonly ok: true;
      readonly scene: Scene;
      readonly statements: readonly CompiledStatement[];
      /** 'unsupported' and 'warning' entries; no errors. */
      readonly diagnostics: readonly ScriptDiagnostic[];
      readonly analysis: ScriptAnalysis;
    }
  | {
      readonly ok: false;
      readonly diagnostics: readonly ScriptDiagnostic[];
      readonly statements: readonly CompiledStatement[];
      readonly analysis: ScriptAnalysis;
    };

interface Run {
  readonly statement: ScriptStatement;
  readonly run: StatementRun;
}

const METHODS: readonly OrientationMethod[] = ['lerp', 'nlerp', 'slerp', 'squad', 'bezier'];

/**
 * The compiled scene is checked with the store's remembering validator: curves and objects the
 * script leaves as they are were accepted when they entered the store (or by an earlier compile)
 * and are not checked again; the objects an actor rewrote are new values and are checked whole.
 */
const validateCompiled = createSceneValidator();

/** Compile a script against a scene; never throws for any string. */
export function compileScript(source: string, scene: Scene): CompileResult {
  const analysis = analyzeScript(source);
  const diagnostics: ScriptDiagnostic[] = [...analysis.diagnostics];
  const notes = new Map<number, string>();
  const objectOf = new Map<string, MovingObject>();
  const cameraOf = new Map<string, CameraSpec>();
  const fail = (): CompileResult => ({
    ok: false,
    diagnostics: [...diagnostics].sort((a, b) => a.from - b.from),
    statements: withObjects(analysis.statements, objectOf, cameraOf, notes),
    analysis,
  });
  if (!analysis.ok) return fail();
  const text = source;
  const error = (from: number, to: number, message: string) =>
    diagnostics.push(diagnostic(text, 'error', from, to, message));
  const unsupported = (from: number, to: number, message: string) =>
    diagnostics.push(diagnostic(text, 'unsupported', from, to, message));

  const frames =
    analysis.settings.frames ?? Math.max(scene.timeline.frames, Math.ceil(analysis.duration));
  if (analysis.settings.frames !== null && analysis.duration > frames) {
    error(
      analysis.settings.from,
      analysis.settings.to,
      `the script runs to frame ${format(analysis.duration)}, after the scene's ${frames} frames`,
    );
  }

  const bound = new Set<MovingObject | CameraSpec>();
  const cameras = scene.cameras ?? [];
  for (const actor of analysis.actors) {
    if (actor.kind === 'shape') {
      unsupported(
        actor.from,
        actor.to,
        `shape actors are not supported yet (the scene's key shapes are one unnamed sequence, with no shape to bind by name): ${actor.name}'s statements are skipped`,
      );
      continue;
    }
    if (actor.kind === 'camera') {
      const camera =
        cameras.find((c) => c.name === actor.target) ?? cameras.find((c) => c.id === actor.target);
      if (!camera) {
        error(actor.from, actor.to, `no camera named or with id "${actor.target}" in the scene`);
        continue;
      }
      if (bound.has(camera)) {
        error(actor.from, actor.to, `camera "${actor.target}" already has an actor`);
        continue;
      }
      bound.add(camera);
      cameraOf.set(actor.name, camera);
      continue;
    }
    const object =
      scene.objects.find((o) => o.name === actor.target) ??
      scene.objects.find((o) => o.id === actor.target);
    if (!object) {
      error(actor.from, actor.to, `no object named or with id "${actor.target}" in the scene`);
      continue;
    }
    if (bound.has(object)) {
      error(actor.from, actor.to, `object "${actor.target}" already has an actor`);
      continue;
    }
    bound.add(object);
    objectOf.set(actor.name, object);
  }

  const actorNamed = new Map(analysis.actors.map((a) => [a.name, a]));
  const runsOf = new Map<string, Run[]>();
  for (const statement of analysis.statements) {
    const actor = statement.actor === null ? undefined : actorNamed.get(statement.actor);
    if (!actor || actor.kind === 'shape') continue;
    if (actor.kind === 'object' && statement.kind === 'look-at') {
      unsupported(
        statement.from,
        statement.to,
        'look at is not supported for objects yet (the scene model gives a centre of interest to cameras only: bind a camera actor)',
      );
      continue;
    }
    if (statement.kind === 'morph') {
      unsupported(
        statement.from,
        statement.to,
        "morph is not supported yet (the scene's key shapes have no names to morph between)",
      );
      continue;
    }
    const list = runsOf.get(actor.name) ?? [];
    for (const run of statement.runs) list.push({ statement, run });
    runsOf.set(actor.name, list);
  }

  const budget: Budget = { steps: 0, limit: STEP_BUDGET };
  const replaced = new Map<string, MovingObject>();
  for (const [name, object] of objectOf) {
    try {
      replaced.set(
        object.id,
        compileActor(object, runsOf.get(name) ?? [], scene, frames, budget, notes),
      );
    } catch (e) {
      if (!(e instanceof ScriptError)) throw e;
      error(e.from, e.to, e.message);
    }
  }
  const replacedCameras = new Map<string, CameraSpec>();
  for (const [name, camera] of cameraOf) {
    try {
      replacedCameras.set(
        camera.id,
        compileCamera(camera, runsOf.get(name) ?? [], scene, frames, budget, notes, objectOf),
      );
    } catch (e) {
      if (!(e instanceof ScriptError)) throw e;
      error(e.from, e.to, e.message);
    }
  }
  if (diagnostics.some((d) => d.severity === 'error')) return fail();

  const compiled: Scene = {
    ...scene,
    timeline: {
      ...scene.timeline,
      frames,
      fps: analysis.settings.fps ?? scene.timeline.fps,
      frame: Math.min(scene.timeline.frame, frames),
    },
    objects: scene.objects.map((o) => replaced.get(o.id) ?? o),
    ...(replacedCameras.size > 0
      ? { cameras: cameras.map((c) => replacedCameras.get(c.id) ?? c) }
      : {}),
  };
  const valid = validateCompiled(compiled);
  if (!valid.ok) {
    error(0, 0, `the compiled scene is not valid: ${valid.issues[0].message}`);
    return fail();
  }
  return {
    ok: true,
    scene: compiled,
    statements: withObjects(analysis.statements, objectOf, cameraOf, notes),
    diagnostics: diagnostics.sort((a, b) => a.from - b.from),
    analysis,
  };
}

function withObjects(
  statements: readonly ScriptStatement[],
  objectOf: ReadonlyMap<string, MovingObject>,
  cameraOf: ReadonlyMap<string, CameraSpec>,
  notes: ReadonlyMap<number, string>,
): CompiledStatement[] {
  return statements.map((s) => ({
    index: s.index,
    kind: s.kind,
    actor: s.actor,
    from: s.from,
    to: s.to,
    line: s.line,
    column: s.column,
    runs: s.runs,
    start: s.start,
    end: s.end,
    objectId: s.actor === null ? null : (objectOf.get(s.actor)?.id ?? null),
    cameraId: s.actor === null ? null : (cameraOf.get(s.actor)?.id ?? null),
    note: notes.get(s.index) ?? null,
  }));
}

function resolveCurve(scene: Scene, reference: number | string): CurveSpec | null {
  if (typeof reference === 'number') {
    return (
      scene.curves.find((c) => c.id === `curve-${reference}`) ?? scene.curves[reference - 1] ?? null
    );
  }
  return (
    scene.curves.find((c) => c.name === reference) ??
    scene.curves.find((c) => c.id === reference) ??
    null
  );
}

type FollowRun = Run & {
  readonly run: StatementRun & { readonly effect: Extract<Effect, { kind: 'follow' }> };
};

interface CompiledFollow {
  readonly curveId: string;
  readonly spec: SpeedSpec;
  /** The distance–time function of `spec` (for `s` in animated turns). */
  readonly speed: DistanceTime;
}

/** The follow (and its accelerate … decelerate) of one actor's runs, or null without a follow. */
function compileFollow(
  who: 'an object' | 'a camera',
  runs: readonly Run[],
  scene: Scene,
  frames: number,
  budget: Budget,
  notes: Map<number, string>,
): CompiledFollow | null {
  const at = (r: Run) => r.statement;
  const follows = runs.filter((r): r is FollowRun => r.run.effect.kind === 'follow');
  if (follows.length > 1) {
    const second = at(follows[1]!);
    throw new ScriptError(
      `${who} follows one curve over one span in this scene model; the first follow is on line ${at(follows[0]!).line}`,
      second.from,
      second.to,
    );
  }
  const phases = runs.filter((r) => r.run.effect.kind === 'phases');
  if (phases.length > 1) {
    throw new ScriptError(
      `one accelerate … decelerate per follow; the first is on line ${at(phases[0]!).line}`,
      at(phases[1]!).from,
      at(phases[1]!).to,
    );
  }
  if (follows.length === 0) {
    if (phases.length === 1) {
      throw new ScriptError(
        'accelerate … decelerate needs a follow on the same actor',
        at(phases[0]!).from,
        at(phases[0]!).to,
      );
    }
    return null;
  }
  const follow = follows[0]!;
  const curve = resolveCurve(scene, follow.run.effect.curve);
  if (!curve) {
    throw new ScriptError(
      `no curve ${JSON.stringify(follow.run.effect.curve)} in the scene`,
      at(follow).from,
      at(follow).to,
    );
  }
  const { start, end } = follow.run;
  if (end > frames) {
    throw new ScriptError(
      `ends at frame ${format(end)}, after the timeline's ${frames} frames`,
      at(follow).from,
      at(follow).to,
    );
  }
  const phase = phases[0];
  const ease = easeOf(follow, phase ?? null, budget);
  const whole = start === 0 && end === frames;
  if (whole && ease.exact) {
    return { curveId: curve.id, spec: ease.exact, speed: createDistanceTime(ease.exact) };
  }
  const keys = sampledKeys(ease.function, ease.breakpoints, ease.polynomial, start, end, frames);
  const spec: SpeedSpec = { kind: 'keys', keys, monotone: false };
  const speed = createDistanceTime(spec);
  let deviation = 0;
  for (let i = 0; i <= 256; i++) {
    const local = i / 256;
    const t = (start + local * (end - start)) / frames;
    deviation = Math.max(deviation, Math.abs(speed.position(t) - ease.function.position(local)));
  }
  notes.set(
    at(follow).index,
    `sampled as ${keys.length} speed keys (the model's speed functions span the whole timeline); largest deviation ${deviation.toExponential(1)} of the path`,
  );
  return { curveId: curve.id, spec, speed };
}

/** The script's frame names (identifiers) for the scene's frame modes. */
const FRAME_MODES: Readonly<Record<string, FrameModeKind>> = {
  frenet: 'frenet',
  rotation_method: 'rotation-method',
  rotation_minimizing: 'rotation-minimizing',
  rmf: 'rotation-minimizing',
  up_vector: 'up-vector',
  banked: 'banked',
  anticipating: 'anticipating',
};

/** Statements that set something for the whole timeline take an instant, not a span. */
function instantOnly(run: Run, what: string): void {
  if (run.run.end > run.run.start) {
    throw new ScriptError(
      `${what} holds for the whole timeline in this scene model: it takes no span (from … to, for, by)`,
      run.statement.from,
      run.statement.to,
    );
  }
}

function compileActor(
  object: MovingObject,
  runs: readonly Run[],
  scene: Scene,
  frames: number,
  budget: Budget,
  notes: Map<number, string>,
): MovingObject {
  const at = (r: Run) => r.statement;
  let result: MovingObject = object;
  let speed: DistanceTime | null = null;
  const follow = compileFollow('an object', runs, scene, frames, budget, notes);
  if (follow) {
    speed = follow.speed;
    result = { ...result, curveId: follow.curveId, speed: follow.spec };
  }

  // Orientation.
  const turns = runs
    .filter((r) => r.run.effect.kind === 'turn' || r.run.effect.kind === 'face')
    .map((r, order) => ({ r, order }))
    .sort((a, b) => a.r.run.start - b.r.run.start || a.order - b.order)
    .map((x) => x.r);
  const along = runs.find((r) => r.run.effect.kind === 'look-along-path');
  if (along && turns.length > 0) {
    throw new ScriptError(
      `look along path and orientation keys (line ${at(turns[0]!).line}) cannot both hold: the scene model has one orientation mode per object`,
      at(along).from,
      at(along).to,
    );
  }
  const orients = runs.filter((r) => r.run.effect.kind === 'orient');
  if (orients.length > 0 && turns.length > 0) {
    throw new ScriptError(
      `orient by and orientation keys (line ${at(turns[0]!).line}) cannot both hold: the scene model has one orientation mode per object`,
      at(orients[0]!).from,
      at(orients[0]!).to,
    );
  }
  let frameMode: FrameModeKind | null = null;
  for (const orient of orients) {
    instantOnly(orient, 'orient by');
    const name = (orient.run.effect as Extract<Effect, { kind: 'orient' }>).frame;
    const mode = Object.prototype.hasOwnProperty.call(FRAME_MODES, name)
      ? FRAME_MODES[name]!
      : null;
    if (mode === null) {
      throw new ScriptError(
        `unknown frame '${name}' (known: ${Object.keys(FRAME_MODES).join(', ')})`,
        at(orient).from,
        at(orient).to,
      );
    }
    if (frameMode !== null && mode !== frameMode) {
      throw new ScriptError(
        `one frame mode per object in this scene model: ${frameMode} on line ${at(orients[0]!).line}, ${mode} here`,
        at(orient).from,
        at(orient).to,
      );
    }
    frameMode = mode;
  }
  if (along || frameMode !== null) {
    result = { ...result, orientation: { ...result.orientation, mode: 'tangent' } };
  }
  if (frameMode !== null) {
    result = { ...result, frame: { ...(result.frame ?? DEFAULT_FRAME_SPEC), mode: frameMode } };
  }
  if (turns.length > 0) {
    let method: OrientationMethod | null = null;
    let methodLine = 0;
    const keyAt = new Map<number, Quaternion>();
    let current: Quaternion = [1, 0, 0, 0];
    for (const turn of turns) {
      const effect = turn.run.effect as Extract<Effect, { kind: 'turn' | 'face' }>;
      if (effect.method) {
        const m = effect.method as OrientationMethod;
        if (!METHODS.includes(m))
          throw new ScriptError(`unknown method ${m}`, at(turn).from, at(turn).to);
        if (method !== null && m !== method) {
          throw new ScriptError(
            `one interpolation method per object in this scene model: ${method} on line ${methodLine}, ${m} here`,
            at(turn).from,
            at(turn).to,
          );
        }
        method = m;
        methodLine = at(turn).line;
      }
      const { start, end } = turn.run;
      // A constant turn is evaluated in its own scope; an animated one in a copy with the time
      // variables, made once per turn and updated per sample.
      const scope = effect.animated ? new Map<string, Dual>(effect.scope) : effect.scope;
      const quaternionAt = (frame: number): Quaternion => {
        if (effect.animated) {
          const variables = scope as Map<string, Dual>;
          const local = end > start ? (frame - start) / (end - start) : 0;
          variables.set('t', { value: local, slope: 0 });
          variables.set('frame', { value: frame, slope: 0 });
          if (speed) variables.set('s', { value: speed.position(frame / frames), slope: 0 });
        }
        const [ax, ay, az] = effect.angles;
        const x = evaluate(ax, scope, budget, 'an angle').value;
        const y = evaluate(ay, scope, budget, 'an angle').value;
        const z = evaluate(az, scope, budget, 'an angle').value;
        return fromEuler({
          x: toRadians(degrees(x)),
          y: toRadians(degrees(y)),
          z: toRadians(degrees(z)),
          order: 'XYZ',
        });
      };
      if (effect.animated) {
        const step = effect.step ?? TURN_STEP;
        const count = end > start ? Math.ceil((end - start) / step) : 0;
        if (count > 1000)
          throw new ScriptError(
            `samples ${count} orientation keys; at most 1000`,
            at(turn).from,
            at(turn).to,
          );
        for (let k = 0; k <= count; k++) {
          const frame = Math.min(start + k * step, end);
          keyAt.set(frame, quaternionAt(frame));
        }
        current = quaternionAt(end);
      } else {
        const q = quaternionAt(end);
        if (end > start && !keyAt.has(start)) keyAt.set(start, current);
        keyAt.set(end, q);
        current = q;
      }
    }
    const keys: OrientationKey[] = [...keyAt.entries()]
      .sort((a, b) => a[0] - b[0])
      .map(([frame, q]) => ({ frame, q }));
    result = {
      ...result,
      orientation: { ...result.orientation, mode: 'keys', method: method ?? 'slerp', keys },
    };
  }

  const trails = runs.filter((r) => r.run.effect.kind === 'trail');
  const lastTrail = trails[trails.length - 1];
  if (lastTrail)
    result = { ...result, trail: (lastTrail.run.effect as Extract<Effect, { kind: 'trail' }>).on };
  return result;
}

/**
 * A camera actor: `follow` sets the camera's curve and speed (as for an object), `look at Actor`
 * its centre of interest (the object of that actor); `wait` only moves the sequence on. A camera
 * has no orientation keys, frame mode or trail: those statements are errors on a camera.
 */
function compileCamera(
  camera: CameraSpec,
  runs: readonly Run[],
  scene: Scene,
  frames: number,
  budget: Budget,
  notes: Map<number, string>,
  objectOf: ReadonlyMap<string, MovingObject>,
): CameraSpec {
  for (const r of runs) {
    const kind = r.run.effect.kind;
    if (kind === 'follow' || kind === 'phases' || kind === 'look-at' || kind === 'wait') continue;
    const what =
      kind === 'look-along-path'
        ? 'look along path (a camera looks at its centre of interest: look at Actor)'
        : kind === 'trail'
          ? 'trail'
          : kind === 'orient'
            ? 'a frame mode'
            : 'orientation keys (it looks at its centre of interest: look at Actor)';
    throw new ScriptError(
      `a camera takes follow, accelerate … decelerate, look at and wait; it has no ${what}`,
      r.statement.from,
      r.statement.to,
    );
  }
  let result = camera;
  const follow = compileFollow('a camera', runs, scene, frames, budget, notes);
  if (follow) result = { ...result, curveId: follow.curveId, speed: follow.spec };
  const looks = runs.filter((r) => r.run.effect.kind === 'look-at');
  let target: string | null = null;
  for (const look of looks) {
    instantOnly(look, 'look at');
    const name = (look.run.effect as Extract<Effect, { kind: 'look-at' }>).target;
    const object = objectOf.get(name);
    if (!object) {
      throw new ScriptError(
        `a camera looks at an object actor; ${name} is not one`,
        look.statement.from,
        look.statement.to,
      );
    }
    if (target !== null && object.id !== target) {
      throw new ScriptError(
        `one centre of interest per camera in this scene model: the first look at is on line ${looks[0]!.statement.line}`,
        look.statement.from,
        look.statement.to,
      );
    }
    target = object.id;
  }
  if (target !== null)
    result = { ...result, centerOfInterest: { kind: 'object', objectId: target } };
  return result;
}

interface CompiledEase {
  /** The ease on the follow's local time λ ∈ [0, 1]. */
  readonly function: DistanceTime;
  /** The exact spec when the follow spans the whole timeline (null: only as keys). */
  readonly exact: SpeedSpec | null;
  /** Local times where the ease changes formula, including 0 and 1. */
  readonly breakpoints: readonly number[];
  /** Piecewise polynomial of degree ≤ 3 between breakpoints (Hermite keys there are exact). */
  readonly polynomial: boolean;
}

function easeOf(follow: FollowRun, phase: Run | null, budget: Budget): CompiledEase {
  const { start, end } = follow.run;
  const where = follow.statement;
  if (phase) {
    const effect = phase.run.effect as Extract<Effect, { kind: 'phases' }>;
    const t1 = (effect.until - start) / (end - start);
    const t2 = (effect.decelerateFrom - start) / (end - start);
    if (!(t1 >= 0 && t1 <= t2 && t2 <= 1)) {
      throw new ScriptError(
        `accelerate until ${format(effect.until)} and decelerate from ${format(effect.decelerateFrom)} must lie in the follow's span ${format(start)} … ${format(end)} (line ${where.line})`,
        phase.statement.from,
        phase.statement.to,
      );
    }
    const own = follow.run.effect.ease;
    if (own && own.kind !== 'sine' && own.kind !== 'linear') {
      throw new ScriptError(
        'with accelerate … decelerate a follow takes ease sine (sine-cruise) or linear (parabolic), no other',
        where.from,
        where.to,
      );
    }
    if (effect.smooth || own?.kind === 'sine') {
      return {
        function: easeSineCruise(t1, t2),
        exact: { kind: 'sine-cruise', t1, t2 },
        breakpoints: [0, t1, t2, 1],
        polynomial: false,
      };
    }
    return {
      function: easeParabolic(t1, t2),
      exact: { kind: 'parabolic', t1, t2 },
      breakpoints: [0, t1, t2, 1],
      polynomial: true,
    };
  }
  const ease: EaseSpec = follow.run.effect.ease ?? { kind: 'linear' };
  switch (ease.kind) {
    case 'linear':
      return {
        function: constantSpeed,
        exact: { kind: 'constant' },
        breakpoints: [0, 1],
        polynomial: true,
      };
    case 'sine':
      return {
        function: easeSine,
        exact: { kind: 'sine' },
        breakpoints: [0, 1],
        polynomial: false,
      };
    case 'css': {
      const [x1, y1, x2, y2] = ease.points;
      try {
        return {
          function: cssCubicBezier(x1, y1, x2, y2),
          exact: { kind: 'css', x1, y1, x2, y2 },
          breakpoints: [0, 1],
          polynomial: false,
        };
      } catch (e) {
        throw new ScriptError(`css(…): ${(e as Error).message}`, where.from, where.to);
      }
    }
    case 'formula': {
      const scope = new Map<string, Dual>(ease.scope);
      const at = (t: number): Dual => {
        scope.set('t', { value: t, slope: 1 });
        scope.set('frame', { value: start + t * (end - start), slope: end - start });
        return evaluate(ease.expression, scope, budget, 'the ease');
      };
      const f: DistanceTime = {
        kind: 'formula',
        position: (t) => at(t < 0 ? 0 : t > 1 ? 1 : t).value,
        velocity: (t) => at(t < 0 ? 0 : t > 1 ? 1 : t).slope,
        acceleration: () => 0,
        breakpoints: [0, 1],
      };
      return { function: f, exact: null, breakpoints: [0, 1], polynomial: false };
    }
  }
}

/**
 * A distance fraction for a speed key: the model's s lies in [0, 1]; round-off beyond it (an ease
 * evaluating to 1 + 2e-16) is clamped, an ease that really leaves it (a formula overshooting) is
 * an error, since the scene cannot hold it.
 */
function fraction(s: number, local: number): number {
  if (s < -FRACTION_SLACK || s > 1 + FRACTION_SLACK) {
    throw new ScriptError(
      `the ease reaches s = ${format(s)} at t = ${format(local)}; the scene's distance fractions lie in 0 … 1`,
      0,
      0,
    );
  }
  return s < 0 ? 0 : s > 1 ? 1 : s;
}

/** Round-off allowed on a distance fraction before it counts as leaving [0, 1]. */
const FRACTION_SLACK = 1e-12;

/**
 * Speed keys of an ease on the local span [start, end] of a timeline of `frames` frames: s held
 * at the ease's start value before, at its end value after; inside, the ease's value and exact
 * velocity (ds/dt of the whole timeline = ease′(λ) · frames/(end − start)) at its breakpoints and,
 * unless piecewise polynomial, at EASE_SAMPLES equal steps of each piece.
 */
function sampledKeys(
  ease: DistanceTime,
  breakpoints: readonly number[],
  polynomial: boolean,
  start: number,
  end: number,
  frames: number,
): SpeedKey[] {
  const locals: number[] = [];
  for (let i = 0; i + 1 < breakpoints.length; i++) {
    const a = breakpoints[i]!;
    const b = breakpoints[i + 1]!;
    if (!(b > a)) continue;
    const pieces = polynomial ? 1 : EASE_SAMPLES;
    for (let k = 0; k < pieces; k++) locals.push(a + ((b - a) * k) / pieces);
  }
  locals.push(1);
  const scale = frames / (end - start);
  const keys: SpeedKey[] = [];
  const first = fraction(ease.position(0), 0);
  const last = fraction(ease.position(1), 1);
  const startVelocity = ease.velocity(0) * scale;
  const endVelocity = ease.velocity(1) * scale;
  const t0 = start / frames;
  const t1 = end / frames;
  if (start > 0) keys.push({ t: 0, s: first, v: 0 });
  // The model has one velocity per key: a start in motion gets its hold key JUMP_WIDTH earlier.
  if (start > 0 && startVelocity !== 0 && t0 - JUMP_WIDTH > 0)
    keys.push({ t: t0 - JUMP_WIDTH, s: first, v: 0 });
  let previous = -Infinity;
  for (const local of locals) {
    const t = (start + local * (end - start)) / frames;
    if (!(t > previous)) continue;
    // One-sided velocities at a kink: the piece after it (the ease's convention); 0 at the ends,
    // where the hold begins, only if the ease itself stops there.
    keys.push({ t, s: fraction(ease.position(local), local), v: ease.velocity(local) * scale });
    previous = t;
  }
  if (end < frames && endVelocity !== 0 && t1 + JUMP_WIDTH < 1)
    keys.push({ t: t1 + JUMP_WIDTH, s: last, v: 0 });
  if (end < frames) keys.push({ t: 1, s: last, v: 0 });
  return keys;
}
