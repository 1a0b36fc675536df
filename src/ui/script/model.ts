/**
 * The Script panel's model (plain TypeScript, tested in Node): the sentence under the editor for
 * a compile (its errors with line:column, or what compiled and what is not supported yet), and
 * the statement at the cursor with its actor's object.
 */
import type { Scene } from '../../sim/scene';
import type { ScriptAnalysis, ScriptDiagnostic } from '../../sim/script';
import type { ApplyResult } from '../../sim/script/apply';
import type { StatementSelection } from './selection';

export function scriptMessages(
  text: string,
  applied: ApplyResult,
): { text: string; error: boolean; diagnostics: readonly ScriptDiagnostic[] } {
  if (!applied.ok) {
    return {
      text: `${applied.diagnostics.map((d) => d.message).join('\n')}\nThe scene keeps the last script that compiled.`,
      error: true,
      diagnostics: applied.diagnostics,
    };
  }
  if (text.trim() === '') return { text: 'No script.', error: false, diagnostics: [] };
  const notes = applied.result.diagnostics.map((d) => d.message);
  const count = applied.result.statements.length;
  return {
    text: [`Compiled: ${count} statement${count === 1 ? '' : 's'}.`, ...notes].join('\n'),
    error: false,
    diagnostics: applied.result.diagnostics,
  };
}

/** The statement whose range holds `offset` (else the last one before it) and its object. */
export function statementAt(
  analysis: ScriptAnalysis,
  offset: number,
  scene: Scene,
): StatementSelection {
  let found: ScriptAnalysis['statements'][number] | null = null;
  for (const statement of analysis.statements) if (statement.from <= offset) found = statement;
  if (found === null || found.to < offset - 1) {
    const line = analysis.statements.find((s) => s.from <= offset && offset <= s.to);
    if (line === undefined) return { index: null, objectId: null };
    found = line;
  }
  const binding = analysis.actors.find((a) => a.name === found.actor);
  const target = binding?.target ?? null;
  const object =
    target === null ? undefined : scene.objects.find((o) => o.name === target || o.id === target);
  return { index: found.index, objectId: object?.id ?? null };
}
