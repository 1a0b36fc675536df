/** Line and column (both from 1) of an offset in a script, for error messages. */
export interface SourcePosition {
  readonly line: number;
  readonly column: number;
}

export function positionAt(source: string, offset: number): SourcePosition {
  let line = 1;
  let lineStart = 0;
  const end = Math.min(Math.max(offset, 0), source.length);
  for (let i = 0; i < end; i++) {
    if (source.charCodeAt(i) === 10) {
      line++;
      lineStart = i + 1;
    }
  }
  return { line, column: end - lineStart + 1 };
}

/** A problem at a place of the script: an error stops the compile; 'unsupported' skips a statement. */
export interface ScriptDiagnostic {
  readonly severity: 'error' | 'unsupported' | 'warning';
  readonly from: number;
  readonly to: number;
  readonly line: number;
  readonly column: number;
  readonly message: string;
}

export function diagnostic(
  source: string,
  severity: ScriptDiagnostic['severity'],
  from: number,
  to: number,
  message: string,
): ScriptDiagnostic {
  const { line, column } = positionAt(source, from);
  return { severity, from, to, line, column, message: `${line}:${column}: ${message}` };
}
