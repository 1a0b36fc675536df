/**
 * The motion script: a small actor-based language (the lecture's "Animation languages") compiled
 * to the scene model. See docs/script.md for the grammar and every statement.
 */
export type {
  ActionKind,
  ActorBinding,
  BindingKind,
  ScriptAnalysis,
  ScriptStatement,
  StatementRun,
} from './analyze';
export {
  analyzeScript,
  MAX_REPEAT,
  MAX_SCRIPT_LENGTH,
  parseScript,
  STEP_BUDGET,
  syntaxErrors,
} from './analyze';
export type { CompiledStatement, CompileResult } from './compile';
export { compileScript } from './compile';
export { FUNCTION_NAMES } from './expression';
export { highlighting } from './highlight';
export { parser } from './parser';
export type { RewriteResult } from './rewrite';
export { rewriteStatementTiming } from './rewrite';
export type { ScriptDiagnostic, SourcePosition } from './source-position';
export { positionAt } from './source-position';
