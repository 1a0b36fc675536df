/** Line and column (both from 1) of an offset in a script, for error messages. */
export interface SourcePosition {
  readonly line: number;
  readonly column: number;
}

// Line starts of the last source asked about: statements ask many times about one script.
let indexed: { source: string; starts: number[] } | null = null;

export function positionAt(source: string, offset: number): SourcePosition {
  if (indexed === null || indexed.source !== source) {
    const starts = [0];
    for (let i = 0; i < source.length; i++) if (source.charCodeAt(i) === 10) starts.push(i + 1);
    indexed = { source, starts };
  }
  const { starts } = indexed;
  const end = Math.min(Math.max(offset, 0), source.length);
  let low = 0;
  let high = starts.length - 1;
  while (low < high) {
    const middle = (low + high + 1) >> 1;
    if (starts[middle]! <= end) low = middle;
    else high = middle - 1;
  }
  return { line: low + 1, column: end - starts[low]! + 1 };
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
