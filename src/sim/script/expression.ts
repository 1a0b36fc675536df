/**
 * Animated numbers of the motion script: pure expressions over numbers, the time variables and
 * named constants, evaluated with their exact derivative in time by forward-mode automatic
 * differentiation (dual numbers a + b·ε, ε² = 0), so an ease written as a formula gets exact
 * velocities. No eval, no Function, no host access: the only names are the ones below and the
 * script's own `let` constants and labels.
 *
 * Variables: `t` (normalized time of the statement's span, 0 … 1), `frame` (the frame number),
 * `s` (the actor's distance fraction along its path, where a statement allows it), `pi`, `e`.
 * Functions: sin cos tan asin acos atan atan2 sqrt abs sign floor ceil round min max pow exp log
 * lerp(a, b, x) clamp(x, lo, hi) smoothstep(lo, hi, x) mod(x, m).
 *
 * Bounded work: every node evaluated costs one step of a shared budget; an expression nested
 * deeper than `MAX_EXPRESSION_DEPTH` is refused when it is read. A result that is not finite
 * (1/0, sqrt(−1)) is an error naming the expression, never a NaN in the scene.
 */
import type { SyntaxNode } from '@lezer/common';
import { childNamed, childrenNamed } from './syntax-nodes';

export type Expression =
  | { readonly kind: 'number'; readonly value: number; readonly from: number; readonly to: number }
  | { readonly kind: 'variable'; readonly name: string; readonly from: number; readonly to: number }
  | {
      readonly kind: 'call';
      readonly name: string;
      readonly args: readonly Expression[];
      readonly from: number;
      readonly to: number;
    }
  | {
      readonly kind: 'unary';
      readonly operand: Expression;
      readonly from: number;
      readonly to: number;
    }
  | {
      readonly kind: 'binary';
      readonly operator: '+' | '-' | '*' | '/' | '^';
      readonly left: Expression;
      readonly right: Expression;
      readonly from: number;
      readonly to: number;
    };

export const MAX_EXPRESSION_DEPTH = 64;

export class ScriptError extends Error {
  constructor(
    message: string,
    readonly from: number,
    readonly to: number,
  ) {
    super(message);
  }
}

/** The step budget ran out: the whole compile stops here. */
export class BudgetError extends ScriptError {}

/** Read an `Expression` node of the syntax tree. */
export function readExpression(node: SyntaxNode, source: string, depth = 0): Expression {
  if (depth > MAX_EXPRESSION_DEPTH) {
    throw new ScriptError(
      `expression nested deeper than ${MAX_EXPRESSION_DEPTH} levels`,
      node.from,
      node.to,
    );
  }
  const inner = node.name === 'Expression' ? node.firstChild : node;
  if (!inner) throw new ScriptError('missing expression', node.from, node.to);
  const text = (n: SyntaxNode) => source.slice(n.from, n.to);
  const { from, to } = inner;
  switch (inner.name) {
    case 'Number': {
      const value = Number(text(inner));
      if (!Number.isFinite(value))
        throw new ScriptError(`number ${text(inner)} is out of range`, from, to);
      return { kind: 'number', value, from, to };
    }
    case 'VariableName':
      return { kind: 'variable', name: text(inner), from, to };
    case 'Parenthesized': {
      const child = childNamed(inner, 'Expression');
      if (!child) throw new ScriptError('empty parentheses', from, to);
      return readExpression(child, source, depth + 1);
    }
    case 'Unary': {
      const child = childNamed(inner, 'Expression');
      if (!child) throw new ScriptError('missing operand', from, to);
      return { kind: 'unary', operand: readExpression(child, source, depth + 1), from, to };
    }
    case 'Binary': {
      const [left, right] = childrenNamed(inner, 'Expression');
      if (!left || !right) throw new ScriptError('missing operand', from, to);
      let operator = '+';
      for (let child = inner.firstChild; child; child = child.nextSibling) {
        if (child.name !== 'Expression') operator = text(child).trim();
      }
      return {
        kind: 'binary',
        operator: operator as '+' | '-' | '*' | '/' | '^',
        left: readExpression(left, source, depth + 1),
        right: readExpression(right, source, depth + 1),
        from,
        to,
      };
    }
    case 'Call': {
      const name = childNamed(inner, 'FunctionName');
      const args = childrenNamed(inner, 'Expression').map((a) =>
        readExpression(a, source, depth + 1),
      );
      return { kind: 'call', name: name ? text(name) : '', args, from, to };
    }
    default:
      throw new ScriptError('not an expression', from, to);
  }
}

/** A value and its derivative in time. */
export interface Dual {
  readonly value: number;
  readonly slope: number;
}

export interface Budget {
  steps: number;
  readonly limit: number;
}

export type Scope = ReadonlyMap<string, Dual>;

const constant = (value: number): Dual => ({ value, slope: 0 });

/** Names that are never constants at compile time. */
export const TIME_VARIABLES: ReadonlySet<string> = new Set(['t', 'frame', 's']);

/** Whether an expression mentions any of the names. */
export function mentions(expression: Expression, names: ReadonlySet<string>): boolean {
  switch (expression.kind) {
    case 'number':
      return false;
    case 'variable':
      return names.has(expression.name);
    case 'call':
      return expression.args.some((a) => mentions(a, names));
    case 'unary':
      return mentions(expression.operand, names);
    case 'binary':
      return mentions(expression.left, names) || mentions(expression.right, names);
  }
}

const ARITY: Readonly<Record<string, number>> = {
  sin: 1,
  cos: 1,
  tan: 1,
  asin: 1,
  acos: 1,
  atan: 1,
  atan2: 2,
  sqrt: 1,
  abs: 1,
  sign: 1,
  floor: 1,
  ceil: 1,
  round: 1,
  min: -2,
  max: -2,
  pow: 2,
  exp: 1,
  log: 1,
  lerp: 3,
  clamp: 3,
  smoothstep: 3,
  mod: 2,
};

/** The names of the functions, for the docs and the editor's completion. */
export const FUNCTION_NAMES: readonly string[] = Object.keys(ARITY);

/** Evaluate with derivative; `context` names what the number is for, in error messages. */
export function evaluate(
  expression: Expression,
  scope: Scope,
  budget: Budget,
  context: string,
): Dual {
  budget.steps++;
  if (budget.steps > budget.limit) {
    throw new BudgetError(
      `the script needs more than ${budget.limit} steps to compile (a repeat or a sampling too large)`,
      expression.from,
      expression.to,
    );
  }
  const result = evaluateNode(expression, scope, budget, context);
  if (!Number.isFinite(result.value) || !Number.isFinite(result.slope)) {
    throw new ScriptError(
      `${context}: this expression is not a finite number here`,
      expression.from,
      expression.to,
    );
  }
  return result;
}

function evaluateNode(expression: Expression, scope: Scope, budget: Budget, context: string): Dual {
  switch (expression.kind) {
    case 'number':
      return constant(expression.value);
    case 'variable': {
      const value = scope.get(expression.name);
      if (value === undefined) {
        const hint = TIME_VARIABLES.has(expression.name)
          ? ` (${expression.name} is only defined in an animated number: ${context} must be a constant)`
          : '';
        throw new ScriptError(
          `unknown name '${expression.name}'${hint}`,
          expression.from,
          expression.to,
        );
      }
      return value;
    }
    case 'unary': {
      const a = evaluate(expression.operand, scope, budget, context);
      return { value: -a.value, slope: -a.slope };
    }
    case 'binary': {
      const a = evaluate(expression.left, scope, budget, context);
      const b = evaluate(expression.right, scope, budget, context);
      switch (expression.operator) {
        case '+':
          return { value: a.value + b.value, slope: a.slope + b.slope };
        case '-':
          return { value: a.value - b.value, slope: a.slope - b.slope };
        case '*':
          return { value: a.value * b.value, slope: a.slope * b.value + a.value * b.slope };
        case '/':
          return {
            value: a.value / b.value,
            slope: (a.slope * b.value - a.value * b.slope) / (b.value * b.value),
          };
        case '^':
          return power(a, b);
      }
      break;
    }
    case 'call':
      return call(expression, scope, budget, context);
  }
  throw new ScriptError('not an expression', 0, 0);
}

/** aᵇ with d/dt = b aᵇ⁻¹ a′ + aᵇ ln a · b′ (the second term only where b varies). */
function power(a: Dual, b: Dual): Dual {
  const value = Math.pow(a.value, b.value);
  let slope = b.value === 0 ? 0 : b.value * Math.pow(a.value, b.value - 1) * a.slope;
  if (b.slope !== 0) slope += value * Math.log(a.value) * b.slope;
  if (a.slope === 0 && b.slope === 0) slope = 0;
  return { value, slope };
}

function call(
  expression: Extract<Expression, { kind: 'call' }>,
  scope: Scope,
  budget: Budget,
  context: string,
): Dual {
  const { name } = expression;
  const arity = ARITY[name];
  if (arity === undefined || !Object.prototype.hasOwnProperty.call(ARITY, name)) {
    throw new ScriptError(
      `unknown function '${name}' (known: ${FUNCTION_NAMES.join(', ')})`,
      expression.from,
      expression.to,
    );
  }
  const count = expression.args.length;
  if (arity >= 0 ? count !== arity : count < -arity) {
    throw new ScriptError(
      `${name} takes ${arity >= 0 ? arity : `at least ${-arity}`} argument${Math.abs(arity) === 1 ? '' : 's'}, got ${count}`,
      expression.from,
      expression.to,
    );
  }
  const args = expression.args.map((a) => evaluate(a, scope, budget, context));
  const x = args[0]!;
  const chain = (value: number, derivative: number): Dual => ({
    value,
    slope: x.slope === 0 ? 0 : derivative * x.slope,
  });
  switch (name) {
    case 'sin':
      return chain(Math.sin(x.value), Math.cos(x.value));
    case 'cos':
      return chain(Math.cos(x.value), -Math.sin(x.value));
    case 'tan': {
      const c = Math.cos(x.value);
      return chain(Math.tan(x.value), 1 / (c * c));
    }
    case 'asin':
      return chain(Math.asin(x.value), 1 / Math.sqrt(1 - x.value * x.value));
    case 'acos':
      return chain(Math.acos(x.value), -1 / Math.sqrt(1 - x.value * x.value));
    case 'atan':
      return chain(Math.atan(x.value), 1 / (1 + x.value * x.value));
    case 'atan2': {
      const [y, z] = [args[0]!, args[1]!];
      const r2 = y.value * y.value + z.value * z.value;
      const slope =
        y.slope === 0 && z.slope === 0 ? 0 : (z.value * y.slope - y.value * z.slope) / r2;
      return { value: Math.atan2(y.value, z.value), slope };
    }
    case 'sqrt': {
      const r = Math.sqrt(x.value);
      return chain(r, 0.5 / r);
    }
    case 'abs':
      return chain(Math.abs(x.value), x.value < 0 ? -1 : 1);
    case 'sign':
      return constant(Math.sign(x.value));
    case 'floor':
      return constant(Math.floor(x.value));
    case 'ceil':
      return constant(Math.ceil(x.value));
    case 'round':
      return constant(Math.round(x.value));
    case 'exp': {
      const v = Math.exp(x.value);
      return chain(v, v);
    }
    case 'log':
      return chain(Math.log(x.value), 1 / x.value);
    case 'pow':
      return power(x, args[1]!);
    case 'mod': {
      const m = args[1]!;
      const q = Math.floor(x.value / m.value);
      return { value: x.value - q * m.value, slope: x.slope - q * m.slope };
    }
    case 'min':
      return args.reduce((best, a) => (a.value < best.value ? a : best));
    case 'max':
      return args.reduce((best, a) => (a.value > best.value ? a : best));
    case 'lerp': {
      const [a, b, u] = [args[0]!, args[1]!, args[2]!];
      return {
        value: a.value + (b.value - a.value) * u.value,
        slope: a.slope + (b.slope - a.slope) * u.value + (b.value - a.value) * u.slope,
      };
    }
    case 'clamp': {
      const [v, lo, hi] = [args[0]!, args[1]!, args[2]!];
      return v.value < lo.value ? lo : v.value > hi.value ? hi : v;
    }
    case 'smoothstep': {
      // Hermite 3u² − 2u³ of u = clamp((x − lo)/(hi − lo), 0, 1).
      const [lo, hi, v] = [args[0]!, args[1]!, args[2]!];
      const width = hi.value - lo.value;
      const raw = (v.value - lo.value) / width;
      if (raw <= 0 || raw >= 1 || !Number.isFinite(raw)) return constant(raw >= 1 ? 1 : 0);
      const rawSlope =
        ((v.slope - lo.slope) * width - (v.value - lo.value) * (hi.slope - lo.slope)) /
        (width * width);
      return { value: raw * raw * (3 - 2 * raw), slope: 6 * raw * (1 - raw) * rawSlope };
    }
  }
  throw new ScriptError(`unknown function '${name}'`, expression.from, expression.to);
}
