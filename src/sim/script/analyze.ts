/**
 * The first half of compiling a motion script, independent of any scene: parse (Lezer), read
 * every statement, and resolve its time span with the script's relative timing — the part the
 * timeline bars and `rewriteStatementTiming` need.
 *
 * Timing (GSAP's position parameter, in frames): the script and every `sequence` and actor
 * block are sequences — a statement starts where the previous one ended unless told otherwise;
 * in a `parallel` block every statement starts at the block's start. A statement may say
 * `at N` (absolute; labels and `let` constants are names in N), `at += N` / `at -= N` (N after /
 * before the previous end), `with previous ± N` (the previous start), `after previous ± N`;
 * its span is `from A to B` (absolute), `for D` (a duration), `by F` (ends at frame F), or an
 * instant. A block spans its statements; `repeat N { … }` is a sequence of N copies.
 *
 * Bounded work: all work (statements, repeat iterations, expression nodes, samples) counts
 * against `STEP_BUDGET`; a script that would exceed it is rejected with an error at the place
 * where it ran out (the runaway `repeat 1000 { repeat 1000 { … } }` stops after 100,000
 * steps). The same script always gives the same result (no clock, no randomness).
 */
import type { SyntaxNode, Tree } from '@lezer/common';
import { childNamed, childrenNamed } from './syntax-nodes';
import {
  BudgetError,
  evaluate,
  mentions,
  readExpression,
  ScriptError,
  TIME_VARIABLES,
  type Budget,
  type Dual,
  type Expression,
} from './expression';
import { parser } from './parser';
import { diagnostic, positionAt, type ScriptDiagnostic } from './source-position';

/** Work units one compile may spend (statements, iterations, expression nodes, samples). */
export const STEP_BUDGET = 100_000;
/** Largest `repeat` count. */
export const MAX_REPEAT = 1000;
/** Longest script accepted (characters): a storyboard, not a data file. */
export const MAX_SCRIPT_LENGTH = 100_000;
/** Most syntax errors reported (the first is the one to fix). */
const MAX_SYNTAX_ERRORS = 20;

export type ActionKind =
  | 'follow'
  | 'phases'
  | 'turn'
  | 'face'
  | 'look-along-path'
  | 'look-at'
  | 'morph'
  | 'wait'
  | 'trail'
  | 'orient';

export type BindingKind = 'object' | 'camera' | 'shape';

export interface ActorBinding {
  readonly name: string;
  readonly kind: BindingKind;
  /** The scene name or id in the declaration's string. */
  readonly target: string;
  readonly from: number;
  readonly to: number;
}

export type EaseSpec =
  | { readonly kind: 'linear' }
  | { readonly kind: 'sine' }
  | { readonly kind: 'css'; readonly points: readonly [number, number, number, number] }
  | {
      readonly kind: 'formula';
      readonly expression: Expression;
      readonly scope: ReadonlyMap<string, Dual>;
    };

/** What one run of a statement does (a statement in a repeat runs several times). */
export type Effect =
  | { readonly kind: 'follow'; readonly curve: number | string; readonly ease: EaseSpec | null }
  | {
      readonly kind: 'phases';
      readonly until: number;
      readonly decelerateFrom: number;
      readonly smooth: boolean;
    }
  | {
      readonly kind: 'turn' | 'face';
      readonly angles: readonly [Expression, Expression, Expression];
      readonly scope: ReadonlyMap<string, Dual>;
      readonly animated: boolean;
      readonly method: string | null;
      readonly step: number | null;
    }
  | { readonly kind: 'look-along-path' }
  | { readonly kind: 'look-at'; readonly target: string }
  | { readonly kind: 'morph'; readonly fromShape: string; readonly toShape: string }
  | { readonly kind: 'wait' }
  | { readonly kind: 'trail'; readonly on: boolean }
  | { readonly kind: 'orient'; readonly frame: string };

export interface StatementRun {
  readonly start: number;
  readonly end: number;
  readonly effect: Effect;
}

export interface ScriptStatement {
  /** Position among the script's statements in source order (what the rewrite takes). */
  readonly index: number;
  readonly kind: ActionKind;
  /** The actor it applies to (null when none could be found: an error says so). */
  readonly actor: string | null;
  /** Source range of the whole statement. */
  readonly from: number;
  readonly to: number;
  readonly line: number;
  readonly column: number;
  /** Span of its first run in frames (null if it never runs: inside `repeat 0`). */
  readonly start: number | null;
  readonly end: number | null;
  /** Every run (several inside a repeat). */
  readonly runs: readonly StatementRun[];
}

export interface ScriptAnalysis {
  readonly tree: Tree;
  /** Errors stop the compile; 'unsupported' and 'warning' do not. */
  readonly diagnostics: readonly ScriptDiagnostic[];
  readonly ok: boolean;
  readonly statements: readonly ScriptStatement[];
  readonly actors: readonly ActorBinding[];
  readonly labels: ReadonlyMap<string, number>;
  readonly settings: {
    readonly frames: number | null;
    readonly fps: number | null;
    readonly from: number;
    readonly to: number;
  };
  /** The latest end of any statement or label, in frames. */
  readonly duration: number;
}

const RESERVED = new Set(['t', 'frame', 's', 'pi', 'e']);

interface Container {
  readonly mode: 'sequence' | 'parallel';
  readonly start: number;
  previousStart: number;
  previousEnd: number;
  end: number;
  readonly actor: string | null;
}

interface MutableStatement {
  index: number;
  kind: ActionKind;
  actor: string | null;
  from: number;
  to: number;
  line: number;
  column: number;
  runs: StatementRun[];
}

const ACTION_KINDS: Readonly<Record<string, ActionKind>> = {
  Follow: 'follow',
  Phases: 'phases',
  Turn: 'turn',
  Face: 'face',
  Look: 'look-along-path',
  Morph: 'morph',
  Wait: 'wait',
  Trail: 'trail',
  Orient: 'orient',
};

export function parseScript(source: string): Tree {
  return parser.parse(source);
}

/** Syntax errors of a parse, with line and column. */
export function syntaxErrors(tree: Tree, source: string): ScriptDiagnostic[] {
  const out: ScriptDiagnostic[] = [];
  tree.iterate({
    enter(node) {
      if (node.type.isError) pushSyntaxError(out, node.from, node.to, source);
    },
  });
  return out;
}

/** The text after an error, up to 20 characters of its next word (sticky: read in place). */
const NEXT_WORD = /\s*(\S{1,20})/y;

function pushSyntaxError(out: ScriptDiagnostic[], from: number, to: number, source: string): void {
  if (out.length >= MAX_SYNTAX_ERRORS) return;
  NEXT_WORD.lastIndex = from;
  const rest = NEXT_WORD.exec(source);
  const message =
    from >= source.length || !rest
      ? 'unexpected end of script (a statement or block is not finished)'
      : `unexpected '${rest[1]}'`;
  const at = from + (rest ? rest[0].length - rest[1]!.length : 0);
  out.push(diagnostic(source, 'error', at, Math.max(to, at + (rest?.[1]?.length ?? 0)), message));
}

/** Parse the script and resolve every statement's time span; never throws for any string. */
export function analyzeScript(source: string): ScriptAnalysis {
  const text = source.length > MAX_SCRIPT_LENGTH ? source.slice(0, MAX_SCRIPT_LENGTH) : source;
  const tree = parseScript(text);
  const diagnostics: ScriptDiagnostic[] = [];
  const empty = {
    tree,
    statements: [],
    actors: [],
    labels: new Map<string, number>(),
    settings: { frames: null, fps: null, from: 0, to: 0 },
    duration: 0,
  };
  if (source.length > MAX_SCRIPT_LENGTH) {
    diagnostics.push(
      diagnostic(text, 'error', 0, 0, `the script is longer than ${MAX_SCRIPT_LENGTH} characters`),
    );
    return { ...empty, diagnostics, ok: false };
  }
  // One walk finds the syntax errors and the statements (in source order, with their lines).
  const syntax: ScriptDiagnostic[] = [];
  const statements: MutableStatement[] = [];
  const byOffset = new Map<number, MutableStatement>();
  tree.iterate({
    enter(node) {
      const type = node.type;
      if (type.isError) {
        pushSyntaxError(syntax, node.from, node.to, text);
        return;
      }
      if (type.name !== 'Statement' || syntax.length > 0) return;
      const action = actionOf(node.node);
      const { line, column } = positionAt(text, node.from);
      const statement: MutableStatement = {
        index: statements.length,
        kind: action ? kindOf(action) : 'wait',
        actor: null,
        from: node.from,
        to: node.to,
        line,
        column,
        runs: [],
      };
      statements.push(statement);
      byOffset.set(node.from, statement);
    },
  });
  if (syntax.length > 0) return { ...empty, diagnostics: syntax, ok: false };

  const budget: Budget = { steps: 0, limit: STEP_BUDGET };
  const scope = new Map<string, Dual>([
    ['pi', { value: Math.PI, slope: 0 }],
    ['e', { value: Math.E, slope: 0 }],
  ]);
  // What a statement sees of the scope is a copy as it stands then; the copy is shared by the
  // statements between two definitions.
  let snapshot: ReadonlyMap<string, Dual> | null = null;
  const scopeNow = (): ReadonlyMap<string, Dual> => (snapshot ??= new Map(scope));
  const define = (name: string, value: Dual) => {
    scope.set(name, value);
    snapshot = null;
  };
  const actors: ActorBinding[] = [];
  const labels = new Map<string, number>();
  const settings = { frames: null as number | null, fps: null as number | null, from: 0, to: 0 };
  let duration = 0;
  const slice = (n: SyntaxNode) => text.slice(n.from, n.to);

  // A constant's value never changes once known (names are defined once, before use), so each
  // expression is evaluated once however often a repeat runs it.
  const constants = new Map<number, number>();
  const constantOf = (node: SyntaxNode | null, context: string, parent: SyntaxNode): number => {
    if (!node) throw new ScriptError(`${context}: missing number`, parent.from, parent.to);
    const known = constants.get(node.from);
    if (known !== undefined) {
      spend(node);
      return known;
    }
    const value = evaluate(readExpression(node, text), scope, budget, context).value;
    constants.set(node.from, value);
    return value;
  };
  const childrenCache = new Map<number, SyntaxNode[]>();
  const childrenOf = (parent: SyntaxNode): SyntaxNode[] => {
    let list = childrenCache.get(parent.from);
    if (!list) {
      list = [];
      for (let node = parent.firstChild; node; node = node.nextSibling) list.push(node);
      childrenCache.set(parent.from, list);
    }
    return list;
  };

  const defaultStart = (c: Container) => (c.mode === 'sequence' ? c.previousEnd : c.start);

  interface PositionPlan {
    readonly kind: string;
    readonly node: SyntaxNode;
    readonly expression: SyntaxNode | null;
    readonly offset: {
      readonly node: SyntaxNode;
      readonly expression: SyntaxNode | null;
      readonly negative: boolean;
    } | null;
  }
  const positionPlans = new Map<number, PositionPlan | null>();
  const positionPlan = (node: SyntaxNode | null): PositionPlan | null => {
    if (!node) return null;
    if (positionPlans.has(node.from)) return positionPlans.get(node.from)!;
    const position = node.firstChild;
    let plan: PositionPlan | null = null;
    if (position) {
      const o = childNamed(position, 'Offset');
      plan = {
        kind: position.name,
        node: position,
        expression: childNamed(position, 'Expression'),
        offset: o
          ? {
              node: o,
              expression: childNamed(o, 'Expression'),
              negative: slice(o).trimStart().startsWith('-'),
            }
          : null,
      };
    }
    positionPlans.set(node.from, plan);
    return plan;
  };

  const resolvePosition = (node: SyntaxNode | null, c: Container): number =>
    resolvePlan(positionPlan(node), c);

  const resolvePlan = (plan: PositionPlan | null, c: Container): number => {
    if (!plan) return defaultStart(c);
    const amount = () => constantOf(plan.expression, 'a time', plan.node);
    const offset = () => {
      const o = plan.offset;
      if (!o) return 0;
      const value = constantOf(o.expression, 'an offset', o.node);
      return o.negative ? -value : value;
    };
    switch (plan.kind) {
      case 'AtTime':
        return amount();
      case 'AtAfter':
        return c.previousEnd + amount();
      case 'AtBefore':
        return c.previousEnd - amount();
      case 'WithPrevious':
        return c.previousStart + offset();
      case 'AfterPrevious':
        return c.previousEnd + offset();
    }
    return defaultStart(c);
  };

  const place = (c: Container, start: number, end: number, node: SyntaxNode) => {
    if (start < 0)
      throw new ScriptError(`starts at frame ${format(start)}, before frame 0`, node.from, node.to);
    if (end < start) {
      throw new ScriptError(
        `ends at frame ${format(end)}, before it starts (${format(start)})`,
        node.from,
        node.to,
      );
    }
    c.previousStart = start;
    c.previousEnd = end;
    c.end = Math.max(c.end, end);
    duration = Math.max(duration, end);
  };

  const spend = (node: SyntaxNode, units = 1) => {
    budget.steps += units;
    if (budget.steps > budget.limit) {
      throw new BudgetError(
        `the script needs more than ${budget.limit} steps to compile (a repeat or a sampling too large)`,
        node.from,
        node.to,
      );
    }
  };

  const blocks = new Map<number, SyntaxNode | null>();
  const block = (node: SyntaxNode, c: Container) => {
    let body = blocks.get(node.from);
    if (body === undefined) {
      body = childNamed(node, 'Block');
      blocks.set(node.from, body);
    }
    if (body) items(body, c);
  };

  const container = (mode: Container['mode'], start: number, actor: string | null): Container => ({
    mode,
    start,
    previousStart: start,
    previousEnd: start,
    end: start,
    actor,
  });

  const items = (parent: SyntaxNode, c: Container) => {
    for (const node of childrenOf(parent)) {
      spend(node);
      try {
        item(node, c);
      } catch (error) {
        if (!(error instanceof ScriptError) || error instanceof BudgetError) throw error;
        diagnostics.push(diagnostic(text, 'error', error.from, error.to, error.message));
      }
    }
  };

  const item = (node: SyntaxNode, c: Container) => {
    switch (node.name) {
      case 'Setting': {
        const [framesNode, fpsNode] = childrenNamed(node, 'Expression');
        const frames = constantOf(framesNode ?? null, 'the number of frames', node);
        if (!(Number.isInteger(frames) && frames >= 1)) {
          throw new ScriptError(
            `frames must be a whole number ≥ 1, got ${format(frames)}`,
            node.from,
            node.to,
          );
        }
        settings.frames = frames;
        if (fpsNode) {
          const fps = constantOf(fpsNode, 'frames per second', node);
          if (!(fps > 0))
            throw new ScriptError(`fps must be positive, got ${format(fps)}`, node.from, node.to);
          settings.fps = fps;
        }
        settings.from = node.from;
        settings.to = node.to;
        return;
      }
      case 'ActorDecl': {
        const nameNode = childNamed(node, 'ActorName');
        const name = nameNode ? slice(nameNode) : '';
        const kindNode = childNamed(node, 'BindingKind');
        const target = unquote(
          childNamed(node, 'String') ? slice(childNamed(node, 'String')!) : '""',
        );
        if (actors.some((a) => a.name === name)) {
          throw new ScriptError(`actor ${name} is declared twice`, node.from, node.to);
        }
        actors.push({
          name,
          kind: (kindNode ? slice(kindNode) : 'object') as BindingKind,
          target,
          from: node.from,
          to: node.to,
        });
        return;
      }
      case 'LetDecl': {
        const nameNode = childNamed(node, 'VariableName');
        const name = nameNode ? slice(nameNode) : '';
        if (RESERVED.has(name) || scope.has(name)) {
          throw new ScriptError(
            `'${name}' is ${RESERVED.has(name) ? 'a reserved name' : 'already defined'}`,
            node.from,
            node.to,
          );
        }
        define(name, {
          value: constantOf(childNamed(node, 'Expression'), `let ${name}`, node),
          slope: 0,
        });
        return;
      }
      case 'LabelDecl': {
        const nameNode = childNamed(node, 'LabelName');
        const name = nameNode ? slice(nameNode) : '';
        if (RESERVED.has(name) || scope.has(name)) {
          throw new ScriptError(
            `'${name}' is ${RESERVED.has(name) ? 'a reserved name' : 'already defined'}`,
            node.from,
            node.to,
          );
        }
        const at = resolvePosition(childNamed(node, 'Position'), c);
        labels.set(name, at);
        define(name, { value: at, slope: 0 });
        duration = Math.max(duration, at);
        return;
      }
      case 'ActorBlock': {
        const nameNode = childNamed(node, 'ActorName');
        const name = nameNode ? slice(nameNode) : '';
        if (!actors.some((a) => a.name === name)) {
          throw new ScriptError(
            `unknown actor ${name} (declare it: actor ${name} is object "…")`,
            node.from,
            nameNode?.to ?? node.to,
          );
        }
        const start = defaultStart(c);
        const inner = container('sequence', start, name);
        block(node, inner);
        place(c, start, inner.end, node);
        return;
      }
      case 'Sequence':
      case 'Parallel': {
        const start = resolvePosition(childNamed(node, 'Position'), c);
        const inner = container(node.name === 'Sequence' ? 'sequence' : 'parallel', start, c.actor);
        block(node, inner);
        place(c, start, inner.end, node);
        return;
      }
      case 'Repeat': {
        const count = constantOf(childNamed(node, 'Expression'), 'the repeat count', node);
        if (!(Number.isInteger(count) && count >= 0 && count <= MAX_REPEAT)) {
          throw new ScriptError(
            `repeat needs a whole number from 0 to ${MAX_REPEAT}, got ${format(count)}`,
            node.from,
            node.to,
          );
        }
        const start = defaultStart(c);
        const inner = container('sequence', start, c.actor);
        for (let i = 0; i < count; i++) {
          spend(node);
          block(node, inner);
        }
        place(c, start, inner.end, node);
        return;
      }
      case 'Statement':
        statement(node, c);
        return;
      default:
        return; // ";" and comments
    }
  };

  interface TimingPlan {
    readonly fromTo: readonly [SyntaxNode | null, SyntaxNode | null, SyntaxNode] | null;
    readonly position: PositionPlan | null;
    readonly duration: { readonly expression: SyntaxNode | null; readonly node: SyntaxNode } | null;
    readonly by: { readonly expression: SyntaxNode | null; readonly node: SyntaxNode } | null;
  }
  interface StatementPlan {
    readonly prefix: SyntaxNode | null;
    readonly prefixName: string | null;
    readonly action: SyntaxNode;
    readonly effect: Effect;
    readonly timing: TimingPlan | null;
  }
  // The syntax of a statement is read once; a repeat only does the arithmetic again.
  const plans = new Map<number, StatementPlan>();
  const planOf = (node: SyntaxNode): StatementPlan => {
    const known = plans.get(node.from);
    if (known) return known;
    const prefix = childNamed(node, 'ActorName');
    const action = actionOf(node);
    if (!action) throw new ScriptError('missing action', node.from, node.to);
    const timingNode = childNamed(action, 'Timing');
    let timing: TimingPlan | null = null;
    if (timingNode) {
      const fromTo = childNamed(timingNode, 'FromTo');
      const forNode = childNamed(timingNode, 'For');
      const byNode = childNamed(timingNode, 'By');
      const [a, b] = fromTo ? childrenNamed(fromTo, 'Expression') : [];
      timing = {
        fromTo: fromTo ? [a ?? null, b ?? null, fromTo] : null,
        position: positionPlan(childNamed(timingNode, 'Position')),
        duration: forNode ? { expression: childNamed(forNode, 'Expression'), node: forNode } : null,
        by: byNode ? { expression: childNamed(byNode, 'Expression'), node: byNode } : null,
      };
    }
    const plan: StatementPlan = {
      prefix,
      prefixName: prefix ? slice(prefix) : null,
      action,
      effect: effectOf(action),
      timing,
    };
    plans.set(node.from, plan);
    return plan;
  };

  const statement = (node: SyntaxNode, c: Container) => {
    const record = byOffset.get(node.from)!;
    const plan = planOf(node);
    let actor = plan.prefixName ?? c.actor;
    if (actor === null && actors.length === 1) actor = actors[0]!.name;
    if (actor === null) {
      throw new ScriptError(
        actors.length === 0
          ? 'no actor: declare one first (actor Ball is object "Ball")'
          : 'which actor? write Actor: before the statement, or put it in an actor block',
        node.from,
        node.to,
      );
    }
    if (!actors.some((a) => a.name === actor)) {
      throw new ScriptError(`unknown actor ${actor}`, node.from, plan.prefix?.to ?? node.to);
    }
    record.actor = actor;
    const { action, effect } = plan;
    let start: number;
    let end: number;
    if (effect.kind === 'phases') {
      start = effect.until;
      end = effect.decelerateFrom;
      if (end < start) {
        throw new ScriptError(
          `decelerate from ${format(end)} comes before accelerate until ${format(start)}`,
          action.from,
          action.to,
        );
      }
    } else {
      [start, end] = span(plan.timing, c);
    }
    if (effect.kind === 'follow' && !(end > start)) {
      throw new ScriptError(
        'follow needs a span: from A to B, for D or by F',
        action.from,
        action.to,
      );
    }
    if (effect.kind === 'phases') {
      // Phases sit inside their follow's span; they do not move the sequence on.
      duration = Math.max(duration, end);
    } else {
      place(c, start, end, node);
    }
    record.runs.push({ start, end, effect });
  };

  const span = (timing: TimingPlan | null, c: Container): [number, number] => {
    if (!timing) {
      const at = defaultStart(c);
      return [at, at];
    }
    if (timing.fromTo) {
      const [a, b, node] = timing.fromTo;
      return [constantOf(a, 'a start frame', node), constantOf(b, 'an end frame', node)];
    }
    const start = resolvePlan(timing.position, c);
    if (timing.duration) {
      const d = constantOf(timing.duration.expression, 'a duration', timing.duration.node);
      if (d < 0) {
        throw new ScriptError(
          `a duration cannot be negative (${format(d)})`,
          timing.duration.node.from,
          timing.duration.node.to,
        );
      }
      return [start, start + d];
    }
    if (timing.by) return [start, constantOf(timing.by.expression, 'an end frame', timing.by.node)];
    return [start, start];
  };

  const effectOf = (action: SyntaxNode): Effect => {
    switch (action.name) {
      case 'Follow': {
        const ref = childNamed(action, 'CurveRef');
        const numberNode = ref ? childNamed(ref, 'Number') : null;
        const stringNode = ref ? childNamed(ref, 'String') : null;
        const curve = numberNode
          ? Number(slice(numberNode))
          : unquote(stringNode ? slice(stringNode) : '""');
        return { kind: 'follow', curve, ease: easeOf(childNamed(action, 'Ease')) };
      }
      case 'Phases': {
        const [u, d] = childrenNamed(action, 'Expression');
        const smooth = childNamed(action, 'smoothly') !== null;
        return {
          kind: 'phases',
          until: constantOf(u ?? null, 'accelerate until', action),
          decelerateFrom: constantOf(d ?? null, 'decelerate from', action),
          smooth,
        };
      }
      case 'Turn':
      case 'Face': {
        const vector = childNamed(action, 'Vector');
        const parts = vector
          ? childrenNamed(vector, 'Expression').map((e) => readExpression(e, text))
          : [];
        if (parts.length !== 3)
          throw new ScriptError(
            'an orientation needs three angles (x, y, z) in degrees',
            action.from,
            action.to,
          );
        const angles = parts as unknown as [Expression, Expression, Expression];
        const animated = angles.some((a) => mentions(a, TIME_VARIABLES));
        const methodNode = childNamed(action, 'Method');
        const stepNode = childNamed(action, 'Step');
        const step = stepNode
          ? constantOf(childNamed(stepNode, 'Expression'), 'the sampling step', stepNode)
          : null;
        if (step !== null && !(step >= 0.5)) {
          throw new ScriptError(
            `every needs a step of at least 0.5 frames, got ${format(step)}`,
            stepNode!.from,
            stepNode!.to,
          );
        }
        if (!animated) {
          for (const a of angles) evaluate(a, scope, budget, 'an angle'); // constants: report errors here
        }
        return {
          kind: action.name === 'Turn' ? 'turn' : 'face',
          angles,
          scope: scopeNow(),
          animated,
          method: methodNode ? slice(methodNode) : null,
          step,
        };
      }
      case 'Look': {
        const at = childNamed(action, 'LookAt');
        if (at) {
          const target = childNamed(at, 'ActorName');
          return { kind: 'look-at', target: target ? slice(target) : '' };
        }
        return { kind: 'look-along-path' };
      }
      case 'Morph': {
        const [a, b] = childrenNamed(action, 'ShapeName');
        return { kind: 'morph', fromShape: a ? slice(a) : '', toShape: b ? slice(b) : '' };
      }
      case 'Trail':
        return { kind: 'trail', on: childNamed(action, 'on') !== null };
      case 'Orient': {
        const frame = childNamed(action, 'FrameName');
        return { kind: 'orient', frame: frame ? slice(frame) : '' };
      }
      default:
        return { kind: 'wait' };
    }
  };

  const easeOf = (node: SyntaxNode | null): EaseSpec | null => {
    if (!node) return null;
    const name = childNamed(node, 'EaseName');
    if (name) return slice(name) === 'sine' ? { kind: 'sine' } : { kind: 'linear' };
    const css = childNamed(node, 'CssEase');
    if (css) {
      const values = childrenNamed(css, 'Expression').map((e) =>
        constantOf(e, 'a cubic-bezier coordinate', css),
      );
      return { kind: 'css', points: values as unknown as [number, number, number, number] };
    }
    const formula = childNamed(node, 'EaseFormula');
    const expression = formula ? childNamed(formula, 'Expression') : null;
    if (!formula || !expression)
      throw new ScriptError('ease needs linear, sine, css(…) or = formula', node.from, node.to);
    return { kind: 'formula', expression: readExpression(expression, text), scope: scopeNow() };
  };

  try {
    items(tree.topNode, container('sequence', 0, null));
  } catch (error) {
    if (!(error instanceof BudgetError)) throw error;
    diagnostics.push(diagnostic(text, 'error', error.from, error.to, error.message));
  }
  diagnostics.sort((a, b) => a.from - b.from);
  const resolved: ScriptStatement[] = statements.map((s) => ({
    index: s.index,
    kind: s.kind,
    actor: s.actor,
    from: s.from,
    to: s.to,
    line: s.line,
    column: s.column,
    runs: s.runs,
    start: s.runs[0]?.start ?? null,
    end: s.runs[0]?.end ?? null,
  }));
  return {
    tree,
    diagnostics,
    ok: !diagnostics.some((d) => d.severity === 'error'),
    statements: resolved,
    actors,
    labels,
    settings,
    duration,
  };
}

/** The action node of a Statement (its one child that is not the actor prefix). */
export function actionOf(statement: SyntaxNode): SyntaxNode | null {
  for (let child = statement.firstChild; child; child = child.nextSibling) {
    if (child.name in ACTION_KINDS) return child;
  }
  return null;
}

function kindOf(action: SyntaxNode): ActionKind {
  if (action.name === 'Look') return childNamed(action, 'LookAt') ? 'look-at' : 'look-along-path';
  return ACTION_KINDS[action.name] ?? 'wait';
}

/** The text of a string literal (JSON escapes; anything else is taken as written). */
function unquote(literal: string): string {
  try {
    const value: unknown = JSON.parse(literal);
    if (typeof value === 'string') return value;
  } catch {
    // not JSON: fall through
  }
  return literal.slice(1, -1);
}

/** A frame number as the script writes it: up to 6 decimals, no trailing zeros. */
export function format(value: number): string {
  if (!Number.isFinite(value)) return String(value);
  const rounded = Math.round(value * 1e6) / 1e6;
  return String(Object.is(rounded, -0) ? 0 : rounded);
}
