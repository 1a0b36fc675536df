/**
 * The statement bars' model (plain TypeScript, tested in Node): one bar per statement of the
 * scene's script that runs, placed by its frames on the timeline's width, and the frames a drag
 * or a stretch of a bar gives (whole frames, clamped to the timeline; a bar keeps its length when
 * moved, and at least 0 frames when stretched).
 */
import { analyzeScript } from '../../sim/script';

export interface StatementBar {
  readonly index: number;
  readonly label: string;
  readonly line: number;
  readonly start: number;
  readonly end: number;
  /** Left edge and width as fractions of the timeline. */
  readonly left: number;
  readonly width: number;
}

export function statementBars(source: string, frames: number): StatementBar[] {
  const analysis = analyzeScript(source);
  if (!analysis.ok) return [];
  const total = Math.max(frames, analysis.duration, 1);
  return analysis.statements
    .filter((s) => s.start !== null && s.end !== null && s.kind !== 'wait')
    .map((s) => ({
      index: s.index,
      label: `${s.actor ?? ''} ${source.slice(s.from, s.to).replace(/^\s*\w+\s*:\s*/, '')}`.trim(),
      line: s.line,
      start: s.start!,
      end: s.end!,
      left: s.start! / total,
      width: (s.end! - s.start!) / total,
    }));
}

/** The bar's new frames after a drag of `deltaFrames` ('move') or of its right edge ('stretch'). */
export function draggedSpan(
  bar: Pick<StatementBar, 'start' | 'end'>,
  deltaFrames: number,
  how: 'move' | 'stretch',
  frames: number,
): { start: number; end: number } {
  const delta = Math.round(deltaFrames);
  if (how === 'stretch') return { start: bar.start, end: Math.max(bar.start, bar.end + delta) };
  const length = bar.end - bar.start;
  const start = Math.min(Math.max(0, bar.start + delta), Math.max(0, frames - length));
  return { start, end: start + length };
}
