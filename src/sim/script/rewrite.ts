/**
 * Two-way editing: when the user drags or stretches a statement's bar on the timeline to
 * [newStart, newEnd] (frames), rewrite the numbers of that statement's timing and nothing else
 * of the text, keeping its kind of position (relative stays relative):
 *
 * - `from A to B` → `from newStart to newEnd`;
 * - `at N` → `at newStart`; `at += N` / `at -= N`, `with previous ± N`, `after previous ± N` →
 *   the same form with its offset moved by newStart − oldStart (a sign change flips += and -=);
 * - `for D` → `for newEnd − newStart`; `by F` → `by newEnd`;
 * - an instant that gains a duration gets ` for D`; a statement with no timing gets
 *   ` from newStart to newEnd` (or ` at newStart` for an instant);
 * - `accelerate until U, cruise, decelerate from D` (its bar is the cruise) → U = newStart,
 *   D = newEnd.
 *
 * Numbers are written with up to 6 decimals. Inside a repeat the first run is the one dragged.
 * Returns a typed failure (never throws) for a script that does not analyze, an index out of
 * range, a statement that never runs, or times that are not finite or end before they start.
 */
import type { SyntaxNode } from '@lezer/common';
import { childNamed, childrenNamed } from './syntax-nodes';
import { actionOf, analyzeScript, format } from './analyze';

export type RewriteResult =
  { readonly ok: true; readonly source: string } | { readonly ok: false; readonly reason: string };

interface Edit {
  readonly from: number;
  readonly to: number;
  readonly text: string;
}

export function rewriteStatementTiming(
  source: string,
  statementIndex: number,
  newStart: number,
  newEnd: number,
): RewriteResult {
  if (!Number.isFinite(newStart) || !Number.isFinite(newEnd)) {
    return { ok: false, reason: 'the new times must be finite numbers' };
  }
  if (newEnd < newStart) return { ok: false, reason: 'the new end is before the new start' };
  if (newStart < 0) return { ok: false, reason: 'the new start is before frame 0' };
  const analysis = analyzeScript(source);
  if (!analysis.ok)
    return { ok: false, reason: analysis.diagnostics[0]?.message ?? 'the script has errors' };
  const statement = analysis.statements[statementIndex];
  if (!statement)
    return {
      ok: false,
      reason: `no statement ${statementIndex} (the script has ${analysis.statements.length})`,
    };
  if (statement.start === null || statement.end === null) {
    return { ok: false, reason: 'the statement never runs (inside repeat 0)' };
  }
  let node: SyntaxNode | null = analysis.tree.resolveInner(statement.from, 1);
  while (node && !(node.name === 'Statement' && node.from === statement.from)) node = node.parent;
  const action = node ? actionOf(node) : null;
  if (!action) return { ok: false, reason: 'statement not found in the syntax tree' };

  const edits: Edit[] = [];
  const replace = (n: SyntaxNode, value: number) =>
    edits.push({ from: n.from, to: n.to, text: format(value) });
  const oldStart = statement.start;
  const delta = newStart - oldStart;

  if (action.name === 'Phases') {
    const [until, from] = childrenNamed(action, 'Expression');
    if (!until || !from) return { ok: false, reason: 'incomplete accelerate statement' };
    replace(until, newStart);
    replace(from, newEnd);
    return { ok: true, source: apply(source, edits) };
  }

  const timing = childNamed(action, 'Timing');
  if (!timing) {
    const text =
      newEnd > newStart
        ? ` from ${format(newStart)} to ${format(newEnd)}`
        : ` at ${format(newStart)}`;
    edits.push({ from: timingInsertionPoint(action), to: timingInsertionPoint(action), text });
    return { ok: true, source: apply(source, edits) };
  }
  const fromTo = childNamed(timing, 'FromTo');
  if (fromTo) {
    const [a, b] = childrenNamed(fromTo, 'Expression');
    if (!a || !b) return { ok: false, reason: 'incomplete from … to' };
    replace(a, newStart);
    replace(b, newEnd);
    return { ok: true, source: apply(source, edits) };
  }
  const position = childNamed(timing, 'Position');
  const forNode = childNamed(timing, 'For');
  const byNode = childNamed(timing, 'By');
  if (position) {
    const edit = rewritePosition(position, source, delta, newStart);
    if (edit) edits.push(edit);
  } else if (delta !== 0) {
    edits.push({ from: timing.from, to: timing.from, text: `at ${format(newStart)} ` });
  }
  if (forNode) {
    const d = childNamed(forNode, 'Expression');
    if (d) replace(d, newEnd - newStart);
  } else if (byNode) {
    const f = childNamed(byNode, 'Expression');
    if (f) replace(f, newEnd);
  } else if (newEnd > newStart) {
    edits.push({ from: timing.to, to: timing.to, text: ` for ${format(newEnd - newStart)}` });
  }
  return { ok: true, source: apply(source, edits) };
}

/** Where a timing clause goes in an action that has none: before its trailing options. */
function timingInsertionPoint(action: SyntaxNode): number {
  for (let child = action.firstChild; child; child = child.nextSibling) {
    if (child.name === 'Ease' || child.name === 'Method' || child.name === 'Step') {
      return child.prevSibling ? child.prevSibling.to : child.from;
    }
  }
  return action.to;
}

function rewritePosition(
  position: SyntaxNode,
  source: string,
  delta: number,
  newStart: number,
): Edit | null {
  const kind = position.firstChild;
  if (!kind) return null;
  const expression = childNamed(kind, 'Expression');
  const relative = (base: 'at' | 'with previous' | 'after previous', offset: number): string => {
    if (base === 'at') return offset >= 0 ? `at += ${format(offset)}` : `at -= ${format(-offset)}`;
    if (offset === 0) return base;
    return `${base} ${offset > 0 ? '+' : '-'} ${format(Math.abs(offset))}`;
  };
  switch (kind.name) {
    case 'AtTime':
      return expression
        ? { from: expression.from, to: expression.to, text: format(newStart) }
        : null;
    case 'AtAfter':
    case 'AtBefore': {
      // The old offset from the previous end is known from the old start: keep the base.
      const sign = kind.name === 'AtAfter' ? 1 : -1;
      const oldOffset = sign * offsetValue(expression, source);
      return { from: kind.from, to: kind.to, text: relative('at', oldOffset + delta) };
    }
    case 'WithPrevious':
    case 'AfterPrevious': {
      const offsetNode = childNamed(kind, 'Offset');
      let oldOffset = 0;
      if (offsetNode) {
        const sign =
          offsetNode.firstChild &&
          source.slice(offsetNode.firstChild.from, offsetNode.firstChild.to) === '-'
            ? -1
            : 1;
        oldOffset = sign * offsetValue(childNamed(offsetNode, 'Expression'), source);
      }
      return {
        from: kind.from,
        to: kind.to,
        text: relative(
          kind.name === 'WithPrevious' ? 'with previous' : 'after previous',
          oldOffset + delta,
        ),
      };
    }
  }
  return null;
}

/**
 * The number an offset expression stands for. Offsets are constants of the script; a literal is
 * read directly, any other expression (a `let` name, arithmetic) through a scratch analysis.
 */
function offsetValue(expression: SyntaxNode | null, source: string): number {
  if (!expression) return 0;
  const text = source.slice(expression.from, expression.to);
  const literal = Number(text);
  if (text.trim() !== '' && Number.isFinite(literal)) return literal;
  // Evaluate the expression with the script's constants: a label statement placed at it.
  const probe = `${source}\nlabel __offset_probe at ${text}\n`;
  const analysis = analyzeScript(probe);
  return analysis.labels.get('__offset_probe') ?? 0;
}

function apply(source: string, edits: readonly Edit[]): string {
  let out = source;
  for (const edit of [...edits].sort((a, b) => b.from - a.from)) {
    out = out.slice(0, edit.from) + edit.text + out.slice(edit.to);
  }
  return out;
}
