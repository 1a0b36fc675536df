/**
 * A user's height formula f(x, z), parsed by jsep (a small, well-kept JavaScript-expression
 * parser that returns an AST; nothing is ever passed to eval or Function — the text travels in
 * links) and evaluated by walking our own checked tree, with exact derivatives by second-order
 * forward-mode differentiation (jet.ts).
 *
 * Grammar: numbers (1, 2.5, 1e-3), the variables x and z, the constants pi and e, + − * / and ^
 * (power, right-associative and binding tighter than a leading minus: −x^2 = −(x²), as in
 * mathematics), parentheses, and the functions sin cos tan asin acos atan sinh cosh tanh exp
 * log (natural; ln too) sqrt abs (one argument) and pow atan2 hypot min max (two).
 * Errors are typed with the 0-based character position: a syntax error where jsep stopped; an
 * unknown name, a wrong argument count, or anything else JavaScript would accept (strings,
 * members, comparisons, commas between expressions) at the start of the offending part.
 * Evaluating outside a function's domain (log of a negative number) gives NaN, which the public
 * routines of the surface folder turn into a RangeError naming the point.
 */
import jsep from 'jsep';
import {
  addJets,
  binary,
  constantJet,
  divideJets,
  multiplyJets,
  negateJet,
  powerJets,
  subtractJets,
  unary,
  variableX,
  variableZ,
  type Jet,
} from './jet';

export type ExpressionNode =
  | { readonly type: 'number'; readonly value: number }
  | { readonly type: 'variable'; readonly name: 'x' | 'z' }
  | { readonly type: 'unary'; readonly operator: '-' | '+'; readonly argument: ExpressionNode }
  | {
      readonly type: 'binary';
      readonly operator: '+' | '-' | '*' | '/' | '^';
      readonly left: ExpressionNode;
      readonly right: ExpressionNode;
    }
  | { readonly type: 'call'; readonly name: string; readonly arguments: readonly ExpressionNode[] };

export interface ExpressionError {
  readonly message: string;
  /** 0-based character index into the text. */
  readonly position: number;
}

export type ParsedExpression =
  | { readonly ok: true; readonly tree: ExpressionNode; readonly text: string }
  | { readonly ok: false; readonly error: ExpressionError; readonly text: string };

type Unary = (v: number) => readonly [number, number, number];
const sq = (v: number) => v * v;

/** g, g′, g″ of each one-argument function. */
const UNARY: Readonly<Record<string, Unary>> = {
  sin: (v) => [Math.sin(v), Math.cos(v), -Math.sin(v)],
  cos: (v) => [Math.cos(v), -Math.sin(v), -Math.cos(v)],
  tan: (v) => {
    const t = Math.tan(v);
    return [t, 1 + t * t, 2 * t * (1 + t * t)];
  },
  asin: (v) => [Math.asin(v), 1 / Math.sqrt(1 - v * v), v / (1 - v * v) ** 1.5],
  acos: (v) => [Math.acos(v), -1 / Math.sqrt(1 - v * v), -v / (1 - v * v) ** 1.5],
  atan: (v) => [Math.atan(v), 1 / (1 + v * v), (-2 * v) / sq(1 + v * v)],
  sinh: (v) => [Math.sinh(v), Math.cosh(v), Math.sinh(v)],
  cosh: (v) => [Math.cosh(v), Math.sinh(v), Math.cosh(v)],
  tanh: (v) => {
    const t = Math.tanh(v);
    return [t, 1 - t * t, -2 * t * (1 - t * t)];
  },
  exp: (v) => {
    const e = Math.exp(v);
    return [e, e, e];
  },
  log: (v) => [Math.log(v), 1 / v, -1 / (v * v)],
  ln: (v) => [Math.log(v), 1 / v, -1 / (v * v)],
  sqrt: (v) => {
    const s = Math.sqrt(v);
    return [s, 0.5 / s, -0.25 / (s * v)];
  },
  // |v|: derivative sign(v) (0 at 0, the subgradient's midpoint), second derivative 0 a.e.
  abs: (v) => [Math.abs(v), Math.sign(v), 0],
};

type Binary = (a: number, b: number) => readonly [number, number, number, number, number, number];

/** g, g_a, g_b, g_aa, g_ab, g_bb of each two-argument function. */
const BINARY: Readonly<Record<string, Binary | 'pow'>> = {
  pow: 'pow',
  atan2: (y, x) => {
    const r2 = x * x + y * y;
    const r4 = r2 * r2;
    return [
      Math.atan2(y, x),
      x / r2,
      -y / r2,
      (-2 * x * y) / r4,
      (y * y - x * x) / r4,
      (2 * x * y) / r4,
    ];
  },
  hypot: (a, b) => {
    const r = Math.hypot(a, b);
    const r3 = r * r * r;
    return [r, a / r, b / r, (b * b) / r3, (-a * b) / r3, (a * a) / r3];
  },
  // One branch or the other (at a tie the first argument's derivatives).
  min: (a, b) => (a <= b ? [a, 1, 0, 0, 0, 0] : [b, 0, 1, 0, 0, 0]),
  max: (a, b) => (a >= b ? [a, 1, 0, 0, 0, 0] : [b, 0, 1, 0, 0, 0]),
};

export const EXPRESSION_FUNCTIONS: readonly string[] = [
  ...Object.keys(UNARY),
  ...Object.keys(BINARY),
];

// jsep is configured once for this grammar: ^ is power (right-associative, above * and /), and
// the JavaScript operators we do not evaluate are removed, so the parser itself reports them.
jsep.addBinaryOp('^', 11, true);
for (const op of [
  '||',
  '&&',
  '|',
  '&',
  '==',
  '!=',
  '===',
  '!==',
  '<',
  '>',
  '<=',
  '>=',
  '<<',
  '>>',
  '>>>',
  '%',
  '??',
]) {
  jsep.removeBinaryOp(op);
}
for (const op of ['!', '~']) jsep.removeUnaryOp(op);
jsep.removeLiteral('true');
jsep.removeLiteral('false');
jsep.removeLiteral('null');
jsep.removeLiteral('this');

// Start positions: jsep's nodes carry none, so hooks record where each token began. jsep runs
// 'after-token' on every path of gobbleToken but the numeric one, so numbers are read here too
// (by jsep's own gobbleNumericLiteral), which keeps every push matched by one pop.
interface Positioned {
  start?: number;
  /** Set when the token was a parenthesized group (its node already had an inner start). */
  parenthesized?: boolean;
}
const starts: number[] = [];
jsep.hooks.add('gobble-token', function (env) {
  starts.push(this.index);
  const code = this.code;
  if ((code >= 48 && code <= 57) || code === 46) {
    const literal = this.gobbleNumericLiteral();
    if (literal) env.node = literal;
  }
});
jsep.hooks.add('after-token', function (env) {
  const start = starts.pop();
  if (!env.node || start === undefined) return;
  const node = env.node as Positioned;
  if (node.start === undefined) node.start = start;
  else if (start < node.start) node.parenthesized = true;
});

const startOf = (node: jsep.Expression, fallback: number): number =>
  (node as Positioned).start ?? fallback;

class ExpressionSyntaxError extends Error {
  constructor(
    message: string,
    readonly position: number,
  ) {
    super(message);
  }
}

function convert(node: jsep.Expression, text: string, fallback: number): ExpressionNode {
  const at = startOf(node, fallback);
  switch (node.type) {
    case 'Literal': {
      const value = (node as jsep.Literal).value;
      if (typeof value !== 'number')
        throw new ExpressionSyntaxError('only numbers are allowed here', at);
      return { type: 'number', value };
    }
    case 'Identifier': {
      const name = (node as jsep.Identifier).name;
      if (name === 'x' || name === 'z') return { type: 'variable', name };
      if (name === 'pi' || name === 'PI') return { type: 'number', value: Math.PI };
      if (name === 'e') return { type: 'number', value: Math.E };
      if (name === 'y')
        throw new ExpressionSyntaxError('y is the height itself: write y = f(x, z) as f(x, z)', at);
      if (name in UNARY || name in BINARY) {
        throw new ExpressionSyntaxError(`${name} is a function: write ${name}(…)`, at);
      }
      throw new ExpressionSyntaxError(`unknown name "${name}" (the variables are x and z)`, at);
    }
    case 'UnaryExpression': {
      const unaryNode = node as jsep.UnaryExpression;
      const operator = unaryNode.operator;
      if (operator !== '-' && operator !== '+') {
        throw new ExpressionSyntaxError(`operator ${operator} is not allowed`, at);
      }
      return { type: 'unary', operator, argument: convert(unaryNode.argument, text, at + 1) };
    }
    case 'BinaryExpression': {
      const b = node as jsep.BinaryExpression;
      const operator = b.operator;
      if (!['+', '-', '*', '/', '^'].includes(operator)) {
        throw new ExpressionSyntaxError(`operator ${operator} is not allowed`, startOf(b.left, at));
      }
      const leftStart = startOf(b.left, at);
      // jsep binds a leading minus tighter than ^: (−x)^2. Mathematics reads −x^2 as −(x²); the
      // minus belongs to the power unless the text put it inside parentheses.
      if (
        operator === '^' &&
        b.left.type === 'UnaryExpression' &&
        !(b.left as Positioned).parenthesized &&
        ((b.left as jsep.UnaryExpression).operator === '-' ||
          (b.left as jsep.UnaryExpression).operator === '+')
      ) {
        const inner = b.left as jsep.UnaryExpression;
        const power: jsep.BinaryExpression = {
          type: 'BinaryExpression',
          operator: '^',
          left: inner.argument,
          right: b.right,
        };
        (power as Positioned).start = startOf(inner.argument, leftStart + 1);
        return {
          type: 'unary',
          operator: inner.operator as '-' | '+',
          argument: convert(power, text, leftStart + 1),
        };
      }
      return {
        type: 'binary',
        operator: operator as '+' | '-' | '*' | '/' | '^',
        left: convert(b.left, text, at),
        right: convert(b.right, text, at),
      };
    }
    case 'CallExpression': {
      const call = node as jsep.CallExpression;
      if (call.callee.type !== 'Identifier')
        throw new ExpressionSyntaxError('only named functions can be called', at);
      const name = (call.callee as jsep.Identifier).name;
      const arity = name in UNARY ? 1 : name in BINARY ? 2 : 0;
      if (arity === 0) {
        throw new ExpressionSyntaxError(
          `unknown function "${name}" (known: ${EXPRESSION_FUNCTIONS.join(', ')})`,
          at,
        );
      }
      if (call.arguments.length !== arity) {
        throw new ExpressionSyntaxError(
          `${name} takes ${arity} argument${arity > 1 ? 's' : ''}, got ${call.arguments.length}`,
          at,
        );
      }
      return { type: 'call', name, arguments: call.arguments.map((a) => convert(a, text, at)) };
    }
    case 'Compound': {
      const body = (node as jsep.Compound).body;
      const second = body[1];
      const position = second ? startOf(second, at) : at;
      throw new ExpressionSyntaxError('missing operator between two terms', position);
    }
    default:
      throw new ExpressionSyntaxError(`${node.type} is not allowed in a height formula`, at);
  }
}

/** Parses and checks a formula; never throws. */
export function parseExpression(text: string): ParsedExpression {
  if (text.trim() === '')
    return { ok: false, text, error: { message: 'the formula is empty', position: 0 } };
  try {
    starts.length = 0;
    const ast = jsep(text);
    return { ok: true, text, tree: convert(ast, text, 0) };
  } catch (error) {
    if (error instanceof ExpressionSyntaxError) {
      return { ok: false, text, error: { message: error.message, position: error.position } };
    }
    const e = error as { description?: string; index?: number; message?: string };
    return {
      ok: false,
      text,
      error: { message: e.description ?? e.message ?? 'syntax error', position: e.index ?? 0 },
    };
  } finally {
    starts.length = 0;
  }
}

/** f(x, z) of a checked tree. */
export function evaluateExpression(node: ExpressionNode, x: number, z: number): number {
  switch (node.type) {
    case 'number':
      return node.value;
    case 'variable':
      return node.name === 'x' ? x : z;
    case 'unary': {
      const v = evaluateExpression(node.argument, x, z);
      return node.operator === '-' ? -v : v;
    }
    case 'binary': {
      const a = evaluateExpression(node.left, x, z);
      const b = evaluateExpression(node.right, x, z);
      switch (node.operator) {
        case '+':
          return a + b;
        case '-':
          return a - b;
        case '*':
          return a * b;
        case '/':
          return a / b;
        case '^':
          return a ** b;
      }
      break;
    }
    case 'call': {
      const args = node.arguments.map((a) => evaluateExpression(a, x, z));
      const u = UNARY[node.name];
      if (u) return u(args[0]!)[0];
      const b = BINARY[node.name]!;
      return b === 'pow' ? args[0]! ** args[1]! : b(args[0]!, args[1]!)[0];
    }
  }
}

/** The jet [f, f_x, f_z, f_xx, f_xz, f_zz] at (x, z). */
export function differentiateExpression(node: ExpressionNode, x: number, z: number): Jet {
  switch (node.type) {
    case 'number':
      return constantJet(node.value);
    case 'variable':
      return node.name === 'x' ? variableX(x) : variableZ(z);
    case 'unary': {
      const a = differentiateExpression(node.argument, x, z);
      return node.operator === '-' ? negateJet(a) : a;
    }
    case 'binary': {
      const a = differentiateExpression(node.left, x, z);
      const b = differentiateExpression(node.right, x, z);
      switch (node.operator) {
        case '+':
          return addJets(a, b);
        case '-':
          return subtractJets(a, b);
        case '*':
          return multiplyJets(a, b);
        case '/':
          return divideJets(a, b);
        case '^':
          return powerJets(a, b);
      }
      break;
    }
    case 'call': {
      const args = node.arguments.map((a) => differentiateExpression(a, x, z));
      const u = UNARY[node.name];
      if (u) {
        const a = args[0]!;
        const [g, g1, g2] = u(a[0]);
        return unary(a, g, g1, g2);
      }
      const b = BINARY[node.name]!;
      const [p, q] = args as [Jet, Jet];
      if (b === 'pow') return powerJets(p, q);
      const [g, ga, gb, gaa, gab, gbb] = b(p[0], q[0]);
      return binary(p, q, g, ga, gb, gaa, gab, gbb);
    }
  }
}
